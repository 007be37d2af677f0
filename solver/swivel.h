/* The elbow's swivel from the hand's orientation.
 *
 * With the shoulder and the wrist fixed, the elbow can sit anywhere on a
 * circle around the shoulder-to-wrist line. The wrist bends only so far, so
 * the hand's orientation (from the controller's grip) says where the forearm
 * points and so where on that circle the elbow is: behind the hand, along its
 * long axis. eb_swivel_pole trades that against a prior (the pole the caller
 * chose from the body, e.g. pole.h's), each weighted by how far it is to be
 * trusted, and returns the pole that selects the best elbow. */
#ifndef EMBODY_SWIVEL_H
#define EMBODY_SWIVEL_H

#include "arm_solver.h"

/* Standard deviations (radians) of the two angles the choice trades: the
 * forearm's angle off the hand's long axis (20 deg: a wrist at ease stays
 * near straight, and where the grip sits in the hand is known only roughly)
 * and the elbow's swivel off the prior's (86 deg: elbows swing widely, so
 * the body's pole mostly breaks ties where the hand says little). */
#define EB_SWIVEL_WRIST_SIGMA 0.35f
#define EB_SWIVEL_PRIOR_SIGMA 1.5f

/* The pole that puts the elbow where the weighted sum of wrist deviation
 * (1 - cos of the forearm's angle off the hand's axis) and prior deviation
 * (1 - cos of the swivel's angle off the prior's) is least. Both are
 * sinusoids of the swivel angle, so the minimum is exact and needs no search.
 * The arm's bend scales the hand's say: a straight arm's elbow does not move
 * the forearm, and a hand pointing along the shoulder-to-wrist line says
 * nothing about the swivel. Returns goal->pole where neither term decides. */
void eb_swivel_pole(const eb_arm_goal *goal, vec3 out_pole);

#endif

/* Swing-twist decomposition and the forearm's share of the hand's twist. */
#ifndef EMBODY_ARM_TWIST_H
#define EMBODY_ARM_TWIST_H

#include "embody/avatar.h"

/* q = swing * twist, where twist is a rotation about the unit `axis` and swing
 * moves `axis` along the shortest arc. */
void eb_swing_twist(versor q, vec3 axis, versor out_swing, versor out_twist);

/* Signed angle in (-pi, pi] of a rotation about `axis` (unit). */
float eb_twist_angle(versor twist, vec3 axis);

/* Fraction of the hand's twist about the forearm that the forearm bone takes,
 * so that a skinned forearm does not candy-wrap at the wrist (the forearm's
 * radius and ulna carry the twist along their length; its middle turns half).
 * eb_arm_twist_share takes exactly this half without trigonometry. */
#define EB_FOREARM_TWIST_SHARE 0.5f

/* The forearm's share of the hand's twist: with `twist` the hand's twist
 * about the rest axis relative to the hinge-only forearm, the rotation to
 * apply after that forearm. The twist is measured from the thumb-up hand, so
 * the one discontinuity (the share flipping sign) sits at a hand rotated
 * 180 deg from thumb-up about the forearm, which an arm cannot reach by
 * forearm rotation alone. */
void eb_arm_twist_share(eb_side side, versor twist, versor out_share);

#endif

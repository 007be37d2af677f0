/* Shoulder girdle motion: the clavicle lifts when the hand reaches up and
 * swings forward when it reaches far forward, as a shoulder does, which moves
 * the shoulder joint a few centimetres toward the target. */
#ifndef EMBODY_SHRUG_H
#define EMBODY_SHRUG_H

#include "embody/avatar.h"

/* Most the clavicle turns, radians. */
#define EB_SHRUG_MAX_ELEVATION (20.0f * GLM_PIf / 180.0f)
#define EB_SHRUG_MAX_PROTRACTION (15.0f * GLM_PIf / 180.0f)

/* Turns the clavicle of `side` in `joints` (placed by eb_body_place) toward
 * `wrist` (the arm's goal, stage) and moves the shoulder (UPPER_ARM) joint with
 * it. Smooth in `wrist`; no change while the hand is below shoulder height and
 * within 80% of the arm's length in front. */
void eb_shrug(const eb_skeleton *skeleton, eb_side side, const vec3 wrist, float body_yaw,
              float arm_length, eb_pose joints[EB_JOINT_COUNT]);

#endif

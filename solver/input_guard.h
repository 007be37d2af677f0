/* Hostile input in, sane input out: non-finite or absurd numbers, zero or
 * non-unit quaternions and bad time steps never reach the solver; a lost
 * arm holds its last good pose, then relaxes to rest. */
#ifndef EMBODY_INPUT_GUARD_H
#define EMBODY_INPUT_GUARD_H

#include "embody/avatar.h"

/* A lost arm holds still this long, then relaxes to rest over EB_GUARD_RELAX_SECONDS. */
#define EB_GUARD_HOLD_SECONDS 0.25f
#define EB_GUARD_RELAX_SECONDS 0.75f
/* The longest step taken in one go (a longer pause is taken as this). */
#define EB_GUARD_MAX_DT 0.25f
/* Positions beyond this many metres from the origin are rejected. */
#define EB_GUARD_MAX_COORDINATE 1.0e4f

/* Returns dt clamped to [0, EB_GUARD_MAX_DT]; NaN and negatives give 0. */
float eb_guard_dt(float dt);

/* True when `pose` is usable; then `out_pose` holds it with a unit orientation. */
bool eb_guard_pose(const eb_pose *pose, eb_pose *out_pose);

/* Copies `input`, clearing the validity of every pose that is not usable and
 * normalising the orientation of every pose that is. */
void eb_guard_input(const eb_input *input, eb_input *out_input);

/* A wrist goal held across tracking loss, stored in the body frame (the
 * shoulder's position, the body's orientation), so a held arm moves with the body. */
typedef struct eb_arm_guard {
	eb_pose P_stage_goal; /* last good goal (orientation = hand) ... */
	eb_pose P_stage_body; /* ... and the body frame it was seen in */
	eb_pose P_body_goal;  /* the two combined, once tracking is lost */
	bool has_good;
	bool holding;         /* P_body_goal is up to date */
	float lost_seconds;
} eb_arm_guard;

void eb_arm_guard_init(eb_arm_guard *guard);

/* One frame. With `tracked`, `P_stage_goal` is the new good goal and is passed
 * through; without, the held goal is carried with the body and relaxed toward
 * `P_body_rest` (body frame). `out_goal` gets the goal to solve for. */
void eb_arm_guard_step(eb_arm_guard *guard, bool tracked, const eb_pose *P_stage_goal,
                       const eb_pose *P_stage_body, const eb_pose *P_body_rest, float dt,
                       eb_pose *out_goal);

/* 0 while tracked or holding, rising to 1 once fully relaxed. */
float eb_arm_guard_relaxed(const eb_arm_guard *guard);

#endif

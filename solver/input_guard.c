#include "input_guard.h"

#include <math.h>
#include <string.h>

#include <cglm/cglm.h>

#include "pose.h"

float
eb_guard_dt(float dt)
{
	if (!(dt > 0.0f))
		return 0.0f;
	return dt > EB_GUARD_MAX_DT ? EB_GUARD_MAX_DT : dt;
}

bool
eb_guard_pose(const eb_pose *pose, eb_pose *out_pose)
{
	for (int i = 0; i < 3; i++)
		if (!(fabsf(pose->position[i]) <= EB_GUARD_MAX_COORDINATE))
			return false;
	float norm2 = 0.0f;
	for (int i = 0; i < 4; i++) {
		if (!isfinite(pose->orientation[i]))
			return false;
		norm2 += pose->orientation[i] * pose->orientation[i];
	}
	/* Also rejects components so large that the norm overflows. */
	if (!(norm2 > 1e-6f) || !isfinite(norm2))
		return false;
	float inv = 1.0f / sqrtf(norm2);
	glm_vec3_copy((float *)pose->position, out_pose->position);
	for (int i = 0; i < 4; i++)
		out_pose->orientation[i] = pose->orientation[i] * inv;
	return true;
}

/* A bool filled in by foreign code may hold any byte: read it as a byte. */
static bool
flag(const bool *value)
{
	unsigned char raw;
	memcpy(&raw, value, 1);
	return raw != 0;
}

void
eb_guard_input(const eb_input *input, eb_input *out_input)
{
	eb_input *o = out_input;
	o->head_valid = flag(&input->head_valid) && eb_guard_pose(&input->head, &o->head);
	if (!o->head_valid)
		eb_pose_identity(&o->head);
	for (int side = 0; side < EB_SIDE_COUNT; side++) {
		o->grip_valid[side] = flag(&input->grip_valid[side]) &&
		                      eb_guard_pose(&input->grip[side], &o->grip[side]);
		if (!o->grip_valid[side])
			eb_pose_identity(&o->grip[side]);
	}
	for (int b = 0; b < EB_BUTTON_COUNT; b++)
		o->buttons[b] = flag(&input->buttons[b]);
}

void
eb_arm_guard_init(eb_arm_guard *guard)
{
	eb_pose_identity(&guard->P_stage_goal);
	eb_pose_identity(&guard->P_stage_body);
	eb_pose_identity(&guard->P_body_goal);
	guard->has_good = false;
	guard->holding = false;
	guard->lost_seconds = 0.0f;
}

float
eb_arm_guard_relaxed(const eb_arm_guard *guard)
{
	if (!guard->has_good)
		return 1.0f;
	return glm_smoothstep(EB_GUARD_HOLD_SECONDS, EB_GUARD_HOLD_SECONDS + EB_GUARD_RELAX_SECONDS,
	                      guard->lost_seconds);
}

void
eb_arm_guard_step(eb_arm_guard *guard, bool tracked, const eb_pose *P_stage_goal,
                  const eb_pose *P_stage_body, const eb_pose *P_body_rest, float dt,
                  eb_pose *out_goal)
{
	if (tracked) {
		guard->P_stage_goal = *P_stage_goal;
		guard->P_stage_body = *P_stage_body;
		guard->has_good = true;
		guard->holding = false;
		guard->lost_seconds = 0.0f;
		*out_goal = *P_stage_goal;
		return;
	}
	if (!guard->holding) {
		eb_pose P_body_stage;
		eb_pose_invert(&guard->P_stage_body, &P_body_stage);
		eb_pose_compose(&P_body_stage, &guard->P_stage_goal, &guard->P_body_goal);
		guard->holding = true;
	}
	guard->lost_seconds += dt;
	if (guard->lost_seconds > 2.0f * (EB_GUARD_HOLD_SECONDS + EB_GUARD_RELAX_SECONDS))
		guard->lost_seconds = 2.0f * (EB_GUARD_HOLD_SECONDS + EB_GUARD_RELAX_SECONDS);
	float r = eb_arm_guard_relaxed(guard);
	eb_pose P_body_now;
	glm_vec3_lerp(guard->P_body_goal.position, (float *)P_body_rest->position, r, P_body_now.position);
	eb_quat_slerp(guard->P_body_goal.orientation, P_body_rest->orientation, r, P_body_now.orientation);
	eb_pose_compose(P_stage_body, &P_body_now, out_goal);
}

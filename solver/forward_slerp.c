/* The reference design's CCD-avatar estimator: slerp from the head's yaw to the
 * yaw perpendicular to the controller line and world up, weighted by how far
 * the arms are from crossed.
 *
 * The weight is the signed lateral offset of the right wrist from the left one
 * along the head's right axis. While it is positive the hand-line perpendicular
 * cross(line, down) lies within 90 degrees of the head forward, so the slerp
 * runs the short way and cannot flip the body; at zero or below (arms crossed)
 * the weight is zero and the head alone decides.
 *   EB_SLERP_LATERAL_FULL 0.20 m: hands hanging or held in front are 0.35-0.5 m
 *     apart, so even with the head turned 60 degrees (offset x cos 60) they still
 *     count fully and a head-only turn leaves the body where it was.
 *   EB_SLERP_LATERAL_NONE 0.03 m: hands this close laterally give a hand line of
 *     unknown direction (a few cm of tracking noise turns it by tens of degrees).
 * The result is smoothed with the same frame-rate independent first-order lag
 * as the history estimator, but shorter, to remove tracking jitter only. */
#include <math.h>

#include <cglm/cglm.h>

#include "forward_internal.h"

#define EB_SLERP_LATERAL_NONE 0.03f
#define EB_SLERP_LATERAL_FULL 0.20f
#define EB_SLERP_TIME_CONSTANT 0.05f /* seconds */

void eb_forward_slerp_reset(eb_forward_slerp_state *state, float yaw, bool has_yaw)
{
	state->yaw = yaw;
	state->has_yaw = has_yaw;
	state->has_target = false;
}

float eb_forward_slerp_step(eb_forward_slerp_state *state, const eb_forward_frame *frame, float dt)
{
	if (!frame->head_ok) {
		state->has_target = false;
		return state->yaw;
	}

	float head_yaw = eb_forward_yaw_of(frame->head_dir);
	float target = head_yaw;
	if (frame->hands_ok) {
		vec3 head_right = {-frame->head_dir[2], 0.0f, frame->head_dir[0]};
		float lateral = glm_vec3_dot((float *)frame->hand_line, head_right);
		float w = glm_smoothstep(EB_SLERP_LATERAL_NONE, EB_SLERP_LATERAL_FULL, lateral);
		float hands_yaw = eb_forward_yaw_of(frame->hands_dir);
		/* Two rotations about the same axis: slerp is the short-arc angle lerp. */
		target = head_yaw + w * eb_forward_wrap(hands_yaw - head_yaw);
	}

	target = eb_forward_wrap(target);
	if (!state->has_yaw) {
		state->yaw = target;
		state->last_target = target;
		state->has_yaw = true;
		return state->yaw;
	}
	/* The lag follows the target as it was across the step, not at its end
	 * (which would make a slower frame rate lead by half a frame). */
	float mid = state->has_target ? state->last_target + 0.5f * eb_forward_wrap(target - state->last_target)
	                              : target;
	state->last_target = target;
	state->has_target = true;
	float alpha = 1.0f - expf(-dt / EB_SLERP_TIME_CONSTANT);
	state->yaw = eb_forward_wrap(state->yaw + alpha * eb_forward_wrap(mid - state->yaw));
	return state->yaw;
}

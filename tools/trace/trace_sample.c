/* The trace's state at any time: poses interpolated, everything else a step
 * function. */
#include "trace.h"

#include <cglm/quat.h>
#include <cglm/vec3.h>

static void blend_pose(const eb_pose *a, const eb_pose *b, float t, eb_pose *out_pose)
{
	glm_vec3_lerp((float *)a->position, (float *)b->position, t, out_pose->position);
	versor qa, qb;
	glm_quat_copy((float *)a->orientation, qa);
	glm_quat_copy((float *)b->orientation, qb);
	/* the shorter way round */
	if (glm_quat_dot(qa, qb) < 0.0f)
		glm_vec4_negate(qb);
	glm_quat_slerp(qa, qb, t, out_pose->orientation);
	glm_quat_normalize(out_pose->orientation);
}

static void blend_tracked(const ebt_tracked_pose *a, const ebt_tracked_pose *b, float t,
                          ebt_tracked_pose *out_pose)
{
	*out_pose = *a;
	if (a->valid && b->valid)
		blend_pose(&a->pose, &b->pose, t, &out_pose->pose);
}

void ebt_trace_sample(const ebt_trace *trace, double time, ebt_frame *out_frame)
{
	if (trace->frame_count == 0) {
		ebt_frame_init(out_frame);
		out_frame->time = time;
		return;
	}
	size_t i = ebt_trace_frame_at(trace, time);
	const ebt_frame *a = &trace->frames[i];
	*out_frame = *a;
	out_frame->time = time;
	if (time <= a->time || i + 1 >= trace->frame_count)
		return;
	const ebt_frame *b = &trace->frames[i + 1];
	float t = (float)((time - a->time) / (b->time - a->time));
	blend_tracked(&a->head, &b->head, t, &out_frame->head);
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		blend_tracked(&a->hands[s].grip, &b->hands[s].grip, t, &out_frame->hands[s].grip);
		blend_tracked(&a->hands[s].aim, &b->hands[s].aim, t, &out_frame->hands[s].aim);
	}
	for (int j = 0; j < EB_JOINT_COUNT; j++)
		if ((a->truth_mask & b->truth_mask) & (1u << j))
			blend_pose(&a->truth[j], &b->truth[j], t, &out_frame->truth[j]);
}

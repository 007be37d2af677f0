#include "view_frame.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <cglm/cglm.h>

#include <embody/avatar.h>

#include "shm_json.h"
#include "skeleton.h"

void ebt_view_frame_from_snapshot(const ebt_shm_snapshot *s, ebt_view_frame *out)
{
	memset(out, 0, sizeof(*out));
	uint32_t count = s->joint_count < EBT_VIEW_MAX_JOINTS ? s->joint_count : EBT_VIEW_MAX_JOINTS;
	out->joint_count = (int)count;
	for (uint32_t i = 0; i < count; i++) {
		ebt_view_joint *j = &out->joints[i];
		snprintf(j->name, sizeof(j->name), "%s", eb_joint_name((eb_joint)s->joint_ids[i]));
		memcpy(j->position, s->frame.joints[i].position, sizeof(j->position));
		memcpy(j->orientation, s->frame.joints[i].orientation, sizeof(j->orientation));
		j->flags = s->frame.joints[i].flags;
	}
	out->has_frame_number = true;
	out->frame_number = s->frame.frame;
	out->has_time = true;
	out->time_seconds = (double)s->frame.time * 1e-9;
	snprintf(out->calibration_state, sizeof(out->calibration_state), "%s",
		ebt_calibration_state_name(s->frame.calibration_state));
	out->has_active = true;
	out->active = (s->frame.flags & EBL_SHM_FRAME_ACTIVE) != 0;
}

int ebt_view_frame_find(const ebt_view_frame *frame, const char *name)
{
	for (int i = 0; i < frame->joint_count; i++)
		if (strcmp(frame->joints[i].name, name) == 0)
			return i;
	return -1;
}

int ebt_view_frame_parent(const ebt_view_frame *frame, int joint)
{
	for (int id = 0; id < EB_JOINT_COUNT; id++) {
		if (strcmp(frame->joints[joint].name, eb_joint_name((eb_joint)id)) != 0)
			continue;
		int parent = eb_joint_parent((eb_joint)id);
		return parent < 0 ? -1 : ebt_view_frame_find(frame, eb_joint_name((eb_joint)parent));
	}
	return -1;
}

bool ebt_view_frame_forward(const ebt_view_frame *frame, vec3 out_forward)
{
	int j = ebt_view_frame_find(frame, eb_joint_name(EB_JOINT_ROOT));
	if (j < 0 || !(frame->joints[j].flags & EB_JOINT_ORIENTATION_VALID))
		j = ebt_view_frame_find(frame, eb_joint_name(EB_JOINT_HIPS));
	if (j < 0 || !(frame->joints[j].flags & EB_JOINT_ORIENTATION_VALID))
		return false;
	versor q;
	glm_quat_copy((float *)frame->joints[j].orientation, q);
	if (glm_quat_norm(q) < 1e-6f)
		return false;
	glm_quat_normalize(q);
	vec3 forward = {0.0f, 0.0f, -1.0f};
	glm_quat_rotatev(q, forward, out_forward);
	out_forward[1] = 0.0f;
	float length = glm_vec3_norm(out_forward);
	if (!isfinite(length) || length < 1e-4f)
		return false;
	glm_vec3_normalize(out_forward);
	return true;
}

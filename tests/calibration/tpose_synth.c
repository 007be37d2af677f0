#include "tpose_synth.h"

#include <string.h>

#include "proportions.h"
#include "skeleton.h"

static void yaw_quat(float yaw, versor out)
{
	glm_quatv(out, yaw, (vec3){0.0f, 1.0f, 0.0f});
}

static void place(float yaw, const vec3 origin, const vec3 P_root_point, vec3 out)
{
	versor q;
	yaw_quat(yaw, q);
	glm_quat_rotatev(q, (float *)P_root_point, out);
	glm_vec3_add(out, (float *)origin, out);
}

void ebt_tpose(const eb_body *body, float yaw, const vec3 origin, eb_tpose *out_tpose)
{
	eb_proportions p;
	eb_skeleton skeleton;
	eb_proportions_from_body(body, &p);
	eb_skeleton_build(&p, &skeleton);

	vec3 eyes;
	glm_vec3_add(skeleton.rest[EB_JOINT_HEAD].position,
	             (vec3){0.0f, p.head_to_eyes_up, -p.head_to_eyes_fwd}, eyes);
	place(yaw, origin, eyes, out_tpose->eyes);
	place(yaw, origin, skeleton.rest[EB_JOINT_LEFT_HAND].position, out_tpose->wrist[EB_SIDE_LEFT]);
	place(yaw, origin, skeleton.rest[EB_JOINT_RIGHT_HAND].position,
	      out_tpose->wrist[EB_SIDE_RIGHT]);
	yaw_quat(yaw, out_tpose->head);
}

void ebt_frame_from_tpose(const eb_tpose *tpose, ebt_frame *out_frame)
{
	memset(out_frame, 0, sizeof(*out_frame));
	glm_quat_copy((float *)tpose->head, out_frame->input.head.orientation);
	glm_vec3_copy((float *)tpose->eyes, out_frame->input.head.position);
	out_frame->input.head_valid = true;
	for (int side = 0; side < EB_SIDE_COUNT; side++) {
		glm_quat_copy((float *)tpose->head, out_frame->input.grip[side].orientation);
		glm_vec3_copy((float *)tpose->wrist[side], out_frame->input.grip[side].position);
		glm_vec3_copy((float *)tpose->wrist[side], out_frame->wrist[side]);
		out_frame->input.grip_valid[side] = true;
		out_frame->wrist_valid[side] = true;
	}
}

void ebt_move(float yaw, vec3 point, const vec3 body_offset)
{
	vec3 offset;
	versor q;
	yaw_quat(yaw, q);
	glm_quat_rotatev(q, (float *)body_offset, offset);
	glm_vec3_add(point, offset, point);
}

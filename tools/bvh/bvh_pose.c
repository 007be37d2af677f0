/* Whole-skeleton poses: reading a frame, the rest pose, sampling the clip
 * between frames, blending, and posing the skeleton by forward kinematics. */
#include "bvh_pose.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "bvh_fk.h"

bool bvh_pose_alloc(bvh_pose *p, int n)
{
	p->rotation = calloc((size_t)n, sizeof(versor));
	p->position = calloc((size_t)n, sizeof(vec3));
	return p->rotation != NULL && p->position != NULL;
}

void bvh_pose_free(bvh_pose *p)
{
	free(p->rotation);
	free(p->position);
}

void bvh_pose_copy(const bvh_pose *from, bvh_pose *to, int n)
{
	memcpy(to->rotation, from->rotation, (size_t)n * sizeof(versor));
	memcpy(to->position, from->position, (size_t)n * sizeof(vec3));
}

/* Slerp the short way round. Nearly equal rotations (where cglm's slerp
 * returns `from` once the float dot product rounds to 1) are nlerped. */
static void slerp_shortest(const versor from, const versor to, float u, versor out)
{
	versor target;
	glm_quat_copy((float *)to, target);
	float dot = glm_quat_dot((float *)from, target);
	if (dot < 0.0f) {
		glm_vec4_negate(target);
		dot = -dot;
	}
	if (dot > 0.9995f)
		glm_quat_nlerp((float *)from, target, u, out);
	else
		glm_quat_slerp((float *)from, target, u, out);
	glm_quat_normalize(out);
}

void bvh_pose_blend(const bvh_pose *p, const bvh_pose *q, float u, bvh_pose *out, int n)
{
	for (int i = 0; i < n; i++) {
		slerp_shortest(p->rotation[i], q->rotation[i], u, out->rotation[i]);
		glm_vec3_lerp(p->position[i], q->position[i], u, out->position[i]);
	}
}

void bvh_pose_of_frame(const bvh_file *f, int frame, bvh_pose *out)
{
	const float *values = bvh_frame_values(f, frame);
	for (int i = 0; i < f->joint_count; i++)
		bvh_fk_local(f, i, values, out->rotation[i], out->position[i]);
}

void bvh_pose_rest(const bvh_file *f, bvh_pose *out)
{
	for (int i = 0; i < f->joint_count; i++) {
		glm_quat_identity(out->rotation[i]);
		glm_vec3_copy(f->joints[i].offset, out->position[i]);
	}
}

void bvh_pose_sample(const bvh_file *f, double clip, bvh_pose *scratch_a, bvh_pose *scratch_b,
                     bvh_pose *out_local)
{
	double x = clip / f->frame_time;
	double nearest = floor(x + 0.5);
	if (fabs(x - nearest) < 1e-6) /* on a file frame: no interpolation at all */
		x = nearest;
	int i0 = (int)floor(x);
	double u = x - i0;
	if (i0 < 0) {
		i0 = 0;
		u = 0.0;
	}
	if (i0 >= f->frame_count - 1) {
		i0 = f->frame_count - 1;
		u = 0.0;
	}
	bvh_pose_of_frame(f, i0, scratch_a);
	if (u <= 1e-9) {
		bvh_pose_copy(scratch_a, out_local, f->joint_count);
		return;
	}
	bvh_pose_of_frame(f, i0 + 1, scratch_b);
	bvh_pose_blend(scratch_a, scratch_b, (float)u, out_local, f->joint_count);
}

void bvh_pose_world(const bvh_file *file, const bvh_pose *local, bvh_pose *out_world)
{
	bvh_fk_world(file, (const versor *)local->rotation, (const vec3 *)local->position,
	             out_world->rotation, out_world->position);
}

/* Rigid transforms on eb_pose, named after Monado's convention:
 * P_a_c = P_a_b ∘ P_b_c. Thin wrappers over cglm. */
#ifndef EMBODY_POSE_H
#define EMBODY_POSE_H

#include <cglm/cglm.h>

#include "embody/avatar.h"

static inline void
eb_pose_identity(eb_pose *out_pose)
{
	glm_quat_identity(out_pose->orientation);
	glm_vec3_zero(out_pose->position);
}

/* out = a ∘ b. `out` may alias `a` or `b`. */
static inline void
eb_pose_compose(const eb_pose *a, const eb_pose *b, eb_pose *out_pose)
{
	vec3 p;
	versor q;
	glm_quat_rotatev((float *)a->orientation, (float *)b->position, p);
	glm_vec3_add(p, (float *)a->position, p);
	glm_quat_mul((float *)a->orientation, (float *)b->orientation, q);
	glm_quat_normalize(q);
	glm_vec3_copy(p, out_pose->position);
	glm_quat_copy(q, out_pose->orientation);
}

/* out = a⁻¹ (a unit orientation). */
static inline void
eb_pose_invert(const eb_pose *a, eb_pose *out_pose)
{
	versor q;
	vec3 p;
	glm_quat_conjugate((float *)a->orientation, q);
	glm_quat_rotatev(q, (float *)a->position, p);
	glm_vec3_negate(p);
	glm_quat_copy(q, out_pose->orientation);
	glm_vec3_copy(p, out_pose->position);
}

/* out = pose applied to the point `p` (P_a_b · p_b = p_a). */
static inline void
eb_pose_transform_point(const eb_pose *pose, const vec3 p, vec3 out_point)
{
	glm_quat_rotatev((float *)pose->orientation, (float *)p, out_point);
	glm_vec3_add(out_point, (float *)pose->position, out_point);
}

/* Shortest-path slerp that stays unit length (cglm 0.8.8 lerps the unflipped
 * `from` when the two are nearly opposite in sign, which can pass through zero). */
static inline void
eb_quat_slerp(const versor from, const versor to, float t, versor out_q)
{
	versor a;
	glm_quat_copy((float *)from, a);
	if (glm_quat_dot(a, (float *)to) < 0.0f)
		glm_vec4_negate(a);
	glm_quat_slerp(a, (float *)to, t, out_q);
	glm_quat_normalize(out_q);
}

/* The rotation taking unit vector a to unit vector b. cglm 0.8.8's
 * glm_quat_from_vecs returns the identity for angles below ~0.3° (its epsilon
 * is 1e-5 on the cosine), which shows up as millimetres at the end of a bone;
 * this keeps small angles and uses cglm only for the opposite case. */
static inline void
eb_quat_from_unit_vecs(const vec3 a, const vec3 b, versor out_q)
{
	float w = 1.0f + glm_vec3_dot((float *)a, (float *)b);
	if (w < 1e-6f) {
		glm_quat_from_vecs((float *)a, (float *)b, out_q);
		return;
	}
	vec3 axis;
	glm_vec3_cross((float *)a, (float *)b, axis);
	glm_quat_init(out_q, axis[0], axis[1], axis[2], w);
	glm_quat_normalize(out_q);
}

/* Yaw about +Y (0 = facing -Z) of a rotation R_y(yaw). */
static inline void
eb_quat_yaw(float yaw, versor out_q)
{
	glm_quatv(out_q, yaw, (vec3){0.0f, 1.0f, 0.0f});
}

#endif

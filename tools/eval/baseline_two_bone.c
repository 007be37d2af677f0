/* The reference design's first BoneIK arm: analytic two-bone, one pole. */
#include <math.h>

#include <cglm/cglm.h>

#include "arm_chain.h"
#include "eval_baseline.h"

void ebt_baseline_fixed_pole(const vec3 chest, const versor body, float arm_length, vec3 out_pole)
{
	vec3 offset = {0.0f, -0.5f * arm_length, 0.5f * arm_length}; /* below, behind (+Z) */
	glm_quat_rotatev((float *)body, offset, offset);
	glm_vec3_add((float *)chest, offset, out_pole);
}

void ebt_baseline_two_bone(const eb_arm_goal *goal, eb_arm_pose *out_pose)
{
	float l1 = goal->upper_length, l2 = goal->lower_length;
	vec3 u, n, hint, bone, hinge;
	glm_vec3_sub((float *)goal->wrist, (float *)goal->shoulder, u);
	float dist = glm_vec3_norm(u);
	if (dist > 1e-6f)
		glm_vec3_scale(u, 1.0f / dist, u);
	else
		glm_quat_rotatev((float *)goal->torso, (vec3){0.0f, -1.0f, 0.0f}, u);
	dist = glm_clamp(dist, fabsf(l1 - l2) + 1e-5f, l1 + l2);

	float cos_elbow = (dist * dist - l1 * l1 - l2 * l2) / (2.0f * l1 * l2);
	float elbow = acosf(glm_clamp(cos_elbow, -1.0f, 1.0f));
	float cos_shoulder = (l1 * l1 + dist * dist - l2 * l2) / (2.0f * l1 * dist);
	float shoulder = acosf(glm_clamp(cos_shoulder, -1.0f, 1.0f));

	eb_arm_hinge_axis(goal->side, hint);
	glm_quat_rotatev((float *)goal->torso, hint, hint);
	eb_arm_pole_direction(goal, u, hint, n);
	glm_vec3_scale(u, cosf(shoulder), bone);
	glm_vec3_muladds(n, sinf(shoulder), bone);
	glm_vec3_normalize(bone);
	glm_vec3_cross(n, u, hinge);
	eb_arm_chain chain;
	eb_arm_chain_from_axes(goal->side, bone, hinge, elbow, &chain);
	eb_arm_chain_finish(goal, &chain, out_pose);
}

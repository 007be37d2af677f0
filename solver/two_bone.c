/* The analytic two-bone solver: the law of cosines gives the elbow flexion and
 * the shoulder's angle off the shoulder-to-goal line; the pole picks the plane. */
#include <math.h>

#include <cglm/cglm.h>

#include "arm_solver_kinds.h"
#include "joint_limits.h"

/* The previous pose in stage space (else the rest arm). */
static void start_chain(const eb_arm_goal *goal, const eb_arm_chain *warm_local, eb_arm_chain *out_start)
{
	eb_arm_chain_to_stage(goal, warm_local ? warm_local : &(eb_arm_chain){GLM_QUAT_IDENTITY_INIT, 0.0f},
	                      out_start);
}

int eb_two_bone_solve(const eb_arm_goal *goal, const eb_arm_chain *warm_local, eb_arm_chain *out_chain)
{
	const eb_joint_limits *limits = eb_joint_limits_default();
	float l1 = goal->upper_length, l2 = goal->lower_length;
	float reach_max = l1 + l2;
	float reach_min = sqrtf(glm_max(l1 * l1 + l2 * l2 + 2.0f * l1 * l2 * limits->cos_elbow_max, 0.0f));
	float dist, area4, cos_elbow, cos_shoulder, sin_shoulder, norm, elbow;
	eb_arm_chain start;
	vec3 u, n, hint, bone, hinge;

	glm_vec3_sub((float *)goal->wrist, (float *)goal->shoulder, u);
	dist = glm_vec3_norm(u);
	if (dist > 1e-6f) {
		glm_vec3_scale(u, 1.0f / dist, u);
	} else {
		/* goal on the shoulder: keep the previous reach direction */
		vec3 elbow_pos, wrist_pos;
		start_chain(goal, warm_local, &start);
		eb_arm_chain_positions(goal, &start, elbow_pos, wrist_pos);
		glm_vec3_sub(wrist_pos, (float *)goal->shoulder, u);
		glm_vec3_normalize(u);
	}
	dist = glm_clamp(dist, reach_min, reach_max);

	/* sines from the triangle's area (Heron) keep the angles exact near full
	 * extension, where acos of a cosine near 1 loses half its digits */
	area4 = sqrtf(glm_max((l1 + l2 + dist) * (l2 + dist - l1) * (l1 + dist - l2) * (l1 + l2 - dist), 0.0f));
	cos_elbow = (dist * dist - l1 * l1 - l2 * l2) / (2.0f * l1 * l2);
	elbow = eb_limit_elbow(limits, atan2f(area4 / (2.0f * l1 * l2), cos_elbow));
	/* the shoulder's angle off the goal line: cosine and sine share a factor */
	cos_shoulder = l1 * l1 + dist * dist - l2 * l2;
	sin_shoulder = area4;
	norm = sqrtf(cos_shoulder * cos_shoulder + sin_shoulder * sin_shoulder);
	if (norm > 0.0f) {
		cos_shoulder /= norm;
		sin_shoulder /= norm;
	} else {
		cos_shoulder = 1.0f;
	}

	if (!eb_arm_pole_side(goal, u, n)) {
		start_chain(goal, warm_local, &start);
		eb_arm_chain_hinge(goal->side, &start, hint);
		eb_arm_pole_direction(goal, u, hint, n);
	}
	glm_vec3_scale(u, cos_shoulder, bone);
	glm_vec3_muladds(n, sin_shoulder, bone);
	glm_vec3_normalize(bone);
	glm_vec3_cross(n, u, hinge);
	mat3 axes, frame;
	eb_arm_axes_from(goal->side, bone, hinge, axes);
	eb_arm_chain_from_axes_mat3(axes, elbow, out_chain);
	eb_limit_shoulder_frame(limits, goal->side, (float *)goal->torso, frame);
	if (!eb_limit_shoulder_clearly_within(limits, frame, axes))
		eb_limit_shoulder(limits, goal->side, (float *)goal->torso, out_chain->upper);
	return 1;
}

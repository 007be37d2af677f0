/* FABRIK (Aristidou & Lasenby 2011) on shoulder, elbow and wrist positions.
 * Each iteration swivels the elbow toward the pole, runs the backward pass
 * (wrist onto the goal, elbow at bone length from it) and the forward pass
 * (elbow at bone length from the fixed shoulder, wrist from the elbow). In the
 * forward pass the joint limits act: the upper arm's orientation is rebuilt
 * from its direction and the bend plane's normal, clamped by the shoulder
 * limits, and the wrist is placed by the clamped elbow flexion in the clamped
 * hinge plane. The twist reference for a nearly straight arm (bend plane
 * undefined) is the pole, falling back to the previous hinge axis. */
#include <math.h>

#include <cglm/cglm.h>

#include "arm_solver_kinds.h"
#include "joint_limits.h"

/* Below this flexion the bend plane is undefined: the pole's plane is used
 * (the wrist then moves by at most lower_length times this). */
#define EB_FABRIK_STRAIGHT 1e-4f


static void place_at_distance(vec3 from, vec3 toward, float length, vec3 hint, vec3 out)
{
	vec3 dir;
	float len;

	glm_vec3_sub(toward, from, dir);
	len = glm_vec3_norm(dir);
	if (len > 1e-9f)
		glm_vec3_scale(dir, 1.0f / len, dir);
	else
		glm_vec3_copy(hint, dir);
	glm_vec3_copy(from, out);
	glm_vec3_muladds(dir, length, out);
}

/* Rotates `point` about the line origin + t*axis to the side of `pole`. */
static void swivel_point(vec3 origin, vec3 axis, vec3 pole, vec3 point)
{
	vec3 e, p, cross;
	float ea, pa, angle;
	versor turn;

	glm_vec3_sub(point, origin, e);
	glm_vec3_sub(pole, origin, p);
	ea = glm_vec3_dot(e, axis);
	pa = glm_vec3_dot(p, axis);
	glm_vec3_muladds(axis, -ea, e);
	glm_vec3_muladds(axis, -pa, p);
	if (glm_vec3_norm2(e) < 1e-10f || glm_vec3_norm2(p) < 1e-8f)
		return;
	glm_vec3_cross(e, p, cross);
	angle = atan2f(glm_vec3_dot(cross, axis), glm_vec3_dot(e, p));
	glm_quatv(turn, angle, axis);
	glm_quat_rotatev(turn, e, e);
	glm_vec3_copy(origin, point);
	glm_vec3_muladds(axis, ea, point);
	glm_vec3_add(point, e, point);
}

/* Forward pass with the joint limits: from positions to a limited chain. */
static void forward_pass(const eb_arm_goal *goal, const eb_joint_limits *limits, vec3 hinge_hint,
                         vec3 elbow, vec3 wrist, eb_arm_chain *out_chain)
{
	vec3 bone, fore, bend, n, hinge;
	float flex, sine;

	glm_vec3_sub(elbow, (float *)goal->shoulder, bone);
	glm_vec3_normalize(bone);
	glm_vec3_sub(wrist, elbow, fore);
	glm_vec3_normalize(fore);
	glm_vec3_cross(bone, fore, bend);
	/* atan2, not acos: acos of a dot product near 1 turns a straight arm
	 * into a bend of ~0.02 deg about a random axis */
	sine = glm_vec3_norm(bend);
	flex = atan2f(sine, glm_vec3_dot(bone, fore));
	if (sine > EB_FABRIK_STRAIGHT) {
		glm_vec3_scale(bend, 1.0f / sine, hinge);
	} else {
		/* the pole's hinge for an arm along this bone */
		eb_arm_pole_direction(goal, bone, hinge_hint, n);
		glm_vec3_cross(n, bone, hinge);
		glm_vec3_normalize(hinge);
	}

	eb_arm_chain_from_axes(goal->side, bone, hinge, eb_limit_elbow(limits, flex), out_chain);
	eb_limit_shoulder(limits, goal->side, (float *)goal->torso, out_chain->upper);
}

int eb_fabrik_solve(const eb_arm_goal *goal, const eb_arm_params *params, const eb_arm_chain *warm,
                    eb_arm_chain *out_chain)
{
	const eb_joint_limits *limits = eb_joint_limits_default();
	float l1 = goal->upper_length, l2 = goal->lower_length;
	eb_arm_chain chain;
	float tolerance2 = params->tolerance * params->tolerance;
	float dist = glm_vec3_distance((float *)goal->wrist, (float *)goal->shoulder);
	float fitting = eb_arm_flexion_for_reach(goal);
	vec3 elbow, wrist, hint, axis, back;
	int iterations = 0;

	if (warm)
		chain = *warm;
	else
		eb_arm_chain_to_stage(goal, &(eb_arm_chain){GLM_QUAT_IDENTITY_INIT, 0.2f}, &chain);

	if (dist >= l1 + l2) {
		/* out of reach: the passes converge to the straight arm; build it directly */
		eb_arm_chain_hinge(goal->side, &chain, hint);
		glm_vec3_sub((float *)goal->wrist, (float *)goal->shoulder, axis);
		glm_vec3_normalize(axis);
		glm_vec3_copy((float *)goal->shoulder, elbow);
		glm_vec3_muladds(axis, l1, elbow);
		glm_vec3_copy(elbow, wrist);
		glm_vec3_muladds(axis, l2, wrist);
		forward_pass(goal, limits, hint, elbow, wrist, out_chain);
		return 1;
	}

	eb_arm_chain_positions(goal, &chain, elbow, wrist);
	while (iterations < params->max_iterations) {
		if (glm_vec3_distance2(wrist, (float *)goal->wrist) <= tolerance2 && iterations > 0)
			break;
		if (iterations++ == 0 && eb_arm_flexion_needs_restart(chain.elbow, fitting)) {
			/* the passes crawl from here, or never leave the shoulder-goal
			 * line (see arm_chain.h): start from the bend that fits the
			 * goal's distance, toward the pole */
			eb_arm_chain_restart(goal, fitting, &chain);
			eb_arm_chain_positions(goal, &chain, elbow, wrist);
		}
		eb_arm_chain_hinge(goal->side, &chain, hint);
		glm_vec3_sub(wrist, (float *)goal->shoulder, axis);
		if (glm_vec3_norm2(axis) > 1e-12f) {
			glm_vec3_normalize(axis);
			swivel_point((float *)goal->shoulder, axis, (float *)goal->pole, elbow);
		}
		/* backward: from the goal to the shoulder */
		glm_vec3_sub(elbow, (float *)goal->wrist, back);
		glm_vec3_normalize(back);
		place_at_distance((float *)goal->wrist, elbow, l2, back, elbow);
		/* forward: from the shoulder to the wrist */
		glm_vec3_sub(elbow, (float *)goal->shoulder, axis);
		glm_vec3_normalize(axis);
		place_at_distance((float *)goal->shoulder, elbow, l1, axis, elbow);
		glm_vec3_copy((float *)goal->wrist, wrist);
		forward_pass(goal, limits, hint, elbow, wrist, &chain);
		eb_arm_chain_positions(goal, &chain, elbow, wrist);
	}
	/* the passes settle the wrist before the elbow's plane: finish the swivel */
	eb_arm_chain_swivel_to_pole(goal, &chain);
	eb_limit_shoulder(limits, goal->side, (float *)goal->torso, chain.upper);
	*out_chain = chain;
	return iterations;
}

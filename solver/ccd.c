/* Cyclic coordinate descent, end to root: the elbow hinge turns the wrist
 * toward the goal, then the shoulder turns the whole arm toward it; the arm
 * then swivels about the shoulder-to-wrist line toward the pole (the wrist
 * does not move) and the joint limits clamp, all inside each iteration.
 * Optional damping low-passes the result toward the solution with a time
 * constant, which is the same at any frame rate. */
#include <math.h>

#include <cglm/cglm.h>

#include "arm_solver_kinds.h"
#include "joint_limits.h"

/* Below this flexion a CCD elbow is stuck: with the goal on the arm's line
 * the hinge sees no turn to make. */
#define EB_CCD_STUCK_ELBOW 0.01f

/* The flexion that would put the wrist at the goal's distance. */
static float flexion_for_reach(const eb_arm_goal *goal)
{
	float l1 = goal->upper_length, l2 = goal->lower_length;
	float dist = glm_vec3_distance((float *)goal->wrist, (float *)goal->shoulder);
	float c = (dist * dist - l1 * l1 - l2 * l2) / (2.0f * l1 * l2);

	return acosf(glm_clamp(c, -1.0f, 1.0f));
}

static float distance_to_goal(const eb_arm_goal *goal, const eb_arm_chain *chain)
{
	vec3 elbow, wrist;

	eb_arm_chain_positions(goal, chain, elbow, wrist);
	return glm_vec3_distance(wrist, (float *)goal->wrist);
}

static void rotate_elbow(const eb_arm_goal *goal, const eb_joint_limits *limits, eb_arm_chain *chain)
{
	vec3 elbow, wrist, hinge, to_wrist, to_goal, cross;
	float delta;

	eb_arm_chain_positions(goal, chain, elbow, wrist);
	eb_arm_chain_hinge(goal->side, chain, hinge);
	glm_vec3_sub(wrist, elbow, to_wrist);
	glm_vec3_sub((float *)goal->wrist, elbow, to_goal);
	glm_vec3_muladds(hinge, -glm_vec3_dot(to_wrist, hinge), to_wrist);
	glm_vec3_muladds(hinge, -glm_vec3_dot(to_goal, hinge), to_goal);
	if (glm_vec3_norm2(to_goal) < 1e-12f)
		return;
	glm_vec3_cross(to_wrist, to_goal, cross);
	delta = atan2f(glm_vec3_dot(cross, hinge), glm_vec3_dot(to_wrist, to_goal));
	chain->elbow = eb_limit_elbow(limits, chain->elbow + delta);
}

static void rotate_shoulder(const eb_arm_goal *goal, eb_arm_chain *chain)
{
	vec3 elbow, wrist, to_wrist, to_goal, axis;
	versor turn, turned;
	float sine;

	eb_arm_chain_positions(goal, chain, elbow, wrist);
	glm_vec3_sub(wrist, (float *)goal->shoulder, to_wrist);
	glm_vec3_sub((float *)goal->wrist, (float *)goal->shoulder, to_goal);
	glm_vec3_cross(to_wrist, to_goal, axis);
	sine = glm_vec3_norm(axis);
	/* not glm_quat_from_vecs: it rounds turns below ~0.5 mrad to none */
	if (!(sine > 1e-12f))
		return;
	glm_vec3_scale(axis, 1.0f / sine, axis);
	glm_quatv(turn, atan2f(sine, glm_vec3_dot(to_wrist, to_goal)), axis);
	glm_quat_mul(turn, chain->upper, turned);
	glm_quat_normalize_to(turned, chain->upper);
}

int eb_ccd_solve(const eb_arm_goal *goal, const eb_arm_params *params, const eb_arm_chain *warm,
                 float dt, eb_arm_chain *out_chain)
{
	const eb_joint_limits *limits = eb_joint_limits_default();
	float unstick = eb_limit_elbow(limits, flexion_for_reach(goal));
	eb_arm_chain chain;
	int iterations = 0;

	if (warm)
		chain = *warm;
	else
		eb_arm_chain_to_stage(goal, &(eb_arm_chain){GLM_QUAT_IDENTITY_INIT, 0.0f}, &chain);

	if (glm_vec3_distance((float *)goal->wrist, (float *)goal->shoulder) >=
	    goal->upper_length + goal->lower_length) {
		/* out of reach (as FABRIK checks first): CCD would only creep toward
		 * the straight arm, so straighten it and point it at the goal */
		chain.elbow = 0.0f;
		rotate_shoulder(goal, &chain);
		eb_arm_chain_swivel_to_pole(goal, &chain);
		eb_limit_shoulder(limits, goal->side, (float *)goal->torso, chain.upper);
		iterations = 1;
	}

	while (iterations < params->max_iterations) {
		if (distance_to_goal(goal, &chain) <= params->tolerance)
			break;
		iterations++;
		if (chain.elbow < EB_CCD_STUCK_ELBOW && unstick > EB_CCD_STUCK_ELBOW) {
			/* restart from a bend that fits the goal's distance, toward the pole */
			eb_arm_chain_swivel_to_pole(goal, &chain);
			chain.elbow = unstick;
		} else {
			rotate_elbow(goal, limits, &chain);
		}
		rotate_shoulder(goal, &chain);
		eb_arm_chain_swivel_to_pole(goal, &chain);
		eb_limit_shoulder(limits, goal->side, (float *)goal->torso, chain.upper);
	}
	/* with no movement to make, still settle the swivel and the limits */
	if (iterations == 0) {
		eb_arm_chain_swivel_to_pole(goal, &chain);
		eb_limit_shoulder(limits, goal->side, (float *)goal->torso, chain.upper);
	}

	if (warm && params->ccd_damping_seconds > 0.0f) {
		float follow = 1.0f - expf(-dt / params->ccd_damping_seconds);

		eb_arm_chain_mix(warm, &chain, follow, &chain);
		eb_limit_shoulder(limits, goal->side, (float *)goal->torso, chain.upper);
	}
	*out_chain = chain;
	return iterations;
}

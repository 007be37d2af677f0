/* Cyclic coordinate descent, end to root: the elbow hinge turns the wrist
 * toward the goal, then the shoulder turns the whole arm toward it; the arm
 * then swivels about the shoulder-to-wrist line toward the pole (the wrist
 * does not move) and the joint limits clamp, all inside each iteration.
 * Positions are carried along with each turn instead of being recomputed.
 * Optional damping low-passes the result toward the solution with a time
 * constant, which is the same at any frame rate. */
#include <math.h>

#include <cglm/cglm.h>

#include "arm_solver_kinds.h"
#include "joint_limits.h"

/* Below this flexion with the goal inside the reach, the hinge sees the
 * goal straight ahead and makes no turn. */
#define EB_CCD_STRAIGHT 0.01f

typedef struct ccd_arm {
	eb_arm_chain chain;
	vec3 elbow, wrist, hinge; /* stage, follow chain */
} ccd_arm;

static void sync(const eb_arm_goal *goal, ccd_arm *arm)
{
	eb_arm_chain_positions(goal, &arm->chain, arm->elbow, arm->wrist);
	eb_arm_chain_hinge(goal->side, &arm->chain, arm->hinge);
}

/* The shortest turn taking direction a to direction b (any lengths);
 * `half_turn_axis` when they are opposite. False when either is ~zero. */
static bool turn_between(vec3 a, vec3 b, vec3 half_turn_axis, versor out_q)
{
	float la = glm_vec3_norm(a), lb = glm_vec3_norm(b), norm;
	vec3 axis;

	if (!(la > 1e-9f) || !(lb > 1e-9f))
		return false;
	glm_vec3_cross(a, b, axis);
	glm_quat_init(out_q, axis[0], axis[1], axis[2], la * lb + glm_vec3_dot(a, b));
	norm = glm_quat_norm(out_q);
	if (norm < 1e-6f * la * lb) {
		glm_quat_init(out_q, half_turn_axis[0], half_turn_axis[1], half_turn_axis[2], 0.0f);
		norm = glm_quat_norm(out_q);
	}
	glm_vec4_scale(out_q, 1.0f / norm, out_q);
	return true;
}

static void rotate_about(vec3 pivot, versor q, vec3 point)
{
	vec3 r;

	glm_vec3_sub(point, pivot, r);
	glm_quat_rotatev(q, r, r);
	glm_vec3_add(pivot, r, point);
}

/* Turns the whole arm about the shoulder. */
static void turn_arm(const eb_arm_goal *goal, versor q, ccd_arm *arm)
{
	versor upper;

	glm_quat_mul(q, arm->chain.upper, upper);
	glm_quat_normalize_to(upper, arm->chain.upper);
	rotate_about((float *)goal->shoulder, q, arm->elbow);
	rotate_about((float *)goal->shoulder, q, arm->wrist);
	glm_quat_rotatev(q, arm->hinge, arm->hinge);
}

static void rotate_elbow(const eb_arm_goal *goal, const eb_joint_limits *limits, ccd_arm *arm)
{
	vec3 to_wrist, to_goal;
	versor turn;
	float delta, elbow;

	glm_vec3_sub(arm->wrist, arm->elbow, to_wrist);
	glm_vec3_sub((float *)goal->wrist, arm->elbow, to_goal);
	glm_vec3_muladds(arm->hinge, -glm_vec3_dot(to_wrist, arm->hinge), to_wrist);
	glm_vec3_muladds(arm->hinge, -glm_vec3_dot(to_goal, arm->hinge), to_goal);
	if (!turn_between(to_wrist, to_goal, arm->hinge, turn))
		return;
	delta = 2.0f * atan2f(glm_vec3_dot(turn, arm->hinge), turn[3]);
	elbow = eb_limit_elbow(limits, arm->chain.elbow + delta);
	if (elbow != arm->chain.elbow + delta)
		glm_quatv(turn, elbow - arm->chain.elbow, arm->hinge);
	arm->chain.elbow = elbow;
	rotate_about(arm->elbow, turn, arm->wrist);
}

static void rotate_shoulder(const eb_arm_goal *goal, ccd_arm *arm)
{
	vec3 to_wrist, to_goal, ortho;
	versor turn;

	glm_vec3_sub(arm->wrist, (float *)goal->shoulder, to_wrist);
	glm_vec3_sub((float *)goal->wrist, (float *)goal->shoulder, to_goal);
	glm_vec3_ortho(to_wrist, ortho);
	glm_vec3_normalize(ortho);
	if (turn_between(to_wrist, to_goal, ortho, turn))
		turn_arm(goal, turn, arm);
}

/* Turns the arm about the shoulder-to-wrist line so the elbow lies on the
 * pole's side; a straight arm turns about itself so that it will bend that way. */
static void swivel(const eb_arm_goal *goal, ccd_arm *arm)
{
	vec3 axis, e, p, bone, n, want;
	versor turn;
	float len;

	glm_vec3_sub(arm->wrist, (float *)goal->shoulder, axis);
	len = glm_vec3_norm(axis);
	if (!(len > 1e-6f))
		return;
	glm_vec3_scale(axis, 1.0f / len, axis);
	glm_vec3_sub(arm->elbow, (float *)goal->shoulder, e);
	glm_vec3_copy(e, bone);
	glm_vec3_muladds(axis, -glm_vec3_dot(e, axis), e);
	if (glm_vec3_norm2(e) > 1e-8f * goal->upper_length * goal->upper_length) {
		glm_vec3_sub((float *)goal->pole, (float *)goal->shoulder, p);
		glm_vec3_muladds(axis, -glm_vec3_dot(p, axis), p);
		if (glm_vec3_norm2(p) < 1e-8f)
			return;
		if (turn_between(e, p, axis, turn))
			turn_arm(goal, turn, arm);
		return;
	}
	glm_vec3_normalize(bone);
	eb_arm_pole_direction(goal, bone, arm->hinge, n);
	glm_vec3_cross(n, bone, want);
	if (turn_between(arm->hinge, want, bone, turn))
		turn_arm(goal, turn, arm);
}

static void limit_shoulder(const eb_arm_goal *goal, const eb_joint_limits *limits, ccd_arm *arm)
{
	if (eb_limit_shoulder(limits, goal->side, (float *)goal->torso, arm->chain.upper))
		sync(goal, arm);
}

int eb_ccd_solve(const eb_arm_goal *goal, const eb_arm_params *params, const eb_arm_chain *warm,
                 const eb_arm_chain *shown, float dt, eb_arm_chain *out_solution,
                 eb_arm_chain *out_shown)
{
	const eb_joint_limits *limits = eb_joint_limits_default();
	float dist = glm_vec3_distance((float *)goal->wrist, (float *)goal->shoulder);
	float tolerance2 = params->tolerance * params->tolerance;
	float fitting = eb_arm_flexion_for_reach(goal);
	ccd_arm arm;
	int iterations = 0;

	if (warm)
		arm.chain = *warm;
	else
		eb_arm_chain_to_stage(goal, &(eb_arm_chain){GLM_QUAT_IDENTITY_INIT, 0.0f}, &arm.chain);
	sync(goal, &arm);

	if (dist >= goal->upper_length + goal->lower_length) {
		/* out of reach (as FABRIK checks first): CCD would only creep toward
		 * the straight arm, so straighten it and point it at the goal */
		arm.chain.elbow = 0.0f;
		sync(goal, &arm);
		rotate_shoulder(goal, &arm);
		swivel(goal, &arm);
		limit_shoulder(goal, limits, &arm);
		iterations = 1;
	}

	while (dist < goal->upper_length + goal->lower_length && iterations < params->max_iterations &&
	       glm_vec3_distance2(arm.wrist, (float *)goal->wrist) > tolerance2) {
		bool first = iterations++ == 0;

		if ((first && eb_arm_flexion_needs_restart(arm.chain.elbow, fitting)) ||
		    (arm.chain.elbow < EB_CCD_STRAIGHT && fitting > EB_CCD_STRAIGHT)) {
			/* CCD crawls from here, or (straight, the goal on the arm's line)
			 * does not move at all: start from the bend that fits the goal's
			 * distance, toward the pole (see arm_chain.h) */
			eb_arm_chain_restart(goal, fitting, &arm.chain);
			sync(goal, &arm);
		} else {
			rotate_elbow(goal, limits, &arm);
		}
		rotate_shoulder(goal, &arm);
		swivel(goal, &arm);
		limit_shoulder(goal, limits, &arm);
	}
	/* with no movement to make, still settle the swivel and the limits */
	if (iterations == 0) {
		swivel(goal, &arm);
		limit_shoulder(goal, limits, &arm);
	}

	*out_solution = arm.chain;
	if (shown && params->ccd_damping_seconds > 0.0f) {
		/* a first-order low-pass of the solution: exp(-dt/tau) composes
		 * across frames, so any frame rate gives the same motion */
		float follow = 1.0f - expf(-dt / params->ccd_damping_seconds);

		eb_arm_chain_mix(shown, &arm.chain, follow, out_shown);
		eb_limit_shoulder(limits, goal->side, (float *)goal->torso, out_shown->upper);
	} else {
		*out_shown = arm.chain;
	}
	return iterations;
}

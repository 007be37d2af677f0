/* The arm-solver dispatcher: checks the goal, runs the chosen solver from its
 * warm start, and cross-fades after a solver switch. */
#include "arm_solver.h"

#include <math.h>
#include <string.h>

#include <cglm/cglm.h>

#include "arm_solver_kinds.h"
#include "joint_limits.h"

void eb_arm_solver_init(eb_arm_solver_state *state)
{
	if (!state)
		return;
	memset(state, 0, sizeof(*state));
	state->kind = EB_ARM_SOLVER_TWO_BONE;
	eb_arm_chain_rest(&state->output);
}

/* Positions beyond this (metres from the origin) are rejected: their squares
 * would overflow a float. */
#define EB_ARM_MAX_COORDINATE 1e5f
#define EB_ARM_MAX_LENGTH 100.0f

static bool finite3(const float *v)
{
	return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* (a NaN or an infinity fails the comparisons) */
static bool position_ok(const float *v)
{
	return fabsf(v[0]) <= EB_ARM_MAX_COORDINATE && fabsf(v[1]) <= EB_ARM_MAX_COORDINATE &&
	       fabsf(v[2]) <= EB_ARM_MAX_COORDINATE;
}

static bool usable_quat(const float *q, versor out_q)
{
	float norm;

	if (!finite3(q) || !isfinite(q[3]))
		return false;
	norm = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
	if (!(norm > 1e-6f) || !isfinite(norm))
		return false;
	glm_vec4_scale((float *)q, 1.0f / norm, out_q);
	return true;
}

/* A copy of the goal with unit quaternions, or false if it cannot be used. */
static bool sanitize_goal(const eb_arm_goal *goal, eb_arm_goal *out_goal)
{
	*out_goal = *goal;
	if (!position_ok(goal->shoulder) || !position_ok(goal->wrist) || !position_ok(goal->pole))
		return false;
	if (!(goal->upper_length > 0.0f) || !(goal->lower_length > 0.0f) ||
	    !(goal->upper_length <= EB_ARM_MAX_LENGTH) || !(goal->lower_length <= EB_ARM_MAX_LENGTH))
		return false;
	if (goal->side != EB_SIDE_LEFT && goal->side != EB_SIDE_RIGHT)
		return false;
	if (!usable_quat(goal->torso, out_goal->torso))
		glm_quat_identity(out_goal->torso);
	if (!usable_quat(goal->hand, out_goal->hand))
		glm_quat_copy(out_goal->torso, out_goal->hand);
	return true;
}

static eb_arm_params sanitize_params(const eb_arm_params *params)
{
	eb_arm_params p = *params;

	if (p.max_iterations < 1)
		p.max_iterations = 1;
	if (p.max_iterations > 1000)
		p.max_iterations = 1000;
	if (!(p.tolerance > 0.0f) || !isfinite(p.tolerance))
		p.tolerance = 1e-4f;
	if (!(p.ccd_damping_seconds > 0.0f) || !isfinite(p.ccd_damping_seconds))
		p.ccd_damping_seconds = 0.0f;
	if (!(p.blend_seconds > 0.0f) || !isfinite(p.blend_seconds))
		p.blend_seconds = 0.0f;
	return p;
}

/* Runs one solver from its warm start; returns its stage chain. */
static int run_kind(eb_arm_solver_state *state, eb_arm_solver_kind kind, const eb_arm_goal *goal,
                    const eb_arm_params *params, float dt, eb_arm_chain *out_chain)
{
	const eb_arm_chain *warm_local = NULL, *start_local = NULL;
	eb_arm_chain warm, start, solution;
	int iterations = 0;

	if (state->warm_valid[kind])
		warm_local = &state->warm[kind];
	else if (state->has_output)
		warm_local = &state->output;
	if (warm_local && kind != EB_ARM_SOLVER_TWO_BONE)
		eb_arm_chain_to_stage(goal, warm_local, &warm);

	switch (kind) {
	case EB_ARM_SOLVER_CCD:
		start_local = state->warm_valid[kind] ? &state->ccd_solution : warm_local;
		if (start_local)
			eb_arm_chain_to_stage(goal, start_local, &start);
		iterations = eb_ccd_solve(goal, params, start_local ? &start : NULL,
		                          warm_local ? &warm : NULL, dt, &solution, out_chain);
		eb_arm_chain_to_local(goal, &solution, &state->ccd_solution);
		break;
	case EB_ARM_SOLVER_FABRIK:
		iterations = eb_fabrik_solve(goal, params, warm_local ? &warm : NULL, out_chain);
		break;
	case EB_ARM_SOLVER_TWO_BONE:
	default:
		iterations = eb_two_bone_solve(goal, warm_local, out_chain);
		break;
	}
	eb_arm_chain_to_local(goal, out_chain, &state->warm[kind]);
	return iterations;
}

void eb_arm_solver_step(eb_arm_solver_state *state, eb_arm_solver_kind kind,
                        const eb_arm_goal *goal, const eb_arm_params *params, float dt,
                        eb_arm_pose *out_pose)
{
	static const eb_arm_params defaults = {.max_iterations = 12, .tolerance = 1e-3f};
	eb_arm_goal g;
	eb_arm_params p = sanitize_params(params ? params : &defaults);
	eb_arm_chain chain, from;
	bool ran[EB_ARM_SOLVER_COUNT] = {false};
	bool mixed = false;

	if (!state || !goal || !out_pose)
		return;

	if ((unsigned)kind >= EB_ARM_SOLVER_COUNT)
		kind = EB_ARM_SOLVER_TWO_BONE;
	if (!(dt > 0.0f) || !isfinite(dt))
		dt = 0.0f;
	if (!sanitize_goal(goal, &g)) {
		/* unusable goal: hold the previous pose */
		if (state->has_output) {
			*out_pose = state->output_pose;
		} else {
			memset(out_pose, 0, sizeof(*out_pose));
			glm_quat_identity(out_pose->upper);
			glm_quat_identity(out_pose->lower);
			glm_quat_identity(out_pose->hand);
		}
		return;
	}

	if (state->has_output && kind != state->kind) {
		if (state->blending) {
			state->blend_from_frozen = true;
			state->blend_snapshot = state->output;
		} else {
			state->blend_from_frozen = false;
			state->blend_from = state->kind;
		}
		state->blend_elapsed = 0.0f;
		state->blending = p.blend_seconds > 0.0f;
	}

	state->iterations = run_kind(state, kind, &g, &p, dt, &chain);
	ran[kind] = true;

	if (state->blending) {
		state->blend_elapsed += dt;
		if (state->blend_elapsed >= p.blend_seconds) {
			state->blending = false;
		} else {
			float w = state->blend_elapsed / p.blend_seconds;

			if (state->blend_from_frozen) {
				eb_arm_chain_to_stage(&g, &state->blend_snapshot, &from);
			} else if (state->blend_from == kind) {
				/* switched back before the fade ended: fade from where we are */
				eb_arm_chain_to_stage(&g, &state->output, &from);
			} else {
				run_kind(state, state->blend_from, &g, &p, dt, &from);
				ran[state->blend_from] = true;
			}
			eb_arm_chain_mix(&from, &chain, w, &chain);
			mixed = true;
			eb_limit_shoulder(eb_joint_limits_default(), g.side, g.torso, chain.upper);
		}
	}

	for (int k = 0; k < EB_ARM_SOLVER_COUNT; k++)
		state->warm_valid[k] = ran[k];
	eb_arm_chain_finish(&g, &chain, out_pose);
	if (mixed)
		eb_arm_chain_to_local(&g, &chain, &state->output);
	else
		state->output = state->warm[kind]; /* run_kind's torso-relative copy of chain */
	state->output_pose = *out_pose;
	state->kind = kind;
	state->has_output = true;
}

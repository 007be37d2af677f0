/* The elbow's swivel from the hand's orientation (solver/swivel.h): a
 * synthetic arm within the joint limits, its hand in line with its forearm
 * (or bent a little), and a prior pole on the wrong side of the elbow; the
 * swivel must find the true elbow from the hand alone. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#include <cglm/cglm.h>

#include "arm_chain.h"
#include "arm_solver.h"
#include "joint_limits.h"
#include "swivel.h"

#define UPPER 0.29f
#define LOWER 0.25f

static uint32_t rng = 12345u;

static float
uniform(float lo, float hi)
{
	rng = rng * 1664525u + 1013904223u;
	return lo + (hi - lo) * (float)(rng >> 8) / 16777216.0f;
}

static void
random_unit(vec3 out_v)
{
	do {
		for (int i = 0; i < 3; i++)
			out_v[i] = uniform(-1.0f, 1.0f);
	} while (glm_vec3_norm2(out_v) > 1.0f || glm_vec3_norm2(out_v) < 1e-2f);
	glm_vec3_normalize(out_v);
}

/* A random arm inside the shoulder's range with the elbow bent 30..140 deg;
 * the hand follows the forearm, turned about it at random (twist does not
 * move the forearm) and swung off it by `wrist_bend` radians. */
static void
random_arm(eb_side side, float wrist_bend, eb_arm_goal *out_goal, vec3 out_elbow)
{
	const eb_joint_limits *limits = eb_joint_limits_default();
	eb_arm_goal *g = out_goal;
	eb_arm_chain chain;
	g->side = side;
	glm_vec3_copy((vec3){0.2f * eb_arm_side_sign(side), 1.4f, 0.0f}, g->shoulder);
	glm_quat_identity(g->torso);
	g->upper_length = UPPER;
	g->lower_length = LOWER;
	do {
		vec3 axis;
		random_unit(axis);
		glm_quatv(chain.upper, uniform(0.0f, GLM_PIf), axis);
	} while (eb_limit_shoulder(limits, side, g->torso, chain.upper));
	chain.elbow = glm_rad(uniform(30.0f, 140.0f));
	vec3 wrist;
	eb_arm_chain_positions(g, &chain, out_elbow, wrist);
	glm_vec3_copy(wrist, g->wrist);

	versor lower, twist, bend, q;
	vec3 rest, forearm, across;
	eb_arm_chain_lower(side, &chain, lower);
	eb_arm_rest_axis(side, rest);
	glm_quatv(twist, uniform(-GLM_PIf, GLM_PIf), rest);
	glm_quat_mul(lower, twist, q);
	glm_quat_rotatev(lower, rest, forearm);
	random_unit(across);
	glm_vec3_cross(forearm, across, across);
	glm_vec3_normalize(across);
	glm_quatv(bend, wrist_bend, across);
	glm_quat_mul(bend, q, g->hand);

	/* the prior: the true elbow mirrored through the shoulder-wrist line */
	vec3 u, e;
	glm_vec3_sub(g->wrist, g->shoulder, u);
	glm_vec3_normalize(u);
	glm_vec3_sub(out_elbow, g->shoulder, e);
	glm_vec3_muladds(u, -glm_vec3_dot(e, u), e);
	glm_vec3_sub(g->shoulder, e, g->pole);
}

/* Elbow error of the two-bone solver given the goal's pole. */
static float
elbow_error(const eb_arm_goal *goal, const vec3 true_elbow)
{
	eb_arm_solver_state state;
	eb_arm_pose pose;
	eb_arm_solver_init(&state);
	eb_arm_solver_step(&state, EB_ARM_SOLVER_TWO_BONE, goal, NULL, 0.0f, &pose);
	return glm_vec3_distance(pose.elbow, (float *)true_elbow);
}

static void
test_hand_in_line_gives_the_true_elbow(void **state)
{
	(void)state;
	for (int side = 0; side < EB_SIDE_COUNT; side++) {
		float worst = 0.0f, prior_mean = 0.0f, wrist_miss = 0.0f;
		const int n = 2000;
		for (int i = 0; i < n; i++) {
			eb_arm_goal g;
			vec3 elbow;
			random_arm((eb_side)side, 0.0f, &g, elbow);
			prior_mean += elbow_error(&g, elbow) / n;
			eb_swivel_pole(&g, g.pole);
			worst = fmaxf(worst, elbow_error(&g, elbow));
			eb_arm_solver_state s;
			eb_arm_pose pose;
			eb_arm_solver_init(&s);
			eb_arm_solver_step(&s, EB_ARM_SOLVER_TWO_BONE, &g, NULL, 0.0f, &pose);
			wrist_miss = fmaxf(wrist_miss, glm_vec3_distance(pose.wrist, g.wrist));
		}
		printf("# side %d: prior's elbow off by %.1f cm on average; from the hand, worst %.2f mm, wrist %.2f mm\n",
		       side, prior_mean * 100.0f, worst * 1000.0f, wrist_miss * 1000.0f);
		assert_true(prior_mean > 0.15f); /* the prior alone is far off: the hand decides */
		/* the prior still pulls (weakly): within 2 cm, almost always far less */
		assert_true(worst < 0.02f);
		assert_true(wrist_miss < 1e-3f);
	}
}

/* A wrist bent 20 deg (the wrist term's sigma) turns the forearm's direction
 * by as much, so the elbow moves by about the forearm's length times that
 * angle (8.7 cm here) on average, not by the prior's tens of centimetres. */
static void
test_bent_wrist_moves_the_elbow_boundedly(void **state)
{
	(void)state;
	const float bend = glm_rad(20.0f);
	float mean = 0.0f, prior_mean = 0.0f;
	const int n = 4000;
	for (int i = 0; i < n; i++) {
		eb_arm_goal g;
		vec3 elbow;
		random_arm((eb_side)(i & 1), bend, &g, elbow);
		prior_mean += elbow_error(&g, elbow) / n;
		eb_swivel_pole(&g, g.pole);
		float e = elbow_error(&g, elbow);
		mean += e / n;
	}
	printf("# wrist bent 20 deg: elbow off by %.1f cm on average (prior alone %.1f cm)\n",
	       mean * 100.0f, prior_mean * 100.0f);
	assert_true(mean < LOWER * bend);
	assert_true(mean < 0.25f * prior_mean);
}

/* A straight arm's swivel is the prior's (the hand cannot tell), and a hand
 * along the shoulder-wrist line says nothing either. */
static void
test_uninformative_hand_keeps_the_prior(void **state)
{
	(void)state;
	eb_arm_goal g;
	g.side = EB_SIDE_RIGHT;
	glm_vec3_copy((vec3){0.2f, 1.4f, 0.0f}, g.shoulder);
	glm_quat_identity(g.torso);
	g.upper_length = UPPER;
	g.lower_length = LOWER;
	glm_vec3_copy((vec3){0.2f, 1.4f - 0.3f, -0.2f}, g.wrist);
	glm_vec3_copy((vec3){0.5f, 0.9f, 0.3f}, g.pole);
	/* hand pointing from the shoulder to the wrist */
	vec3 u, rest;
	glm_vec3_sub(g.wrist, g.shoulder, u);
	glm_vec3_normalize(u);
	eb_arm_rest_axis(g.side, rest);
	glm_quat_from_vecs(rest, u, g.hand);
	vec3 pole, a, b;
	eb_swivel_pole(&g, pole);
	glm_vec3_sub(pole, g.shoulder, a);
	glm_vec3_sub(g.pole, g.shoulder, b);
	glm_vec3_muladds(u, -glm_vec3_dot(a, u), a);
	glm_vec3_muladds(u, -glm_vec3_dot(b, u), b);
	glm_vec3_normalize(a);
	glm_vec3_normalize(b);
	assert_true(glm_vec3_dot(a, b) > 0.9999f);

	/* fully stretched toward the wrist: no bend, the prior is kept */
	glm_vec3_copy(g.shoulder, g.wrist);
	glm_vec3_muladds(u, UPPER + LOWER, g.wrist);
	glm_quatv(g.hand, 1.0f, (vec3){0.0f, 0.0f, 1.0f});
	eb_swivel_pole(&g, pole);
	glm_vec3_sub(pole, g.shoulder, a);
	glm_vec3_muladds(u, -glm_vec3_dot(a, u), a);
	glm_vec3_normalize(a);
	assert_true(glm_vec3_dot(a, b) > 0.9999f);
}

/* A hand held where no arm within the shoulder's range holds it: the wrist
 * still reaches its target. */
static void
test_impossible_hand_keeps_the_wrist(void **state)
{
	(void)state;
	float worst = 0.0f;
	for (int i = 0; i < 4000; i++) {
		eb_arm_goal g;
		vec3 elbow, axis;
		random_arm((eb_side)(i & 1), 0.0f, &g, elbow);
		random_unit(axis);
		glm_quatv(g.hand, uniform(0.0f, GLM_PIf), axis);
		/* a prior the shoulder allows: the arm's own elbow */
		glm_vec3_copy(elbow, g.pole);
		eb_swivel_pole(&g, g.pole);
		eb_arm_solver_state s;
		eb_arm_pose pose;
		eb_arm_solver_init(&s);
		eb_arm_solver_step(&s, EB_ARM_SOLVER_TWO_BONE, &g, NULL, 0.0f, &pose);
		worst = fmaxf(worst, glm_vec3_distance(pose.wrist, g.wrist));
	}
	printf("# random hands: worst wrist miss %.3f mm\n", worst * 1000.0f);
	assert_true(worst < 1e-3f);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_hand_in_line_gives_the_true_elbow),
		cmocka_unit_test(test_bent_wrist_moves_the_elbow_boundedly),
		cmocka_unit_test(test_uninformative_hand_keeps_the_prior),
		cmocka_unit_test(test_impossible_hand_keeps_the_wrist),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

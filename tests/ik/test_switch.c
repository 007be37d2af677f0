/* Switching solvers between frames: the output fades from the old solver's
 * arm to the new one's over blend_seconds, so no joint jumps more than the
 * blend allows; bad goals hold the last pose. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>
#include <cglm/cglm.h>

#include "ik_helpers.h"

static const char *names[] = {"two_bone", "ccd", "fabrik"};

/* A hand circling in front of the body. */
static void moving_goal(int frame, float dt, eb_arm_goal *goal)
{
	float t = frame * dt;

	ik_goal_init(EB_SIDE_RIGHT, goal);
	goal->wrist[0] = 0.35f + 0.12f * sinf(2.1f * t);
	goal->wrist[1] = 1.25f + 0.15f * sinf(1.3f * t);
	goal->wrist[2] = -0.35f + 0.1f * cosf(1.7f * t);
}

static float joint_step(const eb_arm_pose *a, const eb_arm_pose *b)
{
	return fmaxf(glm_vec3_distance((float *)a->elbow, (float *)b->elbow),
	             glm_vec3_distance((float *)a->wrist, (float *)b->wrist));
}

typedef struct switch_result {
	float worst_excess;  /* largest per-frame move beyond what the blend allows */
	float largest_gap;   /* largest distance between the two solvers' arms */
	float end_difference;/* switched vs the new solver alone, after the blend */
	float mid_difference;/* same, halfway through the blend */
	float mid_gap;       /* the solvers' distance then */
	float first_gap;     /* their distance in the frame of the switch */
} switch_result;

/* Runs `from` for a while, switches to `to` at frame 60 with `blend`
 * seconds of fade and compares the output against the two solvers run alone
 * and what a fade over `allowed_blend` seconds allows. */
static switch_result run_switch(eb_arm_solver_kind from, eb_arm_solver_kind to, float blend,
                                float allowed_blend)
{
	const float dt = 1.0f / 90.0f;
	eb_arm_params params = ik_params();
	eb_arm_solver_state switched, old_only, new_only;
	eb_arm_pose out, prev_out, old_pose, prev_old, new_pose, prev_new;
	switch_result r = {0};
	int blend_frames = (int)ceilf(allowed_blend / dt);

	params.blend_seconds = blend;
	/* a damped CCD lags the moving hand, so the solvers disagree by centimetres */
	params.ccd_damping_seconds = 0.15f;
	eb_arm_solver_init(&switched);
	eb_arm_solver_init(&old_only);
	for (int f = 0; f < 60; f++) {
		eb_arm_goal goal;
		moving_goal(f, dt, &goal);
		eb_arm_solver_step(&switched, from, &goal, &params, dt, &out);
		eb_arm_solver_step(&old_only, from, &goal, &params, dt, &old_pose);
	}
	/* the new solver alone, seeded exactly as the switch seeds it */
	new_only = switched;
	prev_out = out;
	prev_old = old_pose;
	prev_new = out;
	for (int f = 60; f < 60 + blend_frames + 30; f++) {
		eb_arm_goal goal;
		eb_arm_params instant = params;
		float allowed, gap;

		instant.blend_seconds = 0.0f;
		moving_goal(f, dt, &goal);
		eb_arm_solver_step(&switched, to, &goal, &params, dt, &out);
		eb_arm_solver_step(&old_only, from, &goal, &params, dt, &old_pose);
		eb_arm_solver_step(&new_only, to, &goal, &instant, dt, &new_pose);
		gap = joint_step(&old_pose, &new_pose);
		r.largest_gap = fmaxf(r.largest_gap, gap);
		/* a fade moves a joint at most as fast as the faster solver plus the
		 * gap times the fade's rate (1.6: arcs, not chords) */
		/* (in the switch frame the new solver has no motion of its own yet) */
		allowed = fmaxf(joint_step(&old_pose, &prev_old), f == 60 ? 0.0f : joint_step(&new_pose, &prev_new)) +
		          1.6f * gap * dt / allowed_blend + 1e-4f;
		if (f == 60)
			r.first_gap = gap;
		r.worst_excess = fmaxf(r.worst_excess, joint_step(&out, &prev_out) - allowed);
		if (f == 60 + blend_frames / 2) {
			r.mid_difference = joint_step(&out, &new_pose);
			r.mid_gap = gap;
		}
		if (f >= 60 + blend_frames + 1)
			r.end_difference = fmaxf(r.end_difference, joint_step(&out, &new_pose));
		prev_out = out;
		prev_old = old_pose;
		prev_new = new_pose;
	}
	return r;
}

static void test_switch_fades_without_pop(void **unused)
{
	(void)unused;
	for (int from = 0; from < EB_ARM_SOLVER_COUNT; from++) {
		for (int to = 0; to < EB_ARM_SOLVER_COUNT; to++) {
			switch_result r;

			if (from == to)
				continue;
			r = run_switch(from, to, 0.1f, 0.1f);
			printf("switch %s -> %s over 0.1 s: solvers %.1f mm apart at the switch, up to %.1f mm, worst move beyond the "
			       "fade's allowance %.3f mm, halfway %.1f of %.1f mm from the new solver, %.4f mm after\n",
			       names[from], names[to], r.first_gap * 1e3, r.largest_gap * 1e3, fmaxf(r.worst_excess, 0.0f) * 1e3,
			       r.mid_difference * 1e3, r.mid_gap * 1e3, r.end_difference * 1e3);
			assert_true(r.worst_excess <= 0.0f);
			assert_true(r.end_difference < 1e-5f);
			if (r.mid_gap > 0.005f) /* the fade is really there: halfway, about halfway between */
				assert_true(r.mid_difference > 0.3f * r.mid_gap && r.mid_difference < 0.7f * r.mid_gap);
			if (r.first_gap > 0.01f) /* and without it the same switch pops */
				assert_true(run_switch(from, to, 0.0f, 0.1f).worst_excess > 0.5f * r.first_gap);
		}
	}
}

static void test_switch_during_a_fade_is_continuous(void **unused)
{
	const float dt = 1.0f / 90.0f;
	eb_arm_params params = ik_params();
	eb_arm_solver_state arm;
	eb_arm_pose out, prev = {0};
	const eb_arm_solver_kind order[] = {EB_ARM_SOLVER_CCD, EB_ARM_SOLVER_TWO_BONE,
	                                    EB_ARM_SOLVER_FABRIK, EB_ARM_SOLVER_CCD};
	float worst = 0.0f;

	(void)unused;
	params.ccd_damping_seconds = 0.15f;
	params.blend_seconds = 0.1f;
	eb_arm_solver_init(&arm);
	for (int f = 0; f < 200; f++) {
		eb_arm_goal goal;
		/* a new solver every 4 frames from frame 60 on: each switch lands mid-fade */
		eb_arm_solver_kind kind = f < 60 ? order[0] : order[((f - 60) / 4 + 1) % 4];

		moving_goal(f, dt, &goal);
		eb_arm_solver_step(&arm, kind, &goal, &params, dt, &out);
		assert_true(ik_pose_finite(&out));
		assert_true(ik_bone_length_error(&goal, &out) < 1e-5f);
		if (f > 0)
			worst = fmaxf(worst, joint_step(&out, &prev));
		prev = out;
	}
	printf("switching every 4 frames (mid-fade): largest per-frame joint move %.1f mm\n", worst * 1e3);
	/* the hand itself moves ~5 mm per frame; a pop would be centimetres */
	assert_true(worst < 0.012f);
}

static void test_bad_goal_holds_the_last_pose(void **unused)
{
	eb_arm_params params = ik_params();
	eb_arm_solver_state arm;
	eb_arm_goal goal;
	eb_arm_pose good, out;

	(void)unused;
	eb_arm_solver_init(&arm);
	moving_goal(0, 0.0f, &goal);
	eb_arm_solver_step(&arm, EB_ARM_SOLVER_FABRIK, &goal, &params, 1.0f / 90.0f, &good);
	for (int k = 0; k < 5; k++) {
		eb_arm_goal bad = goal;

		switch (k) {
		case 0: bad.wrist[1] = NAN; break;
		case 1: bad.shoulder[0] = INFINITY; break;
		case 2: bad.upper_length = 0.0f; break;
		case 3: bad.lower_length = -1.0f; break;
		case 4: bad.pole[2] = NAN; break;
		}
		eb_arm_solver_step(&arm, EB_ARM_SOLVER_FABRIK, &bad, &params, 1.0f / 90.0f, &out);
		/* field by field: the struct's padding is not part of the pose */
		assert_memory_equal(out.upper, good.upper, sizeof(versor));
		assert_memory_equal(out.lower, good.lower, sizeof(versor));
		assert_memory_equal(out.hand, good.hand, sizeof(versor));
		assert_memory_equal(out.elbow, good.elbow, sizeof(vec3));
		assert_memory_equal(out.wrist, good.wrist, sizeof(vec3));
	}
	/* quaternions that cannot be used are replaced, not trusted */
	glm_vec4_zero(goal.torso);
	glm_quat_init(goal.hand, NAN, 0.0f, 0.0f, 1.0f);
	for (int kind = 0; kind < EB_ARM_SOLVER_COUNT; kind++) {
		eb_arm_solver_step(&arm, kind, &goal, &params, 1.0f / 90.0f, &out);
		assert_true(ik_pose_finite(&out));
		assert_true(ik_reach_error(&goal, &out) < 1e-3f);
	}
	/* missing arguments are tolerated */
	eb_arm_solver_step(NULL, EB_ARM_SOLVER_CCD, &goal, &params, 1.0f / 90.0f, &out);
	eb_arm_solver_step(&arm, EB_ARM_SOLVER_CCD, NULL, &params, 1.0f / 90.0f, &out);
	eb_arm_solver_step(&arm, EB_ARM_SOLVER_CCD, &goal, &params, 1.0f / 90.0f, NULL);
	eb_arm_solver_step(&arm, EB_ARM_SOLVER_CCD, &goal, NULL, 1.0f / 90.0f, &out);
	assert_true(ik_pose_finite(&out));
	assert_true(ik_reach_error(&goal, &out) < 1e-3f);
	/* bad parameters and dt are tolerated */
	params.max_iterations = -5;
	params.tolerance = NAN;
	params.blend_seconds = -1.0f;
	params.ccd_damping_seconds = INFINITY;
	for (int kind = 0; kind < EB_ARM_SOLVER_COUNT; kind++) {
		eb_arm_solver_step(&arm, kind, &goal, &params, NAN, &out);
		assert_true(ik_pose_finite(&out));
		eb_arm_solver_step(&arm, (eb_arm_solver_kind)99, &goal, &params, -1.0f, &out);
		assert_true(ik_pose_finite(&out));
	}
}

static float hostile_float(ik_rng *rng)
{
	static const float specials[] = {NAN, INFINITY, -INFINITY, 0.0f, -0.0f, 1e30f, -1e30f,
	                                 1e-30f, 3.4e38f, 1.0f, -1.0f};
	float r = ik_uniform(rng, 0.0f, 1.0f);

	if (r < 0.1f)
		return specials[(int)(ik_uniform(rng, 0.0f, 10.999f))];
	if (r < 0.2f)
		return ik_uniform(rng, -1e6f, 1e6f);
	return ik_uniform(rng, -2.0f, 2.0f);
}

/* Garbage in every field of the goal, the parameters and dt, switching
 * solvers at random: never a NaN, never a bone of the wrong length. */
static void test_hostile_input_never_gives_nan(void **unused)
{
	ik_rng rng = {0xBADu};
	eb_arm_solver_state arm;
	long held = 0;

	(void)unused;
	eb_arm_solver_init(&arm);
	for (int i = 0; i < 200000; i++) {
		eb_arm_goal goal;
		eb_arm_params params = ik_params();
		eb_arm_pose pose;
		float *fields[] = {goal.shoulder, goal.torso, goal.wrist, goal.hand, goal.pole};
		const int sizes[] = {3, 4, 3, 4, 3};
		float dt = 1.0f / 90.0f;
		bool sane;

		ik_goal_init(i & 1, &goal);
		for (int f = 0; f < 5; f++)
			for (int k = 0; k < sizes[f]; k++)
				if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
					fields[f][k] = hostile_float(&rng);
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
			goal.upper_length = hostile_float(&rng);
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
			goal.lower_length = hostile_float(&rng);
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
			goal.side = (eb_side)(int)ik_uniform(&rng, -3.0f, 5.0f);
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f) {
			float n = hostile_float(&rng);
			/* (a float cast to int must be in range) */
			params.max_iterations = isfinite(n) ? (int)glm_clamp(n, -1e9f, 1e9f) : 0;
		}
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
			params.tolerance = hostile_float(&rng);
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
			params.ccd_damping_seconds = hostile_float(&rng);
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
			params.blend_seconds = hostile_float(&rng);
		if (ik_uniform(&rng, 0.0f, 1.0f) < 0.05f)
			dt = hostile_float(&rng);
		/* keep huge-but-finite iteration counts from making the test slow */
		if (params.max_iterations > 50)
			params.max_iterations = 50;
		eb_arm_solver_step(&arm, (eb_arm_solver_kind)(int)ik_uniform(&rng, 0.0f, 3.999f), &goal, &params,
		                   dt, &pose);
		if (!ik_pose_finite(&pose))
			print_error("NaN from shoulder %g %g %g torso %g %g %g %g wrist %g %g %g hand %g %g %g %g "
			            "pole %g %g %g lengths %g %g side %d params %d %g %g %g dt %g\n",
			            goal.shoulder[0], goal.shoulder[1], goal.shoulder[2], goal.torso[0], goal.torso[1],
			            goal.torso[2], goal.torso[3], goal.wrist[0], goal.wrist[1], goal.wrist[2],
			            goal.hand[0], goal.hand[1], goal.hand[2], goal.hand[3], goal.pole[0], goal.pole[1],
			            goal.pole[2], goal.upper_length, goal.lower_length, goal.side, params.max_iterations,
			            params.tolerance, params.ccd_damping_seconds, params.blend_seconds, dt);
		assert_true(ik_pose_finite(&pose));
		sane = isfinite(goal.upper_length) && isfinite(goal.lower_length) && goal.upper_length > 0.0f &&
		       goal.lower_length > 0.0f && goal.upper_length < 10.0f && goal.lower_length < 10.0f &&
		       (goal.side == EB_SIDE_LEFT || goal.side == EB_SIDE_RIGHT) &&
		       fabsf(goal.wrist[0]) + fabsf(goal.wrist[1]) + fabsf(goal.wrist[2]) < 1e5f &&
		       fabsf(goal.pole[0]) + fabsf(goal.pole[1]) + fabsf(goal.pole[2]) < 1e5f &&
		       fabsf(goal.shoulder[0]) + fabsf(goal.shoulder[1]) + fabsf(goal.shoulder[2]) < 100.0f;
		/* (goals the solver takes: positions within 100 km, bones up to 100 m; a
		 * shoulder within 100 m keeps float precision for the length check) */
		if (sane)
			assert_true(ik_bone_length_error(&goal, &pose) < 1e-4f);
		else
			held++;
	}
	printf("hostile input: 200000 steps, %ld with an unusable goal held the last pose, no NaN\n", held);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_hostile_input_never_gives_nan),
		cmocka_unit_test(test_switch_fades_without_pop),
		cmocka_unit_test(test_switch_during_a_fade_is_continuous),
		cmocka_unit_test(test_bad_goal_holds_the_last_pose),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

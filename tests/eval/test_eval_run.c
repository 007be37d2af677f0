/* The eval run loop on synthetic clips with known answers: a trace whose
 * truth is the avatar's own output scores zero; a known offset in the truth
 * scores exactly that offset; a truth running ahead by a known time scores
 * that lag; the baselines really replace the arms. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <cglm/cglm.h>

#include "eval_run.h"
#include "scripted_motion.h"

#define RATE 90.0
#define SECONDS 8.0
#define SKIP 90 /* the first second is not scored */

typedef void (*truth_edit)(eb_pose truth[EB_JOINT_COUNT]);

/* The scripted motion as a trace, the truth recorded from an avatar of
 * `config` fed the same input `ahead` frames later. */
static void make_clip(const eb_config *config, int ahead, truth_edit edit, ebt_eval_clip *out)
{
	size_t n = (size_t)(SECONDS * RATE);
	eb_input *inputs = calloc(n + (size_t)ahead, sizeof(*inputs));
	assert_non_null(inputs);
	for (size_t i = 0; i < n + (size_t)ahead; i++)
		ebt_scripted_motion((double)i / RATE, NULL, config, &inputs[i]);
	eb_avatar *recorder = eb_avatar_create(config, NULL);
	assert_non_null(recorder);
	ebt_trace trace;
	assert_true(ebt_trace_init(&trace, RATE, "test", "none", NULL));
	ebt_frame *frames = calloc(n + (size_t)ahead, sizeof(*frames));
	assert_non_null(frames);
	for (size_t i = 0; i < n + (size_t)ahead; i++) {
		eb_avatar_step(recorder, &inputs[i], i > 0 ? (float)(1.0 / RATE) : 0.0f);
		ebt_frame *f = &frames[i];
		ebt_frame_init(f);
		f->time = (double)i / RATE;
		f->head.pose = inputs[i].head;
		f->head.valid = inputs[i].head_valid;
		for (int s = 0; s < EB_SIDE_COUNT; s++) {
			f->hands[s].grip.pose = inputs[i].grip[s];
			f->hands[s].grip.valid = inputs[i].grip_valid[s];
			f->hands[s].aim = f->hands[s].grip;
		}
		const eb_joint_state *j = eb_avatar_joints(recorder);
		for (int k = 0; k < EB_JOINT_COUNT; k++)
			f->truth[k] = j[k].pose;
		f->truth_mask = (1u << EB_JOINT_COUNT) - 1u;
	}
	for (size_t i = 0; i < n; i++) {
		memcpy(frames[i].truth, frames[i + (size_t)ahead].truth, sizeof(frames[i].truth));
		if (edit != NULL)
			edit(frames[i].truth);
		assert_true(ebt_trace_append(&trace, &frames[i], NULL, 0));
	}
	char err[256];
	assert_true(ebt_eval_clip_from_trace(&trace, "scripted", SKIP, out, err, sizeof(err)));
	eb_avatar_destroy(recorder);
	free(frames);
	free(inputs);
}

static void setup_for(ebt_eval_setup *s, ebt_eval_arm_method arms, eb_arm_solver_kind kind,
                      eb_forward_kind forward)
{
	memset(s, 0, sizeof(*s));
	s->arms = arms;
	eb_config_init_default(&s->config);
	s->config.arm_solver = kind;
	s->config.forward = forward;
}

static void run(const ebt_eval_clip *clip, const ebt_eval_setup *s, ebt_eval_result *r)
{
	char err[256];
	assert_true(ebt_eval_run(clip, s, r, err, sizeof(err)));
	assert_int_equal(r->frames, (size_t)(SECONDS * RATE) - SKIP);
}

static void own_output_scores_zero(void **state)
{
	(void)state;
	for (int k = 0; k < EB_ARM_SOLVER_COUNT; k++) {
		for (int f = 0; f < EB_FORWARD_COUNT; f++) {
			ebt_eval_setup s;
			setup_for(&s, EBT_EVAL_ARMS_SOLVER, (eb_arm_solver_kind)k, (eb_forward_kind)f);
			ebt_eval_clip clip;
			make_clip(&s.config, 0, NULL, &clip);
			ebt_eval_result r;
			run(&clip, &s, &r);
			const ebt_eval_stats *st = r.summary.stats;
			for (int m = 0; m < EBT_EVAL_METRIC_COUNT; m++)
				assert_true(st[m].max < 1e-3);
			assert_true(st[EBT_EVAL_WRIST_ALL].count == 2 * r.frames);
			assert_float_equal(r.summary.jitter, 1.0, 1e-9);
			assert_true(r.summary.has_lag);
			assert_float_equal(r.summary.lag_ms, 0.0, 0.1);
			ebt_eval_result_fini(&r);
			ebt_eval_clip_fini(&clip);
		}
	}
}

static void shift_elbows(eb_pose truth[EB_JOINT_COUNT])
{
	truth[EB_JOINT_LEFT_LOWER_ARM].position[0] += 0.03f;
	truth[EB_JOINT_RIGHT_LOWER_ARM].position[2] -= 0.03f;
}

static void turn_chest(eb_pose truth[EB_JOINT_COUNT])
{
	versor q;
	glm_quatv(q, glm_rad(10.0f), (vec3){0.0f, 1.0f, 0.0f});
	glm_quat_mul(q, truth[EB_JOINT_CHEST].orientation, truth[EB_JOINT_CHEST].orientation);
}

static void known_offsets_score_that_offset(void **state)
{
	(void)state;
	ebt_eval_setup s;
	setup_for(&s, EBT_EVAL_ARMS_SOLVER, EB_ARM_SOLVER_TWO_BONE, EB_FORWARD_HISTORY);
	ebt_eval_clip clip;
	make_clip(&s.config, 0, shift_elbows, &clip);
	ebt_eval_result r;
	run(&clip, &s, &r);
	const ebt_eval_stats *st = r.summary.stats;
	assert_float_equal(st[EBT_EVAL_ELBOW].mean, 3.0, 1e-3);
	assert_float_equal(st[EBT_EVAL_ELBOW].median, 3.0, 1e-3);
	assert_float_equal(st[EBT_EVAL_ELBOW].p95, 3.0, 1e-3);
	assert_true(st[EBT_EVAL_SHOULDER].max < 1e-3);
	assert_true(st[EBT_EVAL_WRIST_ALL].max < 1e-3);
	ebt_eval_result_fini(&r);
	ebt_eval_clip_fini(&clip);

	make_clip(&s.config, 0, turn_chest, &clip);
	run(&clip, &s, &r);
	assert_float_equal(r.summary.stats[EBT_EVAL_YAW].mean, 10.0, 0.01);
	assert_float_equal(r.summary.stats[EBT_EVAL_YAW].max, 10.0, 0.01);
	assert_true(r.summary.stats[EBT_EVAL_ELBOW].max < 1e-3);
	ebt_eval_result_fini(&r);
	ebt_eval_clip_fini(&clip);
}

static void truth_ahead_scores_that_lag(void **state)
{
	(void)state;
	ebt_eval_setup s;
	setup_for(&s, EBT_EVAL_ARMS_SOLVER, EB_ARM_SOLVER_FABRIK, EB_FORWARD_SLERP);
	ebt_eval_clip clip;
	make_clip(&s.config, 4, NULL, &clip);
	ebt_eval_result r;
	run(&clip, &s, &r);
	assert_true(r.summary.has_lag && r.summary.has_yaw_lag);
	assert_float_equal(r.summary.lag_ms, 4000.0 / RATE, 2.0);
	assert_float_equal(r.summary.yaw_lag_ms, 4000.0 / RATE, 3.0);
	assert_true(r.summary.stats[EBT_EVAL_WRIST_ALL].mean > 1.0); /* 4 frames behind: mm off */
	ebt_eval_result_fini(&r);
	ebt_eval_clip_fini(&clip);
}

static void baselines_replace_the_arms(void **state)
{
	(void)state;
	ebt_eval_setup own, bone, ccd;
	setup_for(&own, EBT_EVAL_ARMS_SOLVER, EB_ARM_SOLVER_TWO_BONE, EB_FORWARD_HISTORY);
	setup_for(&bone, EBT_EVAL_ARMS_BASELINE_TWO_BONE, EB_ARM_SOLVER_TWO_BONE, EB_FORWARD_HISTORY);
	setup_for(&ccd, EBT_EVAL_ARMS_BASELINE_CCD, EB_ARM_SOLVER_CCD, EB_FORWARD_HISTORY);
	ebt_eval_clip clip;
	make_clip(&own.config, 0, NULL, &clip);
	ebt_eval_result rb, rc;
	run(&clip, &bone, &rb);
	run(&clip, &ccd, &rc);
	/* same torso as the avatar's */
	assert_true(rb.summary.stats[EBT_EVAL_SHOULDER].max < 1e-3);
	assert_true(rc.summary.stats[EBT_EVAL_SHOULDER].max < 1e-3);
	/* an unlimited two-bone puts every reachable wrist on its target */
	assert_true(rb.summary.stats[EBT_EVAL_WRIST].count > 0);
	assert_true(rb.summary.stats[EBT_EVAL_WRIST].max < 0.5);
	/* one fixed pole bends the elbows elsewhere than the avatar's poles */
	assert_true(rb.summary.stats[EBT_EVAL_ELBOW].mean > 1.0);
	/* the damped CCD trails the controllers */
	assert_true(rc.summary.has_lag && rc.summary.lag_ms > 5.0);
	assert_true(rc.summary.stats[EBT_EVAL_WRIST].mean > 1.0);
	ebt_eval_result_fini(&rb);
	ebt_eval_result_fini(&rc);

	/* undamped, the CCD baseline reaches (its elbow is a ball joint: no limits) */
	ccd.config.ccd_damping_seconds = 0.0f;
	ccd.config.ik_max_iterations = 100;
	run(&clip, &ccd, &rc);
	assert_true(rc.summary.stats[EBT_EVAL_WRIST].p95 < 1.0);
	ebt_eval_result_fini(&rc);
	ebt_eval_clip_fini(&clip);
}

static void pooled_statistics_weight_every_frame(void **state)
{
	(void)state;
	ebt_eval_setup s;
	setup_for(&s, EBT_EVAL_ARMS_SOLVER, EB_ARM_SOLVER_TWO_BONE, EB_FORWARD_HISTORY);
	ebt_eval_clip a, b;
	make_clip(&s.config, 0, NULL, &a);
	make_clip(&s.config, 0, shift_elbows, &b);
	ebt_eval_result r[2];
	run(&a, &s, &r[0]);
	run(&b, &s, &r[1]);
	ebt_eval_summary pooled;
	assert_true(ebt_eval_pool(r, 2, &pooled));
	/* half the samples 0, half 3 cm */
	assert_float_equal(pooled.stats[EBT_EVAL_ELBOW].mean, 1.5, 1e-3);
	assert_float_equal(pooled.stats[EBT_EVAL_ELBOW].p95, 3.0, 1e-3);
	assert_int_equal(pooled.stats[EBT_EVAL_ELBOW].count, 2 * (r[0].frames + r[1].frames));
	ebt_eval_result_fini(&r[0]);
	ebt_eval_result_fini(&r[1]);
	ebt_eval_clip_fini(&a);
	ebt_eval_clip_fini(&b);
}

static void worst_frames_are_the_largest_and_apart(void **state)
{
	(void)state;
	/* 10 frames at 10 Hz, both arms; peaks at frame 2 (right, 9 cm), frame 3
	 * (left, 8 cm: too close to frame 2) and frame 7 (left, 5 cm) */
	float elbow[20] = {0};
	elbow[2 * 2 + 1] = 9.0f;
	elbow[2 * 3 + 0] = 8.0f;
	elbow[2 * 7 + 0] = 5.0f;
	elbow[2 * 9 + 1] = NAN;
	ebt_eval_result r = {.frames = 10, .frame_rate = 10.0};
	r.error[EBT_EVAL_ELBOW] = elbow;
	size_t picked[3];
	ebt_eval_worst_frames(&r, 3, 0.25, picked);
	assert_int_equal(picked[0], 2 * 2 + 1);
	assert_int_equal(picked[1], 2 * 7 + 0);
	assert_int_not_equal(picked[2] / 2, 2);
	assert_int_not_equal(picked[2] / 2, 3);
	ebt_eval_worst_frames(&r, 3, 0.0, picked);
	assert_int_equal(picked[1], 2 * 3 + 0); /* no spacing: the next largest */
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(own_output_scores_zero),
		cmocka_unit_test(known_offsets_score_that_offset),
		cmocka_unit_test(truth_ahead_scores_that_lag),
		cmocka_unit_test(baselines_replace_the_arms),
		cmocka_unit_test(pooled_statistics_weight_every_frame),
		cmocka_unit_test(worst_frames_are_the_largest_and_apart),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

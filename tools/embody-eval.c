/* embody-eval: how close the avatar comes to motion-capture ground truth.
 *   embody-eval [--solver NAME] [--estimator NAME] [--oracle] [--true-torso] [--rate HZ]
 *               [--map JOINTS.json] [--json FILE] [--plots DIR] FILE.bvh...
 * Every clip goes through bvh2trace's conversion (tools/bvh/bvh_to_trace.h);
 * --map names the joints as bvh2trace --map does (for every clip).
 * --oracle and --true-torso are diagnostics (eval_oracle.h, eval_run.h).
 * Without --solver every arm solver with every estimator runs, and the two
 * reference baselines (baseline_two_bone with the history estimator,
 * baseline_ccd with slerp, as in the reference's two avatars). Prints
 * Markdown tables on stdout; docs/accuracy.md is made from them. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eval_clip.h"
#include "eval_json.h"
#include "eval_plot.h"
#include "eval_run.h"
#include "solver_options.h"

#define MAX_RUNS 16
#define WORST_FRAMES 5

static void usage(FILE *out)
{
	fputs("usage: embody-eval [--solver two_bone|ccd|fabrik|baseline_two_bone|baseline_ccd]\n"
	      "                   [--estimator history|slerp] [--oracle] [--true-torso] [--rate HZ]\n"
	      "                   [--map JOINTS.json] [--json FILE] [--plots DIR] FILE.bvh...\n",
	      out);
}

typedef struct options {
	bool has_solver, has_estimator, oracle, true_torso;
	ebt_eval_arm_method arms;
	eb_config config; /* arm_solver / forward as chosen */
	double rate;
	const char *json, *plots, *map;
	const char **files;
	int file_count;
} options;

static int parse(int argc, char **argv, options *o)
{
	memset(o, 0, sizeof(*o));
	eb_config_init_default(&o->config);
	o->rate = 90.0;
	o->files = calloc((size_t)argc, sizeof(char *));
	if (o->files == NULL)
		return -1;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			return 1;
		}
		if (strcmp(a, "--oracle") == 0) {
			o->oracle = true;
			continue;
		}
		if (strcmp(a, "--true-torso") == 0) {
			o->true_torso = true;
			continue;
		}
		if (strcmp(a, "--solver") == 0 && i + 1 < argc &&
		    (strcmp(argv[i + 1], "baseline_two_bone") == 0 || strcmp(argv[i + 1], "baseline_ccd") == 0)) {
			o->has_solver = true;
			o->arms = strcmp(argv[i + 1], "baseline_ccd") == 0 ? EBT_EVAL_ARMS_BASELINE_CCD
			                                                    : EBT_EVAL_ARMS_BASELINE_TWO_BONE;
			i++;
			continue;
		}
		int used = ebt_parse_solver_option(argc, argv, i, &o->config);
		if (used < 0) {
			fprintf(stderr, "embody-eval: (or --solver baseline_two_bone|baseline_ccd)\n");
			return -1;
		}
		if (used > 0) {
			if (strcmp(a, "--solver") == 0) {
				o->has_solver = true;
				o->arms = EBT_EVAL_ARMS_SOLVER;
			} else {
				o->has_estimator = true;
			}
			i += used - 1;
			continue;
		}
		bool takes_value = strcmp(a, "--json") == 0 || strcmp(a, "--plots") == 0 ||
		                   strcmp(a, "--rate") == 0 || strcmp(a, "--map") == 0;
		if (takes_value && i + 1 >= argc) {
			fprintf(stderr, "embody-eval: %s needs a value\n", a);
			return -1;
		}
		if (strcmp(a, "--json") == 0) {
			o->json = argv[++i];
		} else if (strcmp(a, "--map") == 0) {
			o->map = argv[++i];
		} else if (strcmp(a, "--plots") == 0) {
			o->plots = argv[++i];
		} else if (strcmp(a, "--rate") == 0) {
			char *end = NULL;
			errno = 0;
			o->rate = strtod(argv[++i], &end);
			if (end == argv[i] || *end != '\0' || errno != 0 || !(o->rate >= 1.0 && o->rate <= 2000.0)) {
				fprintf(stderr, "embody-eval: --rate is frames per second from 1 to 2000, not '%s'\n",
				        argv[i]);
				return -1;
			}
		} else if (a[0] == '-') {
			fprintf(stderr, "embody-eval: unknown option %s\n", a);
			usage(stderr);
			return -1;
		} else {
			o->files[o->file_count++] = a;
		}
	}
	if (o->file_count == 0) {
		usage(stderr);
		return -1;
	}
	return 0;
}

static void add_setup(ebt_eval_setup *setups, int *count, const options *o, ebt_eval_arm_method arms,
                      eb_arm_solver_kind kind, eb_forward_kind forward)
{
	ebt_eval_setup *s = &setups[(*count)++];
	s->arms = arms;
	eb_config_init_default(&s->config);
	s->config.arm_solver = kind;
	s->config.forward = forward;
	s->oracle = o->oracle;
	s->true_torso = o->true_torso;
}

/* The reference's baselines run with their own avatar's estimator unless one is given. */
static int make_setups(const options *o, ebt_eval_setup *setups)
{
	int n = 0;
	for (int k = 0; k < EB_ARM_SOLVER_COUNT; k++) {
		if (o->has_solver && (o->arms != EBT_EVAL_ARMS_SOLVER || o->config.arm_solver != (eb_arm_solver_kind)k))
			continue;
		for (int f = 0; f < EB_FORWARD_COUNT; f++)
			if (!o->has_estimator || o->config.forward == (eb_forward_kind)f)
				add_setup(setups, &n, o, EBT_EVAL_ARMS_SOLVER, (eb_arm_solver_kind)k, (eb_forward_kind)f);
	}
	const ebt_eval_arm_method baselines[] = {EBT_EVAL_ARMS_BASELINE_TWO_BONE, EBT_EVAL_ARMS_BASELINE_CCD};
	const eb_forward_kind own[] = {EB_FORWARD_HISTORY, EB_FORWARD_SLERP};
	for (int b = 0; b < 2; b++) {
		if (o->has_solver && o->arms != baselines[b])
			continue;
		add_setup(setups, &n, o, baselines[b],
		          baselines[b] == EBT_EVAL_ARMS_BASELINE_CCD ? EB_ARM_SOLVER_CCD : EB_ARM_SOLVER_TWO_BONE,
		          o->has_estimator ? o->config.forward : own[b]);
	}
	return n;
}

static const char *setup_label(const ebt_eval_setup *s, char *buf, size_t size)
{
	snprintf(buf, size, "%s / %s", ebt_eval_arms_name(s->arms, s->config.arm_solver),
	         ebt_estimator_name(s->config.forward));
	return buf;
}

static void print_lag(const char *fmt, bool has, double v)
{
	if (has)
		printf(fmt, fabs(v) < 0.5 ? 0.0 : v); /* no "-0" */
	else
		printf(" – |");
}

static void print_overall(const ebt_eval_run_set *runs, int count)
{
	printf("| solver / estimator | shoulder cm mean | elbow cm mean | elbow cm median | elbow cm p95 "
	       "| wrist mm mean (reachable) | wrist mm p95 (reachable) | reachable wrists within 5 mm "
	       "| reachable | wrist mm mean (all) | hand ° mean | yaw ° mean | yaw ° p95 | chest cm mean "
	       "| neck cm mean | jitter | lag ms | yaw lag ms |\n");
	printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
	char label[64];
	for (int i = 0; i < count; i++) {
		const ebt_eval_summary *s = &runs[i].overall;
		const ebt_eval_stats *st = s->stats;
		printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f%% | %.1f%% | %.1f | %.1f | %.1f "
		       "| %.1f | %.2f | %.2f | %.2f |",
		       setup_label(&runs[i].setup, label, sizeof(label)), st[EBT_EVAL_SHOULDER].mean,
		       st[EBT_EVAL_ELBOW].mean, st[EBT_EVAL_ELBOW].median, st[EBT_EVAL_ELBOW].p95,
		       st[EBT_EVAL_WRIST].mean, st[EBT_EVAL_WRIST].p95, 100.0 * s->wrist_within_5mm,
		       100.0 * s->reachable_share,
		       st[EBT_EVAL_WRIST_ALL].mean, st[EBT_EVAL_WRIST_ANGLE].mean, st[EBT_EVAL_YAW].mean,
		       st[EBT_EVAL_YAW].p95, st[EBT_EVAL_CHEST].mean, st[EBT_EVAL_NECK].mean, s->jitter);
		print_lag(" %.0f |", s->has_lag, s->lag_ms);
		print_lag(" %.0f |\n", s->has_yaw_lag, s->yaw_lag_ms);
	}
}

static void print_clips(const ebt_eval_run_set *runs, int count, const ebt_eval_clip *clips,
                        int clip_count)
{
	char label[64];
	printf("| clip | solver / estimator | shoulder cm mean | elbow cm mean | elbow cm p95 "
	       "| wrist mm mean (reachable) | wrist mm max (reachable) | reachable | yaw ° mean "
	       "| yaw ° p95 | jitter | lag ms |\n");
	printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
	for (int c = 0; c < clip_count; c++) {
		for (int i = 0; i < count; i++) {
			const ebt_eval_summary *s = &runs[i].results[c].summary;
			const ebt_eval_stats *st = s->stats;
			printf("| %s | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f%% | %.1f | %.1f | %.2f |",
			       clips[c].name, setup_label(&runs[i].setup, label, sizeof(label)),
			       st[EBT_EVAL_SHOULDER].mean, st[EBT_EVAL_ELBOW].mean, st[EBT_EVAL_ELBOW].p95,
			       st[EBT_EVAL_WRIST].mean, st[EBT_EVAL_WRIST].max, 100.0 * s->reachable_share,
			       st[EBT_EVAL_YAW].mean, st[EBT_EVAL_YAW].p95, s->jitter);
			print_lag(" %.0f |\n", s->has_lag, s->lag_ms);
		}
	}
}

static void print_calibration(const ebt_eval_run_set *run, const ebt_eval_clip *clips, int clip_count)
{
	printf("| clip | motion frames | converter's height / span (m) | body in force (m) "
	       "| upper / lower arm, true (m) | fitted (m) | calibration | true wrist bend ° mean / p95 |\n");
	printf("|---|---|---|---|---|---|---|---|\n");
	for (int c = 0; c < clip_count; c++) {
		const ebt_eval_result *r = &run->results[c];
		char status[64];
		if (r->calibrated)
			snprintf(status, sizeof(status), "completed%s", run->setup.oracle ? ", then the true arm lengths" : "");
		else
			snprintf(status, sizeof(status), "NOT completed (reason %d): default body",
			         (int)r->calibration_reason);
		printf("| %s | %zu | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %s | %.1f / %.1f |\n",
		       clips[c].name, r->frames, clips[c].body.height, clips[c].body.arm_span, r->body.height,
		       r->body.arm_span, clips[c].arms.upper_arm, clips[c].arms.lower_arm, r->upper_arm,
		       r->lower_arm, status, clips[c].wrist_bend.mean, clips[c].wrist_bend.p95);
	}
}

/* The best configuration: the lowest mean elbow error among the project's own solvers. */
static int best_run(const ebt_eval_run_set *runs, int count)
{
	int best = -1;
	for (int i = 0; i < count; i++) {
		if (runs[i].setup.arms != EBT_EVAL_ARMS_SOLVER)
			continue;
		if (best < 0 || runs[i].overall.stats[EBT_EVAL_ELBOW].mean < runs[best].overall.stats[EBT_EVAL_ELBOW].mean)
			best = i;
	}
	return best >= 0 ? best : 0;
}

static void target(const char *what, double value, const char *unit, double limit)
{
	printf("| %s | %.2f %s | ≤ %g %s | %s |\n", what, value, unit, limit, unit,
	       value <= limit ? "met" : "MISSED");
}

static void print_targets(const ebt_eval_run_set *run)
{
	char label[64];
	const ebt_eval_summary *s = &run->overall;
	printf("Targets, best configuration (%s, calibrated%s%s), all clips together:\n\n",
	       setup_label(&run->setup, label, sizeof(label)),
	       run->setup.oracle ? ", true arm lengths" : "", run->setup.true_torso ? ", true torso" : "");
	printf("| measure | value | target | |\n|---|---|---|---|\n");
	target("elbow error, mean", s->stats[EBT_EVAL_ELBOW].mean, "cm", 4.0);
	target("elbow error, p95", s->stats[EBT_EVAL_ELBOW].p95, "cm", 8.0);
	target("shoulder error, mean", s->stats[EBT_EVAL_SHOULDER].mean, "cm", 2.5);
	target("torso yaw error, mean", s->stats[EBT_EVAL_YAW].mean, "°", 8.0);
	target("wrist error when reachable, max", s->stats[EBT_EVAL_WRIST].max, "mm", 5.0);
	printf("\nReachable wrist targets within 5 mm: %.2f%% of %zu (%.1f%% of all arm samples are "
	       "reachable: the target no farther from the avatar's shoulder than its arm reaches, nor "
	       "nearer than its elbow bends).\n",
	       100.0 * s->wrist_within_5mm, s->stats[EBT_EVAL_WRIST].count, 100.0 * s->reachable_share);
}

/* `joint` from `shoulder` in centimetres, in the true chest's heading frame:
 * out (away from the midline), up, back. */
static void from_shoulder(const vec3 *p, int side, eb_joint joint, float yaw, char *buf, size_t size)
{
	eb_joint shoulder = side ? EB_JOINT_RIGHT_UPPER_ARM : EB_JOINT_LEFT_UPPER_ARM;
	float dx = p[joint][0] - p[shoulder][0], dy = p[joint][1] - p[shoulder][1];
	float dz = p[joint][2] - p[shoulder][2];
	float c = cosf(yaw), s = sinf(yaw);
	float out = (side ? 1.0f : -1.0f) * (c * dx - s * dz), back = s * dx + c * dz;
	snprintf(buf, size, "%+.0f, %+.0f, %+.0f", 100.0f * out, 100.0f * dy, 100.0f * back);
}

/* Frames with the largest elbow error, at least 0.5 s apart, with where the
 * elbow and wrist were (truth) and where the avatar put the elbow. */
static void print_worst(const ebt_eval_run_set *run, const ebt_eval_clip *clips, int clip_count)
{
	char label[64];
	printf("Worst elbow frames of %s (clip time = seconds into the BVH motion; positions "
	       "from that skeleton's own shoulder in cm as out, up, back, in the true chest's "
	       "heading frame):\n\n",
	       setup_label(&run->setup, label, sizeof(label)));
	printf("| clip | clip time s | arm | elbow cm | shoulder cm | wrist mm | yaw ° | true wrist "
	       "| true elbow | avatar's elbow |\n");
	printf("|---|---|---|---|---|---|---|---|---|---|\n");
	for (int c = 0; c < clip_count; c++) {
		size_t picked[WORST_FRAMES];
		ebt_eval_worst_frames(&run->results[c], WORST_FRAMES, 0.5, picked);
		for (int w = 0; w < WORST_FRAMES; w++) {
			if (picked[w] == (size_t)-1)
				continue;
			const ebt_eval_result *r = &run->results[c];
			size_t i = picked[w], k = i / 2;
			int side = (int)(i % 2);
			eb_joint elbow = side ? EB_JOINT_RIGHT_LOWER_ARM : EB_JOINT_LEFT_LOWER_ARM;
			eb_joint wrist = side ? EB_JOINT_RIGHT_HAND : EB_JOINT_LEFT_HAND;
			const vec3 *t = (const vec3 *)r->truth + k * EB_JOINT_COUNT;
			const vec3 *e = (const vec3 *)r->estimate + k * EB_JOINT_COUNT;
			char tw[48], te[48], ee[48];
			from_shoulder(t, side, wrist, r->truth_yaw[k], tw, sizeof(tw));
			from_shoulder(t, side, elbow, r->truth_yaw[k], te, sizeof(te));
			from_shoulder(e, side, elbow, r->truth_yaw[k], ee, sizeof(ee));
			printf("| %s | %.2f | %s | %.1f | %.1f | %.1f | %.1f | %s | %s | %s |\n", clips[c].name,
			       (double)k / r->frame_rate, side ? "right" : "left", r->error[EBT_EVAL_ELBOW][i],
			       r->error[EBT_EVAL_SHOULDER][i], r->error[EBT_EVAL_WRIST_ALL][i],
			       r->error[EBT_EVAL_YAW][k], tw, te, ee);
		}
	}
}

int main(int argc, char **argv)
{
	options o;
	int parsed = parse(argc, argv, &o);
	if (parsed != 0) {
		free(o.files);
		return parsed > 0 ? 0 : 2;
	}
	char err[512];
	ebt_eval_clip *clips = calloc((size_t)o.file_count, sizeof(*clips));
	ebt_eval_setup setups[MAX_RUNS];
	int run_count = make_setups(&o, setups);
	ebt_eval_run_set *runs = calloc((size_t)run_count, sizeof(*runs));
	int status = clips != NULL && runs != NULL ? 0 : 1;
	int loaded = 0;
	for (; status == 0 && loaded < o.file_count; loaded++) {
		if (!ebt_eval_clip_load(o.files[loaded], o.map, o.rate, &clips[loaded], err, sizeof(err))) {
			fprintf(stderr, "embody-eval: %s\n", err);
			status = 1;
			break;
		}
	}
	for (int i = 0; status == 0 && i < run_count; i++) {
		runs[i].setup = setups[i];
		runs[i].results = calloc((size_t)o.file_count, sizeof(ebt_eval_result));
		if (runs[i].results == NULL) {
			status = 1;
			break;
		}
		for (int c = 0; status == 0 && c < o.file_count; c++)
			if (!ebt_eval_run(&clips[c], &setups[i], &runs[i].results[c], err, sizeof(err))) {
				fprintf(stderr, "embody-eval: %s\n", err);
				status = 1;
			}
		if (status == 0 && !ebt_eval_pool(runs[i].results, (size_t)o.file_count, &runs[i].overall))
			status = 1;
	}
	if (status == 0) {
		int best = best_run(runs, run_count);
		printf("Clips (%.0f Hz; %s%s):\n\n", o.rate,
		       o.oracle ? "oracle: calibrated, then the true upper and lower arm lengths"
		                : "the avatar calibrates from the converter's T-pose",
		       o.true_torso ? "; the arms hang from the TRUE torso" : "");
		print_calibration(&runs[best], clips, o.file_count);
		printf("\n");
		print_targets(&runs[best]);
		printf("\nAll clips together:\n\n");
		print_overall(runs, run_count);
		printf("\nPer clip:\n\n");
		print_clips(runs, run_count, clips, o.file_count);
		printf("\n");
		print_worst(&runs[best], clips, o.file_count);
		if (o.json != NULL) {
			char *text = ebt_eval_json(runs, (size_t)run_count, clips, (size_t)o.file_count);
			FILE *f = text != NULL ? fopen(o.json, "w") : NULL;
			bool ok = f != NULL && fputs(text, f) >= 0 && fputc('\n', f) != EOF;
			ok = f != NULL && fclose(f) == 0 && ok;
			if (!ok) {
				fprintf(stderr, "embody-eval: cannot write %s\n", o.json);
				status = 1;
			}
			free(text);
		}
		if (o.plots != NULL && !ebt_eval_plots(o.plots, runs, (size_t)run_count, (size_t)best, clips,
		                                       (size_t)o.file_count, err, sizeof(err))) {
			fprintf(stderr, "embody-eval: %s\n", err);
			status = 1;
		}
	}
	for (int i = 0; runs != NULL && i < run_count; i++) {
		for (int c = 0; runs[i].results != NULL && c < o.file_count; c++)
			ebt_eval_result_fini(&runs[i].results[c]);
		free(runs[i].results);
	}
	for (int c = 0; clips != NULL && c < loaded; c++)
		ebt_eval_clip_fini(&clips[c]);
	free(runs);
	free(clips);
	free(o.files);
	return status;
}

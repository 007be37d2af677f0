/* embody-bench: steps the scripted motion through one avatar and reports the
 * time per eb_avatar_step. Inputs are precomputed; only the step is timed.
 * The last line is `step_ns_median=<N>`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "embody/avatar.h"
#include "scripted_motion.h"
#include "solver_options.h"

#define RATE 90.0
#define BATCH 100

static double
now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static int
compare_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

int
main(int argc, char **argv)
{
	eb_config config;
	eb_config_init_default(&config);
	long steps = 200000;
	for (int i = 1; i < argc; i++) {
		int used = ebt_parse_solver_option(argc, argv, i, &config);
		if (used < 0)
			return 2;
		if (used > 0) {
			i += used - 1;
		} else if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
			steps = atol(argv[++i]);
		} else {
			fprintf(stderr,
			        "usage: %s [--steps N] [--solver two_bone|ccd|fabrik] [--estimator history|slerp]\n",
			        argv[0]);
			return strcmp(argv[i], "--help") == 0 ? 0 : 2;
		}
	}
	if (steps < BATCH || steps > 100000000L) {
		fprintf(stderr, "embody-bench: --steps must be %d..100000000\n", BATCH);
		return 2;
	}

	const int frames = (int)(EBT_MOTION_SECONDS * RATE);
	eb_input *inputs = malloc(sizeof(*inputs) * frames);
	long batches = steps / BATCH;
	double *batch_ns = malloc(sizeof(*batch_ns) * batches);
	eb_avatar *avatar = eb_avatar_create(&config, NULL);
	if (inputs == NULL || batch_ns == NULL || avatar == NULL) {
		fprintf(stderr, "embody-bench: out of memory\n");
		return 1;
	}
	for (int f = 0; f < frames; f++)
		ebt_scripted_motion(f / RATE, NULL, &config, &inputs[f]);

	const float dt = (float)(1.0 / RATE);
	int f = 0;
	double total = 0.0;
	for (long b = 0; b < batches; b++) {
		double start = now_ns();
		for (int s = 0; s < BATCH; s++) {
			eb_avatar_step(avatar, &inputs[f], dt);
			if (++f == frames)
				f = 0;
		}
		batch_ns[b] = (now_ns() - start) / BATCH;
		total += batch_ns[b];
	}
	/* Keep the result observable so the steps cannot be optimised away. */
	volatile float sink = eb_avatar_joints(avatar)[EB_JOINT_LEFT_HAND].pose.position[0];
	(void)sink;

	qsort(batch_ns, batches, sizeof(*batch_ns), compare_double);
	printf("solver=%s estimator=%s steps=%ld batch=%d\n", ebt_solver_name(config.arm_solver),
	       ebt_estimator_name(config.forward), batches * BATCH, BATCH);
	/* The best batch shows the step's cost with the least interference from other load. */
	printf("step_ns_min=%.0f\n", batch_ns[0]);
	printf("step_ns_mean=%.0f\n", total / batches);
	printf("step_ns_p99=%.0f\n", batch_ns[(long)(0.99 * (batches - 1))]);
	printf("step_ns_median=%.0f\n", batch_ns[batches / 2]);
	eb_avatar_destroy(avatar);
	free(batch_ns);
	free(inputs);
	return 0;
}

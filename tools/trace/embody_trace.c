/* embody-trace: check traces and look inside them.
 *   embody-trace check FILE...       one line per file: a summary, or the error
 *   embody-trace sample FILE SECONDS the state at that time, as a one-frame trace
 * Exit status 0 when every file is good, 1 otherwise, 2 on bad arguments. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trace.h"

static int usage(void)
{
	fprintf(stderr, "usage: embody-trace check FILE...\n"
	                "       embody-trace sample FILE SECONDS\n");
	return 2;
}

static void summary(const char *path, const ebt_trace *t)
{
	uint32_t truth = 0;
	size_t presses[EB_SIDE_COUNT] = {0, 0};
	size_t lost = 0;
	for (size_t i = 0; i < t->frame_count; i++) {
		const ebt_frame *f = &t->frames[i];
		truth |= f->truth_mask;
		lost += !f->head.valid || !f->hands[EB_SIDE_LEFT].grip.valid ||
		        !f->hands[EB_SIDE_RIGHT].grip.valid;
		for (int s = 0; s < EB_SIDE_COUNT; s++) {
			bool now = f->hands[s].buttons.primary;
			bool before = i > 0 && t->frames[i - 1].hands[s].buttons.primary;
			presses[s] += now && !before;
		}
	}
	printf("%s: ok, %zu frames, %.3f s from %.3f s, %g Hz nominal; %zu frames with "
	       "head or a grip untracked; A pressed %zu times, X %zu times; truth:",
	       path, t->frame_count, ebt_trace_duration(t), t->frames[0].time, t->frame_rate,
	       lost, presses[EB_SIDE_RIGHT], presses[EB_SIDE_LEFT]);
	if (truth == 0)
		printf(" none");
	for (int j = 0; j < EB_JOINT_COUNT; j++)
		if (truth & (1u << j))
			printf(" %s", eb_joint_name((eb_joint)j));
	printf("\n");
}

static int check(int count, char **paths)
{
	int status = 0;
	for (int i = 0; i < count; i++) {
		ebt_trace t;
		char err[EBT_ERR_SIZE];
		if (!ebt_trace_read_file(paths[i], &t, err, sizeof(err))) {
			fprintf(stderr, "%s\n", err);
			status = 1;
			continue;
		}
		summary(paths[i], &t);
		ebt_trace_fini(&t);
	}
	return status;
}

static int sample(const char *path, const char *seconds)
{
	char *end;
	double time = strtod(seconds, &end);
	if (end == seconds || *end != '\0')
		return usage();
	ebt_trace t, one;
	char err[EBT_ERR_SIZE];
	if (!ebt_trace_read_file(path, &t, err, sizeof(err))) {
		fprintf(stderr, "%s\n", err);
		return 1;
	}
	ebt_frame f;
	ebt_trace_sample(&t, time, &f);
	bool ok = ebt_trace_init(&one, t.frame_rate, t.source, t.licence, "sampled by embody-trace") &&
	          ebt_trace_append(&one, &f, err, sizeof(err));
	char *json = ok ? ebt_trace_to_json(&one, err, sizeof(err)) : NULL;
	if (json != NULL)
		fputs(json, stdout);
	else
		fprintf(stderr, "embody-trace: %s\n", err);
	free(json);
	ebt_trace_fini(&one);
	ebt_trace_fini(&t);
	return json != NULL ? 0 : 1;
}

int main(int argc, char **argv)
{
	if (argc >= 3 && strcmp(argv[1], "check") == 0)
		return check(argc - 2, argv + 2);
	if (argc == 4 && strcmp(argv[1], "sample") == 0)
		return sample(argv[2], argv[3]);
	return usage();
}

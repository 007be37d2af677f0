/* embody-trace as a user runs it: a summary for a good trace, the reader's
 * message (frame and field) and exit status 1 for a bad one, and the
 * interpolated state at any time. test_trace_tool EMBODY_TRACE */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "make_trace.h"

static const char *tool;
static char good[] = "/tmp/embody_test_tool_good_XXXXXX";
static char bad[] = "/tmp/embody_test_tool_bad_XXXXXX";
static ebt_trace trace;

static int run(const char *args, char *out, size_t size)
{
	char command[1024];
	snprintf(command, sizeof(command), "'%s' %s 2>&1", tool, args);
	FILE *p = popen(command, "r");
	assert_non_null(p);
	size_t n = fread(out, 1, size - 1, p);
	out[n] = '\0';
	int status = pclose(p);
	return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static int setup(void **state)
{
	(void)state;
	char err[EBT_ERR_SIZE];
	if (!make_trace_file(good, 20, 90.0, &trace))
		return -1;
	/* the same trace with frame 3's time renamed */
	char *json = ebt_trace_to_json(&trace, err, sizeof(err));
	char *line = json;
	for (int i = 0; i < 4 && line != NULL; i++)
		line = strchr(line, '\n') + 1;
	char *at = strstr(line, "\"time\"");
	at[1] = 'T';
	int fd = mkstemp(bad);
	if (fd < 0 || write(fd, json, strlen(json)) != (ssize_t)strlen(json))
		return -1;
	close(fd);
	free(json);
	return 0;
}

static int teardown(void **state)
{
	(void)state;
	make_trace_remove(good, &trace);
	remove(bad);
	return 0;
}

static void test_check(void **state)
{
	(void)state;
	char out[4096], args[256];
	snprintf(args, sizeof(args), "check '%s'", good);
	assert_int_equal(run(args, out, sizeof(out)), 0);
	assert_non_null(strstr(out, "ok, 20 frames"));
	assert_non_null(strstr(out, "truth: head"));
	snprintf(args, sizeof(args), "check '%s' '%s'", good, bad);
	assert_int_equal(run(args, out, sizeof(out)), 1);
	assert_non_null(strstr(out, "frame 3: field time: missing"));
	assert_int_equal(run("check", out, sizeof(out)), 2);
}

static void test_sample_between_frames(void **state)
{
	(void)state;
	char out[8192], args[256];
	double t = (trace.frames[4].time + trace.frames[5].time) / 2.0;
	snprintf(args, sizeof(args), "sample '%s' %.17g", good, t);
	assert_int_equal(run(args, out, sizeof(out)), 0);
	ebt_trace one;
	char err[EBT_ERR_SIZE];
	assert_true(ebt_trace_parse(out, strlen(out), &one, err, sizeof(err)));
	assert_int_equal(one.frame_count, 1);
	for (int i = 0; i < 3; i++)
		assert_float_equal(one.frames[0].head.pose.position[i],
		                   (trace.frames[4].head.pose.position[i] +
		                    trace.frames[5].head.pose.position[i]) / 2.0f,
		                   1e-6f);
	ebt_trace_fini(&one);
	snprintf(args, sizeof(args), "sample '%s' soon", good);
	assert_int_equal(run(args, out, sizeof(out)), 2);
}

int main(int argc, char **argv)
{
	if (argc != 2)
		return 2;
	tool = argv[1];
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_check),
		cmocka_unit_test(test_sample_between_frames),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}

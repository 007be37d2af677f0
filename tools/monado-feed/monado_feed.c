/* monado-feed: streams an embody trace into Monado's remote driver, so that
 * any OpenXR application on Monado (and embody's layer above it) sees the
 * trace's head, controllers and buttons. */
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "loopback.h"
#include "remote_packet.h"
#include "remote_stream.h"
#include "trace.h"

#define DEFAULT_PORT 4242 /* Monado's default for the remote driver */
#define GREETING_SECONDS 5.0

typedef enum pacing { PACING_REALTIME, PACING_STEP } pacing;

typedef struct options {
	const char *trace_path;
	const char *address;
	uint16_t port;
	pacing pacing;
	bool loop;
	double wait_seconds;
} options;

static void usage(FILE *to)
{
	fprintf(to,
	        "usage: monado-feed TRACE [--port N] [--address A] [--realtime|--step] [--loop]\n"
	        "                   [--wait SECONDS]\n"
	        "Streams an embody trace into Monado's remote driver (P_OVERRIDE_ACTIVE_CONFIG=remote).\n"
	        "  --port N        the remote driver's port (config_v0.json \"remote\".\"port\"; default %d)\n"
	        "  --address A     loopback address of the hub (default 127.0.0.1; nothing else is accepted)\n"
	        "  --realtime      send each frame at its trace time (default)\n"
	        "  --step          send the next frame for each line read on stdin and answer\n"
	        "                  \"frame INDEX TIME\" on stdout; stop at end of input or of the trace\n"
	        "  --loop          with --realtime, start over after the last frame until interrupted\n"
	        "  --wait SECONDS  keep retrying a refused connection this long (Monado starting up)\n"
	        "See docs/monado.md.\n",
	        DEFAULT_PORT);
}

static bool parse_number(const char *text, double lo, double hi, double *out)
{
	char *end = NULL;
	errno = 0;
	double v = strtod(text, &end);
	if (errno != 0 || end == text || *end != '\0' || !(v >= lo && v <= hi))
		return false;
	*out = v;
	return true;
}

static bool parse_options(int argc, char **argv, options *out)
{
	*out = (options){.address = "127.0.0.1", .port = DEFAULT_PORT, .pacing = PACING_REALTIME};
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		const char *value = i + 1 < argc ? argv[i + 1] : NULL;
		double number;
		if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
			usage(stdout);
			exit(0);
		} else if (strcmp(a, "--port") == 0) {
			if (value == NULL || !parse_number(value, 1, 65535, &number) || number != (int)number) {
				fprintf(stderr, "monado-feed: --port needs a port number 1..65535, not \"%s\"\n",
				        value ? value : "");
				return false;
			}
			out->port = (uint16_t)number;
			i++;
		} else if (strcmp(a, "--address") == 0) {
			if (value == NULL) {
				fprintf(stderr, "monado-feed: --address needs an address\n");
				return false;
			}
			out->address = value;
			i++;
		} else if (strcmp(a, "--wait") == 0) {
			if (value == NULL || !parse_number(value, 0, 3600, &number)) {
				fprintf(stderr, "monado-feed: --wait needs seconds 0..3600, not \"%s\"\n",
				        value ? value : "");
				return false;
			}
			out->wait_seconds = number;
			i++;
		} else if (strcmp(a, "--realtime") == 0) {
			out->pacing = PACING_REALTIME;
		} else if (strcmp(a, "--step") == 0) {
			out->pacing = PACING_STEP;
		} else if (strcmp(a, "--loop") == 0) {
			out->loop = true;
		} else if (a[0] == '-' && a[1] != '\0') {
			fprintf(stderr, "monado-feed: unknown option \"%s\"\n", a);
			return false;
		} else if (out->trace_path == NULL) {
			out->trace_path = a;
		} else {
			fprintf(stderr, "monado-feed: one trace only (got \"%s\" and \"%s\")\n",
			        out->trace_path, a);
			return false;
		}
	}
	if (out->trace_path == NULL) {
		fprintf(stderr, "monado-feed: no trace given\n");
		return false;
	}
	if (out->loop && out->pacing == PACING_STEP) {
		fprintf(stderr, "monado-feed: --loop goes with --realtime, not --step\n");
		return false;
	}
	return true;
}

static void sleep_until(const struct timespec *deadline)
{
	while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, deadline, NULL) == EINTR)
		;
}

static struct timespec add_seconds(struct timespec t, double seconds)
{
	double whole = (double)(long long)seconds;
	t.tv_sec += (time_t)whole;
	t.tv_nsec += (long)((seconds - whole) * 1e9);
	while (t.tv_nsec >= 1000000000L) {
		t.tv_nsec -= 1000000000L;
		t.tv_sec++;
	}
	return t;
}

static bool send_frame(int fd, const ebt_frame *frame, ebt_remote_data *last, size_t index)
{
	ebt_remote_data data;
	ebt_remote_from_frame(frame, last, &data);
	char err[EBT_ERR_SIZE];
	if (!ebt_remote_send(fd, &data, err, sizeof(err))) {
		fprintf(stderr, "monado-feed: frame %zu: %s\n", index, err);
		return false;
	}
	*last = data;
	return true;
}

static bool feed_realtime(int fd, const ebt_trace *trace, bool loop, ebt_remote_data *last)
{
	struct timespec start;
	clock_gettime(CLOCK_MONOTONIC, &start);
	double offset = 0.0;
	double period = ebt_trace_duration(trace) + 1.0 / trace->frame_rate;
	do {
		for (size_t i = 0; i < trace->frame_count; i++) {
			const ebt_frame *frame = &trace->frames[i];
			struct timespec at = add_seconds(start, offset + frame->time - trace->frames[0].time);
			sleep_until(&at);
			if (!send_frame(fd, frame, last, i))
				return false;
		}
		offset += period;
	} while (loop);
	return true;
}

static bool feed_step(int fd, const ebt_trace *trace, ebt_remote_data *last)
{
	char line[256];
	size_t i = 0;
	while (i < trace->frame_count && fgets(line, sizeof(line), stdin) != NULL) {
		if (!send_frame(fd, &trace->frames[i], last, i))
			return false;
		printf("frame %zu %.6f\n", i, trace->frames[i].time);
		fflush(stdout);
		i++;
	}
	return true;
}

int main(int argc, char **argv)
{
	options opt;
	if (!parse_options(argc, argv, &opt)) {
		usage(stderr);
		return 2;
	}
	/* Refuse a foreign address before reading anything. */
	if (!ebt_loopback_address_ok(opt.address)) {
		char err[512];
		ebt_loopback_connect(opt.address, opt.port, 0.0, err, sizeof(err));
		fprintf(stderr, "monado-feed: %s\n", err);
		return 2;
	}

	ebt_trace trace;
	char err[512];
	if (!ebt_trace_read_file(opt.trace_path, &trace, err, sizeof(err))) {
		fprintf(stderr, "monado-feed: %s\n", err); /* names the file */
		return 1;
	}
	if (trace.frame_count == 0) {
		fprintf(stderr, "monado-feed: %s: the trace has no frames\n", opt.trace_path);
		ebt_trace_fini(&trace);
		return 1;
	}

	signal(SIGPIPE, SIG_IGN);
	int fd = ebt_loopback_connect(opt.address, opt.port, opt.wait_seconds, err, sizeof(err));
	if (fd < 0) {
		fprintf(stderr, "monado-feed: %s\n", err);
		ebt_trace_fini(&trace);
		return 1;
	}
	ebt_remote_data reset, last;
	if (!ebt_remote_read_greeting(fd, GREETING_SECONDS, &reset, &last, err, sizeof(err))) {
		fprintf(stderr, "monado-feed: %s port %u: %s\n", opt.address, (unsigned)opt.port, err);
		close(fd);
		ebt_trace_fini(&trace);
		return 1;
	}

	bool ok = opt.pacing == PACING_STEP ? feed_step(fd, &trace, &last)
	                                    : feed_realtime(fd, &trace, opt.loop, &last);
	close(fd);
	ebt_trace_fini(&trace);
	return ok ? 0 : 1;
}

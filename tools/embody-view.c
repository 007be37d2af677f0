/* embody-view: draws the avatar as front, side and top "mirror" views to PNG
 * and/or SVG, from the live shared-memory block or from a JSON-lines file of
 * frames (embody-dump's output, the client's --avatar output). */
#include <errno.h>
#include <getopt.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cairo.h>
#include <cairo-svg.h>

#include "shm_name.h"
#include "shm_reader.h"
#include "shm_wait.h"
#include "view_draw.h"
#include "view_frame.h"
#include "view_jsonl.h"

enum { EXIT_USAGE = 1, EXIT_INPUT = 2, EXIT_OUTPUT = 3 };

static const char usage[] =
	"usage: embody-view [--input FILE | --pid PID] [-o DIR] [--name BASE] [--format png|svg|both]\n"
	"                   [--frames N] [--sequence] [--index K] [--interval MS] [--wait SECONDS]\n"
	"                   [--prefix NAME]\n"
	"Draws the embody avatar as front (mirror), side and top views with labelled joints and\n"
	"the body-forward arrow.\n"
	"  --input FILE    read frames from JSON lines (\"-\" for stdin): embody-dump --follow output\n"
	"                  or the client's --avatar output; default: the newest live block\n"
	"  --pid PID       read the live block of that process\n"
	"  -o DIR          output folder (default .; created if missing)\n"
	"  --name BASE     output file name without extension (default embody-view)\n"
	"  --format F      png (default), svg or both\n"
	"  --frames N      draw N frames: evenly spaced over the file, or N live snapshots\n"
	"                  --interval MS apart (default 100); one strip with a row per frame\n"
	"  --sequence      with --frames, write BASE-0001.png, BASE-0002.png, ... instead of a strip\n"
	"  --index K       with one frame from a file, draw frame K (0 first, -1 last: the default)\n"
	"  --wait SECONDS  wait this long for a live block and its first frame (default 0)\n"
	"  --prefix NAME   block name prefix (default \"" EBL_SHM_DEFAULT_PREFIX "\")\n"
	"Prints the path of every file written. Exit status: 0 ok, 1 usage, 2 bad or missing input,\n"
	"3 cannot write the output.\n";

typedef struct options {
	const char *input;
	long pid;
	const char *prefix;
	const char *directory;
	const char *name;
	bool png, svg;
	long frames;
	bool sequence;
	long index;
	double interval_ms;
	double wait_seconds;
} options;

static bool parse_long(const char *text, long min, long *out)
{
	char *end;
	errno = 0;
	long v = strtol(text, &end, 10);
	if (errno != 0 || end == text || *end != '\0' || v < min)
		return false;
	*out = v;
	return true;
}

static bool parse_double(const char *text, double *out)
{
	char *end;
	errno = 0;
	double v = strtod(text, &end);
	if (errno != 0 || end == text || *end != '\0' || !(v >= 0))
		return false;
	*out = v;
	return true;
}

/* mkdir -p */
static bool make_directory(const char *path)
{
	char buf[4096];
	if (snprintf(buf, sizeof(buf), "%s", path) >= (int)sizeof(buf))
		return false;
	for (char *p = buf + 1; *p != '\0'; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(buf, 0777) != 0 && errno != EEXIST)
			return false;
		*p = '/';
	}
	if (mkdir(buf, 0777) != 0 && errno != EEXIST)
		return false;
	struct stat st;
	return stat(buf, &st) == 0 && S_ISDIR(st.st_mode);
}

static void draw_rows(cairo_t *cr, const ebt_view_frame *frames, size_t count)
{
	for (size_t i = 0; i < count; i++)
		ebt_view_draw_row(cr, &frames[i], 0, (double)i * EBT_VIEW_ROW_HEIGHT);
}

static bool write_picture(const options *o, const char *base, const ebt_view_frame *frames, size_t count)
{
	int width = EBT_VIEW_ROW_WIDTH, height = (int)count * EBT_VIEW_ROW_HEIGHT;
	char path[4400];
	if (o->png) {
		snprintf(path, sizeof(path), "%s/%s.png", o->directory, base);
		cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
		cairo_t *cr = cairo_create(surface);
		draw_rows(cr, frames, count);
		cairo_status_t status = cairo_status(cr);
		cairo_destroy(cr);
		if (status == CAIRO_STATUS_SUCCESS)
			status = cairo_surface_write_to_png(surface, path);
		cairo_surface_destroy(surface);
		if (status != CAIRO_STATUS_SUCCESS) {
			fprintf(stderr, "embody-view: cannot write %s: %s\n", path, cairo_status_to_string(status));
			return false;
		}
		printf("%s\n", path);
	}
	if (o->svg) {
		snprintf(path, sizeof(path), "%s/%s.svg", o->directory, base);
		cairo_surface_t *surface = cairo_svg_surface_create(path, width, height);
		cairo_t *cr = cairo_create(surface);
		draw_rows(cr, frames, count);
		cairo_destroy(cr);
		cairo_surface_finish(surface);
		cairo_status_t status = cairo_surface_status(surface);
		cairo_surface_destroy(surface);
		if (status != CAIRO_STATUS_SUCCESS) {
			fprintf(stderr, "embody-view: cannot write %s: %s\n", path, cairo_status_to_string(status));
			return false;
		}
		printf("%s\n", path);
	}
	return true;
}

/* Picks the frames to draw from a whole file. */
static size_t select_from_file(const options *o, ebt_view_frame *all, size_t count, ebt_view_frame **out)
{
	size_t n = (size_t)o->frames < count ? (size_t)o->frames : count;
	*out = malloc(n * sizeof(**out));
	if (*out == NULL)
		return 0;
	if (n == 1) {
		long k = o->index < 0 ? (long)count + o->index : o->index;
		if (k < 0)
			k = 0;
		if ((size_t)k >= count)
			k = (long)count - 1;
		(*out)[0] = all[k];
		return 1;
	}
	for (size_t i = 0; i < n; i++)
		(*out)[i] = all[i * (count - 1) / (n - 1)];
	return n;
}

static size_t take_live(const options *o, ebt_view_frame **out)
{
	*out = NULL;
	double deadline = ebt_shm_clock_seconds() + o->wait_seconds;
	ebt_shm_reader *reader = NULL;
	ebt_shm_error error;
	ebt_shm_wait wait = { .prefix = o->prefix, .pid = o->pid, .deadline = deadline };
	ebt_shm_status s = ebt_shm_reader_open_waiting(&wait, &reader, &error);
	if (s != EBT_SHM_OK) {
		fprintf(stderr, "embody-view: %s\n", error.message);
		return 0;
	}
	ebt_view_frame *frames = calloc((size_t)o->frames, sizeof(*frames));
	ebt_shm_snapshot snapshot;
	size_t taken = 0;
	while (frames != NULL && taken < (size_t)o->frames) {
		s = ebt_shm_reader_read(reader, &snapshot);
		if (s == EBT_SHM_OK) {
			ebt_view_frame_from_snapshot(&snapshot, &frames[taken++]);
			if (taken < (size_t)o->frames)
				ebt_shm_sleep_ms(o->interval_ms);
			continue;
		}
		if ((s == EBT_SHM_NO_FRAME || s == EBT_SHM_BUSY) && ebt_shm_clock_seconds() < deadline) {
			ebt_shm_sleep_ms(10);
			continue;
		}
		fprintf(stderr, "embody-view: %s (pid %d): %s%s\n", ebt_shm_reader_name(reader), ebt_shm_reader_pid(reader),
			ebt_shm_status_string(s), taken > 0 ? "; drawing the frames taken so far" : "");
		break;
	}
	ebt_shm_reader_close(reader);
	*out = frames;
	return taken;
}

int main(int argc, char **argv)
{
	options o = { .directory = ".", .name = "embody-view", .png = true, .frames = 1, .index = -1,
		.interval_ms = 100.0 };
	static const struct option long_options[] = {
		{"input", required_argument, NULL, 'i'},
		{"pid", required_argument, NULL, 'p'},
		{"prefix", required_argument, NULL, 'P'},
		{"output", required_argument, NULL, 'o'},
		{"name", required_argument, NULL, 'N'},
		{"format", required_argument, NULL, 'F'},
		{"frames", required_argument, NULL, 'n'},
		{"sequence", no_argument, NULL, 's'},
		{"index", required_argument, NULL, 'k'},
		{"interval", required_argument, NULL, 'I'},
		{"wait", required_argument, NULL, 'w'},
		{"help", no_argument, NULL, 'h'},
		{NULL, 0, NULL, 0},
	};
	int c;
	while ((c = getopt_long(argc, argv, "o:", long_options, NULL)) != -1) {
		bool ok = true;
		switch (c) {
		case 'i': o.input = optarg; break;
		case 'p': ok = parse_long(optarg, 1, &o.pid); break;
		case 'P': o.prefix = optarg; ok = ebl_shm_prefix_valid(optarg); break;
		case 'o': o.directory = optarg; ok = optarg[0] != '\0'; break;
		case 'N': o.name = optarg; ok = optarg[0] != '\0' && strchr(optarg, '/') == NULL; break;
		case 'F':
			o.png = strcmp(optarg, "png") == 0 || strcmp(optarg, "both") == 0;
			o.svg = strcmp(optarg, "svg") == 0 || strcmp(optarg, "both") == 0;
			ok = o.png || o.svg;
			break;
		case 'n': ok = parse_long(optarg, 1, &o.frames) && o.frames <= 10000; break;
		case 's': o.sequence = true; break;
		case 'k': ok = parse_long(optarg, -1000000000L, &o.index); break;
		case 'I': ok = parse_double(optarg, &o.interval_ms); break;
		case 'w': ok = parse_double(optarg, &o.wait_seconds); break;
		case 'h': fputs(usage, stdout); return 0;
		default: fputs(usage, stderr); return EXIT_USAGE;
		}
		if (!ok) {
			fprintf(stderr, "embody-view: bad value '%s' for %s\n%s", optarg, argv[optind - 1], usage);
			return EXIT_USAGE;
		}
	}
	if (optind < argc) {
		fprintf(stderr, "embody-view: unexpected argument '%s'\n%s", argv[optind], usage);
		return EXIT_USAGE;
	}
	/* cairo images are at most 32767 pixels high */
	long strip_max = 32767 / EBT_VIEW_ROW_HEIGHT;
	if (!o.sequence && o.frames > strip_max) {
		fprintf(stderr, "embody-view: a strip holds at most %ld frames; use --sequence for %ld\n", strip_max,
			o.frames);
		return EXIT_USAGE;
	}
	if (o.input != NULL && o.pid > 0) {
		fprintf(stderr, "embody-view: --input and --pid are two different sources; give one\n");
		return EXIT_USAGE;
	}

	ebt_view_frame *frames = NULL;
	size_t count;
	if (o.input != NULL) {
		ebt_view_frame *all;
		size_t all_count;
		char error[512];
		if (!ebt_view_read_file(o.input, &all, &all_count, error, sizeof(error))) {
			fprintf(stderr, "embody-view: %s\n", error);
			return EXIT_INPUT;
		}
		count = select_from_file(&o, all, all_count, &frames);
		free(all);
	} else {
		count = take_live(&o, &frames);
	}
	if (count == 0) {
		free(frames);
		return EXIT_INPUT;
	}
	if (!make_directory(o.directory)) {
		fprintf(stderr, "embody-view: cannot create the folder %s: %s\n", o.directory, strerror(errno));
		free(frames);
		return EXIT_OUTPUT;
	}
	bool ok = true;
	if (o.sequence && count > 1) {
		for (size_t i = 0; ok && i < count; i++) {
			char base[300];
			snprintf(base, sizeof(base), "%s-%04zu", o.name, i + 1);
			ok = write_picture(&o, base, &frames[i], 1);
		}
	} else {
		ok = write_picture(&o, o.name, frames, count);
	}
	free(frames);
	return ok ? 0 : EXIT_OUTPUT;
}

/* embody-view's parts: the JSON-lines reader (values, defaults, errors a
 * user can act on) and the drawing (mirror orientation, forward arrow,
 * pixels where the joints are). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include <cairo.h>
#include <cglm/cglm.h>

#include <embody/avatar.h>

#include "view_draw.h"
#include "view_frame.h"
#include "view_jsonl.h"

static const char *data_dir;

static ebt_view_line parse(const char *text, ebt_view_frame *frame, char *error)
{
	return ebt_view_parse_line(text, strlen(text), frame, error, 200);
}

static void test_line_values_and_defaults(void **state)
{
	(void)state;
	ebt_view_frame f;
	char error[200];
	assert_int_equal(parse("{\"frame\": 7, \"time\": 2500000000, \"active\": false, \"calibration_state\": \"prompting\","
		"\"joints\": [{\"name\": \"head\", \"position\": [0.1, 1.6, -0.2], \"orientation\": [0, 0.7071068, 0, 0.7071068], \"flags\": 15},"
		"{\"name\": \"left_hand\", \"position\": [-0.5, 1.2, 0]}]}", &f, error), EBT_VIEW_LINE_FRAME);
	assert_int_equal(f.joint_count, 2);
	assert_string_equal(f.joints[0].name, "head");
	assert_true(f.joints[0].position[1] == 1.6f && f.joints[0].position[2] == -0.2f);
	assert_true(f.joints[0].orientation[1] == 0.7071068f);
	assert_int_equal(f.joints[0].flags, 15);
	/* no orientation: identity, and only the position is valid */
	assert_true(f.joints[1].orientation[3] == 1.0f && f.joints[1].orientation[1] == 0.0f);
	assert_int_equal(f.joints[1].flags, EB_JOINT_POSITION_VALID);
	assert_true(f.has_frame_number && f.frame_number == 7);
	assert_true(f.has_time && f.time_seconds == 2.5);
	assert_true(f.has_active && !f.active);
	assert_string_equal(f.calibration_state, "prompting");
}

static void test_lines_without_joints_are_skipped(void **state)
{
	(void)state;
	ebt_view_frame f;
	char error[200];
	assert_int_equal(parse("", &f, error), EBT_VIEW_LINE_SKIPPED);
	assert_int_equal(parse("  \r\n", &f, error), EBT_VIEW_LINE_SKIPPED);
	assert_int_equal(parse("{\"event\": \"calibration\", \"state\": \"complete\"}", &f, error), EBT_VIEW_LINE_SKIPPED);
	/* the client's line for a frame it could not locate */
	assert_int_equal(parse("{\"frame\": 3, \"avatar\": null, \"joints\": null}", &f, error), EBT_VIEW_LINE_SKIPPED);
}

/* embody-client --avatar keeps the avatar state in "avatar" */
static void test_client_avatar_lines_are_read(void **state)
{
	(void)state;
	ebt_view_frame f;
	char error[200];
	assert_int_equal(parse("{\"frame\": 12, \"time\": 1000000000, \"avatar\": {\"active\": true, \"calibration\": \"capturing\","
		"\"skeleton_changed\": 1, \"height\": 1.8, \"arm_span\": 1.8}, \"joints\": [{\"flags\": 15, "
		"\"position\": [0, 1.7, 0], \"orientation\": [0, 0, 0, 1], \"name\": \"head\"}]}", &f, error),
		EBT_VIEW_LINE_FRAME);
	assert_true(f.has_active && f.active);
	assert_string_equal(f.calibration_state, "capturing");
	assert_true(f.frame_number == 12 && f.time_seconds == 1.0);
	assert_int_equal(f.joint_count, 1);
}

static void test_bad_lines_say_what_is_wrong(void **state)
{
	(void)state;
	static const struct { const char *line; const char *words; } cases[] = {
		{ "{\"joints\": [", "not valid JSON" },
		{ "[1, 2]", "not a JSON object" },
		{ "{\"joints\": 3}", "not an array" },
		{ "{\"joints\": [{\"position\": [0, 0, 0]}]}", "joint 0 has no \"name\"" },
		{ "{\"joints\": [{\"name\": \"a\", \"position\": [0, 0, 0]}, {\"name\": \"b\", \"position\": [0, 0]}]}",
			"joint 1 has no \"position\" of 3" },
		{ "{\"joints\": [{\"name\": \"a\", \"position\": [0, \"x\", 0]}]}", "position" },
		{ "{\"joints\": [{\"name\": \"a\", \"position\": [0, 1e999, 0]}]}", "finite" },
		{ "{\"joints\": [{\"name\": \"a\", \"position\": [0, 0, 0], \"orientation\": [0, 0, 1]}]}", "orientation" },
		{ "{\"joints\": [{\"name\": \"a\", \"position\": [0, 0, 0], \"flags\": -1}]}", "flags" },
		{ "{\"joints\": [{\"name\": \"a_name_that_is_much_too_long_to_keep\", \"position\": [0, 0, 0]}]}", "1 to 31" },
	};
	for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		ebt_view_frame f;
		char error[200] = "";
		assert_int_equal(parse(cases[i].line, &f, error), EBT_VIEW_LINE_ERROR);
		if (strstr(error, cases[i].words) == NULL)
			fail_msg("line %zu: \"%s\" does not say \"%s\"", i, error, cases[i].words);
	}
	/* more joints than the view holds */
	char *big = malloc(100000);
	int n = sprintf(big, "{\"joints\": [");
	for (int j = 0; j < EBT_VIEW_MAX_JOINTS + 1; j++)
		n += sprintf(big + n, "%s{\"name\": \"j%d\", \"position\": [0, 0, 0]}", j ? "," : "", j);
	sprintf(big + n, "]}");
	ebt_view_frame f;
	char error[200];
	assert_int_equal(parse(big, &f, error), EBT_VIEW_LINE_ERROR);
	assert_non_null(strstr(error, "64"));
	free(big);
}

static void test_file_errors_name_the_line(void **state)
{
	(void)state;
	char path[] = "/tmp/embody-view-test-XXXXXX";
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	const char text[] = "{\"joints\": [{\"name\": \"head\", \"position\": [0, 1.6, 0]}]}\n"
		"{\"note\": \"skipped\"}\n"
		"{\"joints\": [{\"name\": \"head\"}]}\n";
	assert_int_equal(write(fd, text, sizeof(text) - 1), (ssize_t)sizeof(text) - 1);
	close(fd);
	ebt_view_frame *frames;
	size_t count;
	char error[512];
	assert_false(ebt_view_read_file(path, &frames, &count, error, sizeof(error)));
	assert_non_null(strstr(error, ":3: joint 0 has no \"position\""));
	assert_null(frames);
	unlink(path);
	assert_false(ebt_view_read_file("/nonexistent/x.jsonl", &frames, &count, error, sizeof(error)));
	assert_non_null(strstr(error, "cannot open /nonexistent/x.jsonl"));
}

static void load_turning(ebt_view_frame **out_frames, size_t *out_count)
{
	char path[4096], error[512];
	snprintf(path, sizeof(path), "%s/turning.jsonl", data_dir);
	if (!ebt_view_read_file(path, out_frames, out_count, error, sizeof(error)))
		fail_msg("%s", error);
	assert_int_equal(*out_count, 4); /* yaw 0, 30, 60, 90 degrees */
}

static void test_front_view_is_a_mirror_and_top_view_has_forward_up(void **state)
{
	(void)state;
	ebt_view_frame *frames;
	size_t count;
	load_turning(&frames, &count);
	ebt_view_frame *f = &frames[0];
	int left = ebt_view_frame_find(f, "left_hand"), right = ebt_view_frame_find(f, "right_hand");
	int head = ebt_view_frame_find(f, "head"), root = ebt_view_frame_find(f, "root");
	assert_true(left >= 0 && right >= 0 && head >= 0 && root >= 0);
	double lx, ly, rx, ry, hx, hy, ox, oy;
	ebt_view_project(EBT_VIEW_FRONT, f, f->joints[left].position, &lx, &ly);
	ebt_view_project(EBT_VIEW_FRONT, f, f->joints[right].position, &rx, &ry);
	ebt_view_project(EBT_VIEW_FRONT, f, f->joints[head].position, &hx, &hy);
	ebt_view_project(EBT_VIEW_FRONT, f, f->joints[root].position, &ox, &oy);
	assert_true(lx < hx && hx < rx);            /* as in a mirror */
	assert_true(hy < oy);                       /* head above the floor point */
	assert_true(oy - hy > 1.5 * EBT_VIEW_PIXELS_PER_METRE);
	/* hands are in front of the body (-Z): right in the side view, up in the top view */
	ebt_view_project(EBT_VIEW_SIDE, f, f->joints[right].position, &rx, &ry);
	ebt_view_project(EBT_VIEW_SIDE, f, f->joints[root].position, &ox, &oy);
	assert_true(rx > ox);
	ebt_view_project(EBT_VIEW_TOP, f, f->joints[right].position, &rx, &ry);
	ebt_view_project(EBT_VIEW_TOP, f, f->joints[root].position, &ox, &oy);
	assert_true(ry < oy);

	vec3 forward;
	assert_true(ebt_view_frame_forward(&frames[0], forward));
	assert_float_equal(forward[2], -1.0f, 1e-4f);
	assert_true(ebt_view_frame_forward(&frames[3], forward)); /* turned 90 degrees left */
	assert_float_equal(forward[0], -1.0f, 1e-4f);
	assert_float_equal(forward[2], 0.0f, 1e-4f);
	free(frames);
}

static int pixel_class(cairo_surface_t *surface, double x, double y)
{
	int stride = cairo_image_surface_get_stride(surface);
	const uint8_t *p = cairo_image_surface_get_data(surface) + (int)y * stride + (int)x * 4;
	int b = p[0], g = p[1], r = p[2];
	if (b > 150 && r < 100)
		return 'L';      /* left side: blue */
	if (r > 150 && b < 100 && g < 120)
		return 'R';      /* right side: red */
	if (g > 120 && r < 80 && b < 100)
		return 'F';      /* forward arrow: green */
	if (r > 230 && g > 230 && b > 230)
		return '.';      /* background */
	return '?';
}

static void test_drawn_pixels_are_where_the_joints_are(void **state)
{
	(void)state;
	ebt_view_frame *frames;
	size_t count;
	load_turning(&frames, &count);
	cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, EBT_VIEW_ROW_WIDTH,
		2 * EBT_VIEW_ROW_HEIGHT);
	cairo_t *cr = cairo_create(surface);
	ebt_view_draw_row(cr, &frames[0], 0, 0);
	ebt_view_draw_row(cr, &frames[3], 0, EBT_VIEW_ROW_HEIGHT);
	assert_int_equal(cairo_status(cr), CAIRO_STATUS_SUCCESS);
	cairo_destroy(cr);
	cairo_surface_flush(surface);

	double px, py, ox, oy;
	ebt_view_panel_origin(EBT_VIEW_FRONT, &ox, &oy);
	const ebt_view_frame *f = &frames[0];
	ebt_view_project(EBT_VIEW_FRONT, f, f->joints[ebt_view_frame_find(f, "left_hand")].position, &px, &py);
	assert_int_equal(pixel_class(surface, ox + px, oy + py), 'L');
	ebt_view_project(EBT_VIEW_FRONT, f, f->joints[ebt_view_frame_find(f, "right_hand")].position, &px, &py);
	assert_int_equal(pixel_class(surface, ox + px, oy + py), 'R');

	/* the arrow: up from the root in the top view facing -Z; left after the turn */
	ebt_view_panel_origin(EBT_VIEW_TOP, &ox, &oy);
	vec3 ahead = {0.0f, 0.0f, -0.3f};
	glm_vec3_add(ahead, frames[0].joints[ebt_view_frame_find(&frames[0], "root")].position, ahead);
	ebt_view_project(EBT_VIEW_TOP, &frames[0], ahead, &px, &py);
	assert_int_equal(pixel_class(surface, ox + px, oy + py), 'F');
	vec3 behind = {0.0f, 0.0f, 0.3f};
	glm_vec3_add(behind, frames[0].joints[ebt_view_frame_find(&frames[0], "root")].position, behind);
	ebt_view_project(EBT_VIEW_TOP, &frames[0], behind, &px, &py);
	assert_int_not_equal(pixel_class(surface, ox + px, oy + py), 'F');
	vec3 left = {-0.3f, 0.0f, 0.0f};
	glm_vec3_add(left, frames[3].joints[ebt_view_frame_find(&frames[3], "root")].position, left);
	ebt_view_project(EBT_VIEW_TOP, &frames[3], left, &px, &py);
	assert_int_equal(pixel_class(surface, ox + px, EBT_VIEW_ROW_HEIGHT + oy + py), 'F');

	/* far from the avatar: background */
	assert_int_equal(pixel_class(surface, 20, EBT_VIEW_CAPTION_HEIGHT + 300), '.');
	cairo_surface_destroy(surface);
	free(frames);
}

static void test_snapshot_becomes_named_joints(void **state)
{
	(void)state;
	ebt_shm_snapshot s;
	memset(&s, 0, sizeof(s));
	s.joint_count = 2;
	s.joint_ids[0] = EB_JOINT_HEAD;
	s.joint_ids[1] = EB_JOINT_RIGHT_HAND;
	s.frame.frame = 9;
	s.frame.time = 1500000000;
	s.frame.calibration_state = EB_CALIBRATION_CAPTURING;
	s.frame.joints[1].position[0] = 0.4f;
	s.frame.joints[1].flags = 3;
	ebt_view_frame f;
	ebt_view_frame_from_snapshot(&s, &f);
	assert_int_equal(f.joint_count, 2);
	assert_string_equal(f.joints[0].name, "head");
	assert_string_equal(f.joints[1].name, "right_hand");
	assert_true(f.joints[1].position[0] == 0.4f);
	assert_int_equal(f.joints[1].flags, 3);
	assert_string_equal(f.calibration_state, "capturing");
	assert_true(f.time_seconds == 1.5 && f.frame_number == 9 && f.has_active && !f.active);
	/* head's parent (neck) is not in the frame: no bone */
	assert_int_equal(ebt_view_frame_parent(&f, 0), -1);
}

int main(int argc, char **argv)
{
	data_dir = argc > 1 ? argv[1] : "tests/shm/data";
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_line_values_and_defaults),
		cmocka_unit_test(test_lines_without_joints_are_skipped),
		cmocka_unit_test(test_client_avatar_lines_are_read),
		cmocka_unit_test(test_bad_lines_say_what_is_wrong),
		cmocka_unit_test(test_file_errors_name_the_line),
		cmocka_unit_test(test_front_view_is_a_mirror_and_top_view_has_forward_up),
		cmocka_unit_test(test_drawn_pixels_are_where_the_joints_are),
		cmocka_unit_test(test_snapshot_becomes_named_joints),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The BVH reader and forward kinematics: what a file holds, in which order
 * channels act, and clear line-numbered errors (no crash) on broken files. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "bvh_fk.h"
#include "bvh_naming.h"
#include "bvh_parse.h"
#include "bvh_synth.h"

static const char small[] =
	"HIERARCHY\n"
	"ROOT Hips\n"
	"{\n"
	"\tOFFSET 0 0 0\n"
	"\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
	"\tJOINT Arm\n"
	"\t{\n"
	"\t\tOFFSET 1 0 0\n"
	"\t\tCHANNELS 2 Zrotation Xrotation\n"
	"\t\tEnd Site\n"
	"\t\t{\n"
	"\t\t\tOFFSET 0 2 0\n"
	"\t\t}\n"
	"\t}\n"
	"}\n"
	"MOTION\n"
	"Frames: 2\n"
	"Frame Time: 0.5\n"
	"0 1 0 0 0 0 90 90\n"
	"1 1 0 90 0 0 0 0\n";

/* Parses `text` expecting failure; returns the message. */
static const char *parse_error(const char *text)
{
	static char err[BVH_ERR_SIZE];
	bvh_file f;
	err[0] = '\0';
	assert_false(bvh_parse(text, strlen(text), &f, err, sizeof(err)));
	assert_int_equal(f.joint_count, 0);
	assert_null(f.joints);
	assert_null(f.motion);
	assert_true(strlen(err) > 0);
	return err;
}

static char *replace(const char *text, const char *from, const char *to)
{
	const char *at = strstr(text, from);
	assert_non_null(at);
	size_t n = strlen(text) - strlen(from) + strlen(to) + 1;
	char *out = malloc(n);
	assert_non_null(out);
	snprintf(out, n, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
	return out;
}

/* `small` with `from` replaced by `to` is refused with `message` (and `also`,
 * unless NULL) in the error. */
static void expect_edit_refused(const char *from, const char *to, const char *message,
                                const char *also)
{
	char *text = replace(small, from, to);
	const char *err = parse_error(text);
	if (strstr(err, message) == NULL || (also != NULL && strstr(err, also) == NULL))
		fail_msg("'%s' -> '%s': got \"%s\", want \"%s\"%s%s", from, to, err, message,
		         also != NULL ? " and " : "", also != NULL ? also : "");
	free(text);
}

static void test_small_file(void **state)
{
	(void)state;
	bvh_file f;
	char err[BVH_ERR_SIZE];
	assert_true(bvh_parse(small, strlen(small), &f, err, sizeof(err)));
	assert_int_equal(f.joint_count, 3);
	assert_int_equal(f.channel_count, 8);
	assert_int_equal(f.frame_count, 2);
	assert_true(fabs(f.frame_time - 0.5) < 1e-12);
	assert_string_equal(f.joints[1].name, "Arm");
	assert_int_equal(f.joints[1].parent, 0);
	assert_int_equal(f.joints[1].first_channel, 6);
	assert_int_equal(f.joints[1].channels[0], BVH_Z_ROTATION);
	assert_true(f.joints[2].end_site);
	assert_int_equal(f.joints[2].parent, 1);
	assert_string_equal(f.joints[2].name, "Arm/End Site");
	assert_int_equal(bvh_find_joint(&f, "Arm"), 1);
	assert_int_equal(bvh_find_joint(&f, "Arm/End Site"), -1);

	versor rot[3];
	vec3 pos[3];
	/* frame 0: the arm turns Z 90° then X 90° (intrinsic, file order): the end
	 * site's (0,2,0) goes to (0,0,2) under Rx, then stays on Z under Rz */
	bvh_fk_frame(&f, bvh_frame_values(&f, 0), rot, pos);
	assert_true(glm_vec3_distance(pos[0], (vec3){0, 1, 0}) < 1e-6f);
	assert_true(glm_vec3_distance(pos[1], (vec3){1, 1, 0}) < 1e-6f);
	assert_true(glm_vec3_distance(pos[2], (vec3){1, 1, 2}) < 1e-5f);
	/* frame 1: the root turns Z 90°: the arm's offset (1,0,0) becomes (0,1,0) */
	bvh_fk_frame(&f, bvh_frame_values(&f, 1), rot, pos);
	assert_true(glm_vec3_distance(pos[0], (vec3){1, 1, 0}) < 1e-6f);
	assert_true(glm_vec3_distance(pos[1], (vec3){1, 2, 0}) < 1e-5f);
	assert_true(glm_vec3_distance(pos[2], (vec3){-1, 2, 0}) < 1e-5f);
	bvh_file_fini(&f);
}

static void test_channel_order_matters(void **state)
{
	(void)state;
	char *swapped = replace(small, "CHANNELS 2 Zrotation Xrotation", "CHANNELS 2 Xrotation Zrotation");
	bvh_file f;
	char err[BVH_ERR_SIZE];
	assert_true(bvh_parse(swapped, strlen(swapped), &f, err, sizeof(err)));
	versor rot[3];
	vec3 pos[3];
	/* values "90 90" now mean X 90 then Z 90: (0,2,0) -> Rz -> (-2,0,0) -> Rx keeps X */
	bvh_fk_frame(&f, bvh_frame_values(&f, 0), rot, pos);
	assert_true(glm_vec3_distance(pos[2], (vec3){-1, 1, 0}) < 1e-5f);
	bvh_file_fini(&f);
	free(swapped);
}

static void test_position_channels_set_the_offset(void **state)
{
	(void)state;
	char *text = replace(small, "CHANNELS 2 Zrotation Xrotation", "CHANNELS 2 Yposition Zrotation");
	char *values = replace(text, "0 1 0 0 0 0 90 90", "0 1 0 0 0 0 5 0");
	bvh_file f;
	char err[BVH_ERR_SIZE];
	assert_true(bvh_parse(values, strlen(values), &f, err, sizeof(err)));
	versor rot[3];
	vec3 pos[3];
	bvh_fk_frame(&f, bvh_frame_values(&f, 0), rot, pos);
	/* X keeps the OFFSET's 1, Y is the channel's 5 */
	assert_true(glm_vec3_distance(pos[1], (vec3){1, 6, 0}) < 1e-6f);
	bvh_file_fini(&f);
	free(values);
	free(text);
}

static void test_extra_frames_are_kept(void **state)
{
	(void)state;
	char *text = replace(small, "1 1 0 90 0 0 0 0\n", "1 1 0 90 0 0 0 0\n2 1 0 0 0 0 0 0\n\n");
	bvh_file f;
	char err[BVH_ERR_SIZE];
	assert_true(bvh_parse(text, strlen(text), &f, err, sizeof(err)));
	assert_int_equal(f.declared_frame_count, 2);
	assert_int_equal(f.frame_count, 3);
	assert_true(bvh_frame_values(&f, 2)[0] == 2.0f);
	bvh_file_fini(&f);
	free(text);
}

static void test_synthetic_file(void **state)
{
	(void)state;
	synth_options o;
	synth_defaults(&o);
	char *text = synth_bvh(&o);
	bvh_file f;
	char err[BVH_ERR_SIZE];
	assert_true(bvh_parse(text, strlen(text), &f, err, sizeof(err)));
	assert_int_equal(f.joint_count, 24);
	assert_int_equal(f.channel_count, 6 + 18 * 3);
	assert_int_equal(f.frame_count, o.frames);
	/* the rest pose (offsets only) has the span the header promises */
	int tip_l = -1, tip_r = -1;
	for (int i = 0; i < f.joint_count; i++) {
		if (strcmp(f.joints[i].name, "LeftHand/End Site") == 0)
			tip_l = i;
		if (strcmp(f.joints[i].name, "RightHand/End Site") == 0)
			tip_r = i;
	}
	assert_true(tip_l >= 0 && tip_r >= 0);
	vec3 world[24] = {{0}};
	for (int i = 0; i < f.joint_count; i++) {
		if (f.joints[i].parent >= 0)
			glm_vec3_add(world[f.joints[i].parent], f.joints[i].offset, world[i]);
	}
	assert_true(fabsf(glm_vec3_distance(world[tip_l], world[tip_r]) - SYNTH_ARM_SPAN) < 1e-5f);
	bvh_file_fini(&f);
	free(text);
}

static void test_truncated_hierarchy(void **state)
{
	(void)state;
	char text[sizeof(small)];
	snprintf(text, sizeof(text), "%.*s", (int)(strstr(small, "\t\tEnd Site") - small), small);
	const char *err = parse_error(text);
	assert_non_null(strstr(err, "line 10:"));
	assert_non_null(strstr(err, "ends inside joint 'Arm' (opened on line 6)"));
}

static void test_truncated_motion(void **state)
{
	(void)state;
	char text[sizeof(small)];
	snprintf(text, sizeof(text), "%.*s", (int)(strstr(small, "1 1 0 90") - small), small);
	const char *err = parse_error(text);
	assert_non_null(strstr(err, "line 20:"));
	assert_non_null(strstr(err, "ends after 1 of the 2 frames"));
}

static void test_wrong_value_count(void **state)
{
	(void)state;
	expect_edit_refused("1 1 0 90 0 0 0 0", "1 1 0 90 0 0 0", "line 20:",
	                    "frame 1 has 7 values but the hierarchy declares 8 channels");
}

static void test_wrong_channel_count(void **state)
{
	(void)state;
	expect_edit_refused("CHANNELS 2 Zrotation Xrotation", "CHANNELS 3 Zrotation Xrotation",
	                    "line 10:", "'Arm' declares 3 channels but channel 3 is 'End'");
	expect_edit_refused("CHANNELS 2 Zrotation", "CHANNELS 7 Zrotation",
	                    "line 9: CHANNELS needs a count from 0 to 6, found '7'", NULL);
	expect_edit_refused("CHANNELS 2 Zrotation Xrotation", "CHANNELS 2 Zrotation Zrotation",
	                    "lists Zrotation twice", NULL);
}

static void test_non_numeric(void **state)
{
	(void)state;
	expect_edit_refused("1 1 0 90 0 0 0 0", "1 1 0 9O 0 0 0 0",
	                    "line 20: frame 1, value 4: '9O' is not a finite number", NULL);
	expect_edit_refused("0 1 0 0 0 0 90 90", "0 1 0 0 nan 0 90 90",
	                    "line 19: frame 0, value 5: 'nan' is not a finite number", NULL);
	expect_edit_refused("OFFSET 1 0 0", "OFFSET 1 zero 0",
	                    "line 8: an OFFSET value must be a finite number, found 'zero'", NULL);
	expect_edit_refused("Frame Time: 0.5", "Frame Time: 0", "line 18: Frame Time:", NULL);
	expect_edit_refused("Frames: 2", "Frames: -2", "line 17: Frames:", NULL);
}

static void test_structure_errors(void **state)
{
	(void)state;
	assert_non_null(strstr(parse_error(""), "line 1: expected HIERARCHY"));
	assert_non_null(strstr(parse_error("HIERARCHY\n"), "before any ROOT"));
	assert_non_null(strstr(parse_error("HIERARCHY\nROOT\n{\n"), "line 2: a joint has no name"));
	expect_edit_refused("\t\tEnd Site", "\t\tEnd Sight", "line 10: expected Site after End", NULL);
	expect_edit_refused("MOTION\n", "", "line 16: expected ROOT or MOTION, found 'Frames:'", NULL);
	expect_edit_refused("JOINT Arm", "JOINT Hips", "line 6: a second joint named 'Hips'", NULL);
	expect_edit_refused("\t\t\tOFFSET 0 2 0\n", "\t\t\tOFFSET 0 2 0\n\t\t\tJOINT Finger\n",
	                    "line 13: expected } to close 'Arm/End Site'", NULL);
}

/* Every cut of a file ends in an error or a whole parse, never a crash. */
static void test_every_truncation(void **state)
{
	(void)state;
	synth_options o;
	synth_defaults(&o);
	o.frames = 2;
	char *text = synth_bvh(&o);
	size_t length = strlen(text);
	size_t trimmed = length;
	while (trimmed > 0 && (text[trimmed - 1] == '\n' || text[trimmed - 1] == ' '))
		trimmed--;
	for (size_t cut = 0; cut < length; cut++) {
		char *copy = malloc(cut + 1);
		assert_non_null(copy);
		memcpy(copy, text, cut);
		bvh_file f;
		char err[BVH_ERR_SIZE] = "";
		bool ok = bvh_parse(copy, cut, &f, err, sizeof(err));
		if (cut < trimmed) {
			if (ok) /* cut inside the last value: a shorter, valid number */
				assert_true(cut > trimmed - 12);
			else
				assert_true(strncmp(err, "line ", 5) == 0);
		}
		bvh_file_fini(&f);
		free(copy);
	}
	free(text);
}

static void test_missing_arm_joint(void **state)
{
	(void)state;
	synth_options o;
	synth_defaults(&o);
	char *text = synth_bvh(&o);
	char *broken = replace(text, "LeftForeArm", "LeftFore");
	bvh_file f;
	char err[BVH_ERR_SIZE];
	assert_true(bvh_parse(broken, strlen(broken), &f, err, sizeof(err)));
	bvh_mapping m;
	assert_false(bvh_naming_detect(&f, &m, err, sizeof(err)));
	assert_non_null(strstr(err, "'cmu', has no left_lower_arm joint"));
	assert_non_null(strstr(err, "leftforearm"));
	assert_non_null(strstr(err, "--map"));
	bvh_file_fini(&f);
	free(broken);
	free(text);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_small_file),
		cmocka_unit_test(test_channel_order_matters),
		cmocka_unit_test(test_position_channels_set_the_offset),
		cmocka_unit_test(test_extra_frames_are_kept),
		cmocka_unit_test(test_synthetic_file),
		cmocka_unit_test(test_truncated_hierarchy),
		cmocka_unit_test(test_truncated_motion),
		cmocka_unit_test(test_wrong_value_count),
		cmocka_unit_test(test_wrong_channel_count),
		cmocka_unit_test(test_non_numeric),
		cmocka_unit_test(test_structure_errors),
		cmocka_unit_test(test_every_truncation),
		cmocka_unit_test(test_missing_arm_joint),
	};
	return cmocka_run_group_tests_name("bvh_parse", tests, NULL, NULL);
}

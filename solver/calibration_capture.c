#include "calibration_capture.h"

#include <string.h>

#include <cglm/cglm.h>

void eb_calibration_capture_clear(eb_calibration_capture *capture)
{
	memset(capture, 0, sizeof(*capture));
	glm_quat_identity(capture->head_orientation);
}

static void capture_begin(eb_calibration_capture *c, eb_tpose *s)
{
	eb_calibration_capture_clear(c);
	glm_vec3_copy(s->eyes, c->anchor_eyes);
	glm_vec3_copy(s->eyes, c->sum_eyes);
	for (int side = 0; side < EB_SIDE_COUNT; side++) {
		glm_vec3_copy(s->wrist[side], c->anchor_wrist[side]);
		glm_vec3_copy(s->wrist[side], c->sum_wrist[side]);
	}
	glm_quat_copy(s->head, c->head_orientation);
	c->samples = 1;
}

static bool still(eb_calibration_capture *c, eb_tpose *s)
{
	if (glm_vec3_distance(s->eyes, c->anchor_eyes) > EB_CAPTURE_HEAD_STILL)
		return false;
	for (int side = 0; side < EB_SIDE_COUNT; side++)
		if (glm_vec3_distance(s->wrist[side], c->anchor_wrist[side]) > EB_CAPTURE_WRIST_STILL)
			return false;
	return true;
}

bool eb_calibration_capture_add(eb_calibration_capture *capture, const eb_tpose *sample,
                                float dt)
{
	eb_tpose s = *sample;
	if (capture->samples == 0) {
		capture_begin(capture, &s);
		return true;
	}
	if (!still(capture, &s)) {
		capture_begin(capture, &s);
		return false;
	}
	glm_vec3_add(capture->sum_eyes, s.eyes, capture->sum_eyes);
	for (int side = 0; side < EB_SIDE_COUNT; side++)
		glm_vec3_add(capture->sum_wrist[side], s.wrist[side], capture->sum_wrist[side]);
	glm_quat_copy(s.head, capture->head_orientation);
	capture->samples++;
	capture->stable_seconds += glm_clamp(dt, 0.0f, EB_CAPTURE_MAX_FRAME_SECONDS);
	return true;
}

bool eb_calibration_capture_done(const eb_calibration_capture *capture, float capture_seconds)
{
	return capture->samples >= 2 && capture->stable_seconds >= capture_seconds;
}

void eb_calibration_capture_mean(const eb_calibration_capture *capture, eb_tpose *out_tpose)
{
	eb_calibration_capture c = *capture;
	float n = c.samples > 0 ? (float)c.samples : 1.0f;
	glm_vec3_divs(c.sum_eyes, n, out_tpose->eyes);
	for (int side = 0; side < EB_SIDE_COUNT; side++)
		glm_vec3_divs(c.sum_wrist[side], n, out_tpose->wrist[side]);
	glm_quat_copy(c.head_orientation, out_tpose->head);
}

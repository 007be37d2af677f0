/* Averages T-pose samples while the head and both wrists hold still. */
#ifndef EMBODY_CALIBRATION_CAPTURE_H
#define EMBODY_CALIBRATION_CAPTURE_H

#include <stdbool.h>

#include "calibration_fit.h"
#include "calibration_state.h"

/* A sample further than this from the first stable sample restarts the average. */
#define EB_CAPTURE_HEAD_STILL 0.03f
#define EB_CAPTURE_WRIST_STILL 0.05f
/* A tracking gap longer than this fails the capture; shorter ones are skipped. */
#define EB_CAPTURE_LOST_GRACE_SECONDS 0.15f
/* A frame counts for at most this long, so one hitch cannot finish a capture. */
#define EB_CAPTURE_MAX_FRAME_SECONDS 0.25f

void eb_calibration_capture_clear(eb_calibration_capture *capture);
/* Adds one tracked sample; returns false when it moved and restarted the average. */
bool eb_calibration_capture_add(eb_calibration_capture *capture, const eb_tpose *sample,
                                float dt);
bool eb_calibration_capture_done(const eb_calibration_capture *capture, float capture_seconds);
void eb_calibration_capture_mean(const eb_calibration_capture *capture, eb_tpose *out_tpose);

#endif

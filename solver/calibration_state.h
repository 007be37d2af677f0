/* Fixed-size state of the calibration state machine (see calibration.h).
 * Only calibration*.c read the fields; eb_avatar embeds the struct. */
#ifndef EMBODY_CALIBRATION_STATE_H
#define EMBODY_CALIBRATION_STATE_H

#include <stdbool.h>
#include <stdint.h>

#include <cglm/types.h>

#include "embody/avatar.h"

/* Pending events kept; on overflow the oldest is dropped. */
#define EB_CALIBRATION_EVENT_CAPACITY 16

/* Edge detector for one button: a press counts only after a release that
 * lasted at least EB_CALIBRATION_DEBOUNCE_SECONDS. */
typedef struct eb_button_edge {
	bool held;
	float released_seconds;
} eb_button_edge;

/* Running average of stable T-pose samples, anchored at the first sample. */
typedef struct eb_calibration_capture {
	vec3 anchor_eyes;
	vec3 anchor_wrist[EB_SIDE_COUNT];
	vec3 sum_eyes;
	vec3 sum_wrist[EB_SIDE_COUNT];
	versor head_orientation; /* of the latest stable sample */
	int samples;
	float stable_seconds;
	float lost_seconds; /* of the current tracking gap */
} eb_calibration_capture;

typedef struct eb_calibration {
	eb_calibration_config config;
	eb_calibration_state state;
	eb_calibration_reason reason;   /* of the latest transition */
	eb_body body;                   /* in force */
	bool calibrated;                /* body came from a fit, profile or override */
	bool seated;                    /* the latest fit derived height from span */
	double time;                    /* summed dt */
	float state_seconds;            /* time in the current state */
	eb_button_edge advance;
	eb_button_edge cancel;
	eb_calibration_capture capture;
	eb_calibration_event events[EB_CALIBRATION_EVENT_CAPACITY];
	int event_first;
	int event_count;
	uint32_t events_dropped;
} eb_calibration;

#endif

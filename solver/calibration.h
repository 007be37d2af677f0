/* The A/B-driven T-pose calibration state machine. Works on plain input, no I/O. */
#ifndef EMBODY_CALIBRATION_H
#define EMBODY_CALIBRATION_H

#include "embody/avatar.h"

/* Internal layout belongs to calibration.c; fixed-size, no heap. Defined in
 * calibration_state.h so eb_avatar can embed it. */
#include "calibration_state.h"

/* Any body value (override, profile) outside this range is refused, metres. */
#define EB_BODY_PLAUSIBLE_MIN 0.5f
#define EB_BODY_PLAUSIBLE_MAX 3.0f

/* `body` is the body in force at start; `calibrated` says whether it came from a fit or profile. */
void eb_calibration_init(eb_calibration *calibration, const eb_calibration_config *config,
                         const eb_body *body, bool calibrated);
void eb_calibration_set_config(eb_calibration *calibration, const eb_calibration_config *config);

/* One frame: acts on button press edges and captures the T-pose.
 * `wrist` are the wrist points derived from the grips (stage), `wrist_valid` their validity.
 * Returns true when a new body was fitted this frame; *out_body then holds it. */
bool eb_calibration_step(eb_calibration *calibration, const eb_input *input,
                         const vec3 wrist[EB_SIDE_COUNT], const bool wrist_valid[EB_SIDE_COUNT],
                         float dt, eb_body *out_body);

/* Programmatic control (the extension's calibration function). Returns true when
 * the body in force changed (RESET returns to the default body). */
bool eb_calibration_apply_command(eb_calibration *calibration, eb_calibration_command command,
                                  eb_body *out_body);

/* Manual override of height and/or arm span (zero fields keep the current value;
 * values outside [EB_BODY_PLAUSIBLE_MIN, EB_BODY_PLAUSIBLE_MAX] or non-finite are
 * ignored). Returns true when the body in force changed; *out_body holds it. */
bool eb_calibration_override(eb_calibration *calibration, const eb_body *body, eb_body *out_body);

eb_calibration_state eb_calibration_get_state(const eb_calibration *calibration);
bool eb_calibration_poll_event(eb_calibration *calibration, eb_calibration_event *out_event);

#endif

/* From an averaged T-pose to a body, or to the reason the pose is rejected. */
#ifndef EMBODY_CALIBRATION_FIT_H
#define EMBODY_CALIBRATION_FIT_H

#include <stdbool.h>

#include <cglm/types.h>

#include "embody/avatar.h"

/* The averaged capture, stage space (floor at y = 0). */
typedef struct eb_tpose {
	vec3 eyes;                 /* P_stage_view position */
	versor head;               /* P_stage_view orientation */
	vec3 wrist[EB_SIDE_COUNT]; /* wrist points */
} eb_tpose;

/* Acceptance limits (metres unless noted). */
#define EB_FIT_HEIGHT_MIN 1.0f
#define EB_FIT_HEIGHT_MAX 2.3f
#define EB_FIT_SPAN_MIN 1.0f
#define EB_FIT_SPAN_MAX 2.5f
#define EB_FIT_RATIO_MIN 0.85f          /* arm span / height */
#define EB_FIT_RATIO_MAX 1.15f
#define EB_FIT_SEATED_RATIO 1.25f       /* above it the head is taken as seated, not short */
#define EB_FIT_SEATED_EYES_MIN 0.7f     /* lower eyes are not a seated user either */
#define EB_FIT_SIDE_MIN_COS 0.7071f     /* wrist line vs head's right axis: within 45 degrees */
#define EB_FIT_BESIDE_MIN 0.20f         /* each wrist at least this far out to its side of the eyes */
#define EB_FIT_AHEAD_MAX 0.35f          /* wrist line at most this far in front of or behind the eyes */
#define EB_FIT_LEVEL_TOLERANCE 0.15f    /* wrists vs the shoulder height the body predicts */
#define EB_FIT_ASYMMETRY_MAX 0.15f      /* difference of the wrists' distances from the eyes' line */
#define EB_FIT_BENT_AHEAD_MAX 0.15f     /* wrists in front of the shoulder plane */

/* Height from eye height and arm span from the wrist distance plus two hand
 * lengths, both through eb_proportions_from_body so that the skeleton built from
 * the result puts the eyes and wrists where they were measured. On success
 * returns EB_CALIBRATION_REASON_NONE and fills *out_body and *out_seated;
 * otherwise returns the rejection reason and leaves them untouched. */
eb_calibration_reason eb_calibration_fit(const eb_tpose *tpose, eb_body *out_body,
                                         bool *out_seated);

#endif

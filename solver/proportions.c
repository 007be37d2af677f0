/* Bone lengths from stature and arm span.
 *
 * Vertical landmarks follow Drillis & Contini (1966), "Body segment parameters",
 * Report 1166-03, New York University, as fractions of stature H (the table
 * reproduced in Winter, "Biomechanics and Motor Control of Human Movement",
 * fig. 4.1): eye height 0.936 H, chin 0.870 H, shoulder (acromion) 0.818 H,
 * chest (nipple line) 0.720 H, elbow 0.630 H, hip joint (greater trochanter)
 * 0.530 H; upper arm 0.186 H, forearm 0.146 H, hand 0.108 H.
 *
 * Horizontal lengths come from the arm span S, which is what a T-pose measures:
 * the distance between the two shoulder joints ("chest width") is 0.22 S, as in
 * the reference design (its ref. [1]); the remaining 0.78 S is split between
 * the two arms in Drillis & Contini's upper arm : forearm : hand ratio
 * 0.186 : 0.146 : 0.108. With only one of H and S known, S = H (the classic
 * Vitruvian ratio, within a few percent for adults). */
#include "proportions.h"

#include <math.h>
#include <stddef.h>

#define EB_DEFAULT_HEIGHT 1.75f
#define EB_MIN_BODY 0.5f
#define EB_MAX_BODY 3.0f

/* Fractions of stature H. */
#define EB_EYE_HEIGHT 0.936f
#define EB_HIP_HEIGHT 0.530f
#define EB_HIPS_TO_SPINE 0.100f  /* lumbar joint, ~0.63 H */
#define EB_SPINE_TO_CHEST 0.090f /* chest joint at the nipple line, 0.72 H */
#define EB_CHEST_TO_NECK 0.110f  /* base of the neck (C7), 0.83 H */
#define EB_NECK_TO_HEAD 0.060f   /* atlas, 0.89 H */
#define EB_HEAD_TO_EYES_FWD 0.050f
#define EB_CLAVICLE_DROP 0.020f  /* glenohumeral centre ~0.81 H, just under the acromion */

/* Fractions of arm span S. */
#define EB_SHOULDER_WIDTH 0.22f
#define EB_UPPER_ARM 0.186f
#define EB_LOWER_ARM 0.146f
#define EB_HAND 0.108f

static bool
usable(float metres)
{
	return isfinite(metres) && metres >= EB_MIN_BODY && metres <= EB_MAX_BODY;
}

eb_body
eb_body_default(void)
{
	return (eb_body){.height = EB_DEFAULT_HEIGHT, .arm_span = EB_DEFAULT_HEIGHT};
}

void
eb_proportions_from_body(const eb_body *body, eb_proportions *out_proportions)
{
	eb_body b = eb_body_default();
	bool has_height = body != NULL && usable(body->height);
	bool has_span = body != NULL && usable(body->arm_span);
	if (has_height) {
		b.height = body->height;
		b.arm_span = body->height;
	}
	if (has_span) {
		b.arm_span = body->arm_span;
		if (!has_height)
			b.height = body->arm_span;
	}

	const float h = b.height;
	const float s = b.arm_span;
	const float arm = 0.5f * (1.0f - EB_SHOULDER_WIDTH) * s;
	const float arm_parts = EB_UPPER_ARM + EB_LOWER_ARM + EB_HAND;
	eb_proportions *p = out_proportions;

	p->height = h;
	p->arm_span = s;
	p->eye_height = EB_EYE_HEIGHT * h;
	p->hip_height = EB_HIP_HEIGHT * h;
	p->hips_to_spine = EB_HIPS_TO_SPINE * h;
	p->spine_to_chest = EB_SPINE_TO_CHEST * h;
	p->chest_to_neck = EB_CHEST_TO_NECK * h;
	p->neck_to_head = EB_NECK_TO_HEAD * h;
	p->head_to_eyes_up = p->eye_height - p->hip_height - p->hips_to_spine - p->spine_to_chest -
	                     p->chest_to_neck - p->neck_to_head;
	p->head_to_eyes_fwd = EB_HEAD_TO_EYES_FWD * h;
	p->clavicle_length = 0.5f * EB_SHOULDER_WIDTH * s;
	p->clavicle_drop = EB_CLAVICLE_DROP * h;
	p->upper_arm_length = arm * EB_UPPER_ARM / arm_parts;
	p->lower_arm_length = arm * EB_LOWER_ARM / arm_parts;
	p->hand_length = arm * EB_HAND / arm_parts;
}

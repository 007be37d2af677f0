/* Where the elbow should point: the reference design's macro and micro pole
 * targets, blended across a box around the torso. */
#ifndef EMBODY_POLE_H
#define EMBODY_POLE_H

#include "embody/avatar.h"

typedef struct eb_pole_frame {
	vec3 chest;           /* box centre, stage */
	versor body;          /* body yaw rotation: the box and the poles turn with it */
	vec3 shoulder;        /* this side's shoulder joint, stage */
	float shoulder_half_width; /* midline to shoulder joint, metres */
	float arm_length;     /* upper + lower arm */
} eb_pole_frame;

/* The pole for `side` reaching for `wrist` (stage). Inside the box (the hand
 * near the body, between the shoulders) the micro pole (below, a little in
 * front) wins; outside it (the hand far out) the macro pole (out, below,
 * behind; pole.c says why not the reference's above-and-in-front). Across a band
 * around the box wall the two are blended with a smoothstep, so the elbow never
 * jumps. `out_macro_weight` (may be NULL) gets the macro share in [0, 1]. */
void eb_pole_target(eb_side side, const eb_pole_frame *frame, const vec3 wrist, vec3 out_pole,
                    float *out_macro_weight);


#endif

/* Bone lengths from body height and arm span. */
#ifndef EMBODY_PROPORTIONS_H
#define EMBODY_PROPORTIONS_H

#include "embody/avatar.h"

typedef struct eb_proportions {
	float height;           /* stature */
	float arm_span;         /* fingertip to fingertip */
	float eye_height;       /* floor to the eyes, standing */
	float hip_height;       /* floor to the hip joint centre */
	float hips_to_spine;
	float spine_to_chest;
	float chest_to_neck;    /* chest joint to the base of the neck */
	float neck_to_head;     /* base of the neck to the head joint (atlas) */
	float head_to_eyes_up;  /* head joint to the eyes, along +Y */
	float head_to_eyes_fwd; /* head joint to the eyes, along -Z */
	float clavicle_length;  /* sternum (clavicle joint) to the shoulder joint */
	float clavicle_drop;    /* shoulder joint below the clavicle joint's height, metres (>= 0) */
	float upper_arm_length; /* shoulder to elbow */
	float lower_arm_length; /* elbow to wrist */
	float hand_length;      /* wrist to fingertip */
} eb_proportions;

/* A body with zero fields gets the default adult body for those fields. */
void eb_proportions_from_body(const eb_body *body, eb_proportions *out_proportions);

/* The default body: used when nothing is known. */
eb_body eb_body_default(void);

#endif

/* Synthetic BVH files for the converter tests: one skeleton and one motion
 * (known world poses), written in different naming styles, channel orders,
 * units and rest-pose conventions, so every variant must convert to the same
 * truth. The skeleton faces +Z with +Y up, its left along +X; the clavicles
 * start on the midline, so the T-pose span is 2 × (clavicle + upper arm +
 * forearm + hand) = SYNTH_ARM_SPAN. */
#ifndef EMBODY_TEST_BVH_SYNTH_H
#define EMBODY_TEST_BVH_SYNTH_H

#include <stdbool.h>

#define SYNTH_CLAVICLE 0.17f
#define SYNTH_UPPER_ARM 0.28f
#define SYNTH_FOREARM 0.25f
#define SYNTH_HAND 0.18f
#define SYNTH_ARM_SPAN (2.0f * (SYNTH_CLAVICLE + SYNTH_UPPER_ARM + SYNTH_FOREARM + SYNTH_HAND))
#define SYNTH_FRAME_TIME (1.0 / 30.0)

typedef enum synth_names { SYNTH_NAMES_CMU, SYNTH_NAMES_COLLAR, SYNTH_NAMES_SUFFIX } synth_names;

/* Signed axes for rest-pose bone directions. */
typedef enum synth_axis {
	SYNTH_AXIS_NONE = -1, /* the canonical T-pose rest */
	SYNTH_AXIS_POS_X, SYNTH_AXIS_NEG_X, SYNTH_AXIS_POS_Y, SYNTH_AXIS_NEG_Y,
	SYNTH_AXIS_POS_Z, SYNTH_AXIS_NEG_Z,
} synth_axis;

typedef struct synth_options {
	synth_names names;
	const char *order;        /* rotation channel order, e.g. "ZXY" */
	bool child_positions;     /* position channels on every joint */
	float units_per_metre;    /* 1 (m) or 100 (cm) */
	synth_axis arm_axis;      /* upper arms, forearms and hands along this axis at rest */
	synth_axis all_axis;      /* every joint's first bone along this axis at rest */
	bool z_up;                /* the whole file turned so that +Z is up */
	int frames;
} synth_options;

void synth_defaults(synth_options *out_options);

/* The BVH text (free() it). */
char *synth_bvh(const synth_options *options);

#endif

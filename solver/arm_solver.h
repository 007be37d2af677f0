/* One interface for every arm solver: a shoulder-rooted chain
 * shoulder -> elbow -> wrist reaching for a wrist goal. */
#ifndef EMBODY_ARM_SOLVER_H
#define EMBODY_ARM_SOLVER_H

#include "embody/avatar.h"

typedef struct eb_arm_goal {
	eb_side side;
	vec3 shoulder;        /* chain root position (fixed), stage */
	versor torso;         /* chest orientation, stage: the frame joint limits live in */
	vec3 wrist;           /* wanted wrist position, stage */
	versor hand;          /* wanted hand orientation, stage (rest = identity) */
	vec3 pole;            /* point the elbow should bend toward, stage */
	float upper_length;
	float lower_length;
} eb_arm_goal;

typedef struct eb_arm_pose {
	versor upper; /* stage orientation of the upper arm bone (rest = identity) */
	versor lower; /* of the forearm */
	versor hand;  /* of the hand */
	vec3 elbow;   /* stage positions */
	vec3 wrist;
} eb_arm_pose;

typedef struct eb_arm_params {
	int max_iterations;       /* CCD and FABRIK */
	float tolerance;          /* metres */
	float ccd_damping_seconds;/* 0 = crisp */
	float blend_seconds;      /* cross-fade after a solver switch */
} eb_arm_params;

#endif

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

/* Per-arm state of the dispatcher: warm starts, damping and the blend after a
 * solver switch. Defined in arm_solver_state.h so eb_avatar can embed it. */
#include "arm_solver_state.h"

void eb_arm_solver_init(eb_arm_solver_state *state);
/* Solves one arm with `kind`; a change of kind since the previous call blends
 * from the old solver's pose over params->blend_seconds. */
void eb_arm_solver_step(eb_arm_solver_state *state, eb_arm_solver_kind kind,
                        const eb_arm_goal *goal, const eb_arm_params *params, float dt,
                        eb_arm_pose *out_pose);

#endif

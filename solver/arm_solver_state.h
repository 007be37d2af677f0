/* Per-arm state of the arm-solver dispatcher (embedded in eb_avatar). */
#ifndef EMBODY_ARM_SOLVER_STATE_H
#define EMBODY_ARM_SOLVER_STATE_H

#include <stdbool.h>

#include "embody/avatar.h"

/* An arm as the solvers see it: the upper arm's orientation and the elbow's
 * flexion about its hinge. Everything else (elbow and wrist positions, the
 * forearm orientation) follows from these, the shoulder and the bone lengths,
 * so bone lengths cannot drift. In eb_arm_solver_state the orientation is
 * relative to the torso; in the solver functions it is in stage space. */
typedef struct eb_arm_chain {
	versor upper;
	float elbow; /* radians, 0 = straight, positive = flexion */
} eb_arm_chain;

typedef struct eb_arm_solver_state {
	bool has_output;
	eb_arm_solver_kind kind;                  /* solver of the previous step */
	eb_arm_chain output;                      /* previous output, torso-relative */
	eb_arm_pose output_pose;                  /* previous output, stage */
	eb_arm_chain warm[EB_ARM_SOLVER_COUNT];   /* each solver's own previous result, torso-relative */
	bool warm_valid[EB_ARM_SOLVER_COUNT];     /* solver ran in the previous step */
	eb_arm_chain ccd_solution;                /* CCD's undamped result: where its iterations start */
	bool blending;
	bool blend_from_frozen;                   /* a switch during a blend: fade from a snapshot */
	eb_arm_solver_kind blend_from;            /* else: the old solver keeps running until faded out */
	eb_arm_chain blend_snapshot;              /* torso-relative */
	float blend_elapsed;                      /* seconds since the switch */
	int iterations;                           /* iterations the active solver used last step */
} eb_arm_solver_state;

#endif

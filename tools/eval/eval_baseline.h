/* The two baselines of embody-eval, re-created from the reference design
 * (../shared/reference, section 3.5 "BoneIK" and "CCD IK") on the solver's
 * own arm interface (solver/arm_solver.h), so that the same torso, goals and
 * measurements apply and only the arm solving differs:
 *
 * - two-bone, one fixed pole: the analytic two-bone solve (law of cosines)
 *   with a single pole point shared by both arms, fixed in the body frame
 *   ("parented to the user avatar in a single pole position for both
 *   controllers", the reference's first design; it gives no coordinates, so
 *   we put it on the midline, one half arm length below and behind the
 *   chest), and no joint limits (Babylon's BoneIK has none). The hand takes
 *   the controller's orientation as in the reference's BoneIK avatar.
 * - damped CCD without limits: cyclic coordinate descent over a ball-jointed
 *   elbow and shoulder (no hinge, no angle limits), each step's solution
 *   approached by a frame-rate independent exponential with the config's
 *   ccd_damping_seconds, as the reference damps its CCD; no wrist rotation
 *   (the reference's CCD avatar has none): the hand keeps the forearm's
 *   orientation. */
#ifndef EMBODY_EVAL_BASELINE_H
#define EMBODY_EVAL_BASELINE_H

#include <stdbool.h>

#include "arm_solver.h"

/* The shared pole, stage: `chest` the chest joint, `body` the body yaw
 * rotation, `arm_length` upper + lower arm. */
void ebt_baseline_fixed_pole(const vec3 chest, const versor body, float arm_length, vec3 out_pole);

/* Two-bone without limits toward goal->pole. */
void ebt_baseline_two_bone(const eb_arm_goal *goal, eb_arm_pose *out_pose);

typedef struct ebt_baseline_ccd {
	bool has_state;
	versor upper;  /* upper arm relative to the torso (goal->torso) */
	versor lower;  /* forearm relative to the upper arm */
} ebt_baseline_ccd;

void ebt_baseline_ccd_init(ebt_baseline_ccd *state);

/* One frame: params->max_iterations passes (wrist to shoulder) or until the
 * wrist is within params->tolerance, then the damping over dt. */
void ebt_baseline_ccd_step(ebt_baseline_ccd *state, const eb_arm_goal *goal,
                           const eb_arm_params *params, float dt, eb_arm_pose *out_pose);

#endif

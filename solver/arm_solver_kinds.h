/* The arm solvers behind eb_arm_solver_step. Chains are in stage space.
 * `warm` is the solver's starting pose (its previous result, or the pose
 * being blended from); NULL when there is no history. Each returns the
 * iterations it used. The goal must be finite with unit quaternions and
 * positive lengths (eb_arm_solver_step checks). */
#ifndef EMBODY_ARM_SOLVER_KINDS_H
#define EMBODY_ARM_SOLVER_KINDS_H

#include "arm_chain.h"

/* Here `warm_local` is torso-relative (as the dispatcher keeps it): the
 * analytic solve needs it only when the pole is on the reach line. */
int eb_two_bone_solve(const eb_arm_goal *goal, const eb_arm_chain *warm_local, eb_arm_chain *out_chain);

/* Iterates from `warm` (its previous undamped solution) to out_solution;
 * with params->ccd_damping_seconds > 0, out_shown follows it from `shown`
 * (the previous damped pose; NULL: no history, no damping) with that time
 * constant over dt. */
int eb_ccd_solve(const eb_arm_goal *goal, const eb_arm_params *params, const eb_arm_chain *warm,
                 const eb_arm_chain *shown, float dt, eb_arm_chain *out_solution,
                 eb_arm_chain *out_shown);

int eb_fabrik_solve(const eb_arm_goal *goal, const eb_arm_params *params, const eb_arm_chain *warm,
                    eb_arm_chain *out_chain);

#endif

/* --oracle: an avatar given the subject's true arm geometry instead of what
 * calibration would fit, so that calibration error and IK error can be told
 * apart. eb_body holds only height and arm span, from which the solver
 * derives every bone by fixed proportions (solver/proportions.c); the oracle
 * sets the body the converter measured AND then overwrites the arm lengths
 * with the true ones. The public API has no call for that, so this reaches
 * into the avatar's internal state (solver/avatar_internal.h) from the eval
 * tool only; the layer never does this. */
#ifndef EMBODY_EVAL_ORACLE_H
#define EMBODY_EVAL_ORACLE_H

#include <embody/avatar.h>

typedef struct ebt_eval_arm_truth {
	float upper_arm;     /* shoulder to elbow, metres */
	float lower_arm;     /* elbow to wrist */
	float half_shoulders;/* midline to shoulder joint: half the shoulder-to-shoulder distance */
	float shoulder_drop; /* shoulder joints below the neck joint, >= 0 */
} ebt_eval_arm_truth;

/* Measured on a frame of true joints (the T-pose). */
void ebt_eval_arm_truth_measure(const eb_pose truth[EB_JOINT_COUNT], ebt_eval_arm_truth *out_truth);

/* Rebuilds the avatar's skeleton with these arms (the torso keeps the
 * proportions of its body). Call after eb_avatar_create and never let the
 * avatar calibrate or change its body afterwards: that would refit the arms. */
void ebt_eval_oracle_apply(eb_avatar *avatar, const ebt_eval_arm_truth *truth);

#endif

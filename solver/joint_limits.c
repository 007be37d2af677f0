#include "joint_limits.h"

#include <math.h>

#include <cglm/cglm.h>

#include "arm_chain.h"
#include "arm_twist.h"

static const eb_joint_limits default_limits = {
	.elbow_min = 0.0f,
	.elbow_max = 150.0f * GLM_PIf / 180.0f,
	.shoulder_cone_forward = 45.0f * GLM_PIf / 180.0f,
	.shoulder_swing_max = 110.0f * GLM_PIf / 180.0f,
	.shoulder_twist_min = -100.0f * GLM_PIf / 180.0f,
	.shoulder_twist_max = 120.0f * GLM_PIf / 180.0f,
	.wrist_swing_max = 80.0f * GLM_PIf / 180.0f,
};

const eb_joint_limits *eb_joint_limits_default(void)
{
	return &default_limits;
}

float eb_limit_elbow(const eb_joint_limits *limits, float elbow)
{
	if (!(elbow >= limits->elbow_min))
		return limits->elbow_min;
	if (elbow > limits->elbow_max)
		return limits->elbow_max;
	return elbow;
}

/* The shoulder orientation relative to its neutral: torso * neutral * relative. */
static void shoulder_relative(const eb_joint_limits *limits, eb_side side, versor torso,
                              versor upper, versor out_neutral, versor out_relative)
{
	vec3 hinge;
	versor torso_inv, local, neutral_inv;

	eb_arm_hinge_axis(side, hinge);
	glm_quatv(out_neutral, limits->shoulder_cone_forward, hinge);
	glm_quat_conjugate(torso, torso_inv);
	glm_quat_mul(torso_inv, upper, local);
	glm_quat_conjugate(out_neutral, neutral_inv);
	glm_quat_mul(neutral_inv, local, out_relative);
	glm_quat_normalize(out_relative);
}

static float swing_angle(versor swing)
{
	return 2.0f * atan2f(glm_quat_imaglen(swing), fabsf(swing[3]));
}

/* Limits the rotation angle of `swing` (any axis) to `max`. */
static bool clamp_swing(versor swing, float max)
{
	float angle = swing_angle(swing);
	vec3 axis;

	if (angle <= max)
		return false;
	glm_quat_imagn(swing, axis);
	if (swing[3] < 0.0f)
		glm_vec3_negate(axis);
	glm_quatv(swing, max, axis);
	return true;
}

void eb_limit_shoulder_measure(const eb_joint_limits *limits, eb_side side, versor torso,
                               versor upper, float *out_swing, float *out_twist)
{
	vec3 axis;
	versor neutral, relative, swing, twist;

	shoulder_relative(limits, side, torso, upper, neutral, relative);
	eb_arm_rest_axis(side, axis);
	eb_swing_twist(relative, axis, swing, twist);
	*out_swing = swing_angle(swing);
	*out_twist = eb_arm_side_sign(side) * eb_twist_angle(twist, axis);
}

bool eb_limit_shoulder(const eb_joint_limits *limits, eb_side side, versor torso, versor upper)
{
	vec3 axis;
	versor neutral, relative, swing, twist, local, stage;
	float sign = eb_arm_side_sign(side);
	float twist_angle;
	bool changed = false;

	eb_arm_rest_axis(side, axis);
	/* a second pass settles the rare case of a swing near a half turn, whose
	 * twist is only defined once the swing is clamped */
	for (int pass = 0; pass < 2; pass++) {
		bool clamped;

		shoulder_relative(limits, side, torso, upper, neutral, relative);
		eb_swing_twist(relative, axis, swing, twist);
		clamped = clamp_swing(swing, limits->shoulder_swing_max);
		twist_angle = sign * eb_twist_angle(twist, axis);
		if (twist_angle < limits->shoulder_twist_min || twist_angle > limits->shoulder_twist_max) {
			twist_angle = glm_clamp(twist_angle, limits->shoulder_twist_min,
			                        limits->shoulder_twist_max);
			glm_quatv(twist, sign * twist_angle, axis);
			clamped = true;
		}
		if (!clamped)
			break;
		glm_quat_mul(swing, twist, relative);
		glm_quat_mul(neutral, relative, local);
		glm_quat_mul(torso, local, stage);
		glm_quat_normalize_to(stage, upper);
		changed = true;
	}
	return changed;
}

float eb_limit_wrist_measure(eb_side side, versor lower, versor hand)
{
	vec3 axis, lower_axis, hand_axis;

	eb_arm_rest_axis(side, axis);
	glm_quat_rotatev(lower, axis, lower_axis);
	glm_quat_rotatev(hand, axis, hand_axis);
	return glm_vec3_angle(lower_axis, hand_axis);
}

bool eb_limit_wrist(const eb_joint_limits *limits, eb_side side, versor lower, versor hand)
{
	vec3 axis;
	versor lower_inv, local, swing, twist, clamped, stage;

	eb_arm_rest_axis(side, axis);
	glm_quat_conjugate(lower, lower_inv);
	glm_quat_mul(lower_inv, hand, local);
	eb_swing_twist(local, axis, swing, twist);
	if (!clamp_swing(swing, limits->wrist_swing_max))
		return false;
	glm_quat_mul(swing, twist, clamped);
	glm_quat_mul(lower, clamped, stage);
	glm_quat_normalize_to(stage, hand);
	return true;
}

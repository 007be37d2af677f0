#include "arm_twist.h"

#include <math.h>

#include <cglm/cglm.h>

#include "arm_chain.h"

void eb_swing_twist(versor q, vec3 axis, versor out_swing, versor out_twist)
{
	float along = q[0] * axis[0] + q[1] * axis[1] + q[2] * axis[2];
	versor twist = {axis[0] * along, axis[1] * along, axis[2] * along, q[3]};
	float norm = glm_quat_norm(twist);
	versor twist_inv;

	if (norm < 1e-6f) {
		/* a half turn of swing: the twist is undefined, take none */
		glm_quat_identity(out_twist);
		glm_quat_copy(q, out_swing);
		return;
	}
	glm_vec4_scale(twist, 1.0f / norm, twist);
	glm_quat_conjugate(twist, twist_inv);
	glm_quat_mul(q, twist_inv, out_swing);
	glm_quat_normalize(out_swing);
	glm_quat_copy(twist, out_twist);
}

float eb_twist_angle(versor twist, vec3 axis)
{
	float s = twist[0] * axis[0] + twist[1] * axis[1] + twist[2] * axis[2];
	float angle = 2.0f * atan2f(s, twist[3]);

	if (angle > GLM_PIf)
		angle -= 2.0f * GLM_PIf;
	else if (angle <= -GLM_PIf)
		angle += 2.0f * GLM_PIf;
	return angle;
}

void eb_arm_twist_share(eb_side side, versor twist, versor out_share)
{
	const float half_sqrt2 = 0.70710678f;               /* sin, cos of 45 deg */
	const float sin_22_5 = 0.38268343f, cos_22_5 = 0.92387953f;
	float sign = eb_arm_side_sign(side);
	vec3 axis;
	versor thumb_up_inv, from_thumb_up, half_thumb_up;
	float norm;

	eb_arm_rest_axis(side, axis);
	/* the twist measured from thumb-up (anatomical +90 deg), within +-180 deg */
	glm_quat_init(thumb_up_inv, -axis[0] * sign * half_sqrt2, 0.0f, 0.0f, half_sqrt2);
	glm_quat_mul(thumb_up_inv, twist, from_thumb_up);
	if (from_thumb_up[3] < 0.0f)
		glm_vec4_negate(from_thumb_up);
	/* half of it (the normalised sum with the identity), plus half of thumb-up */
	from_thumb_up[3] += 1.0f;
	norm = glm_quat_norm(from_thumb_up);
	glm_vec4_scale(from_thumb_up, 1.0f / norm, from_thumb_up);
	glm_quat_init(half_thumb_up, axis[0] * sign * sin_22_5, 0.0f, 0.0f, cos_22_5);
	glm_quat_mul(half_thumb_up, from_thumb_up, out_share);
}

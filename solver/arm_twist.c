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

void eb_arm_twist_forearm(eb_side side, versor lower, versor hand, versor out_lower)
{
	vec3 axis;
	versor lower_inv, local, swing, twist, share;
	float sign = eb_arm_side_sign(side);
	float twist_anatomical, from_thumb_up;

	eb_arm_rest_axis(side, axis);
	glm_quat_conjugate(lower, lower_inv);
	glm_quat_mul(lower_inv, hand, local);
	eb_swing_twist(local, axis, swing, twist);
	/* positive = toward palm up (supination) on both sides */
	twist_anatomical = sign * eb_twist_angle(twist, axis);
	from_thumb_up = twist_anatomical - GLM_PI_2f;
	if (from_thumb_up <= -GLM_PIf)
		from_thumb_up += 2.0f * GLM_PIf;
	twist_anatomical = from_thumb_up + GLM_PI_2f;
	glm_quatv(share, sign * EB_FOREARM_TWIST_SHARE * twist_anatomical, axis);
	glm_quat_mul(lower, share, out_lower);
	glm_quat_normalize(out_lower);
}

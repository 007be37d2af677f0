#include "pole.h"

#include <cglm/cglm.h>

/* Box around the torso, body frame, centred on the chest: the side walls stand
 * just outside the shoulders; top, bottom, front and back are out of reach, as
 * in the reference design. */
#define EB_BOX_SIDE_MARGIN 0.05f
#define EB_BOX_REACH_FACTOR 1.5f
/* Half-width of the blend band around the wall, as a share of arm length. */
#define EB_BLEND_BAND 0.25f

/* Pole offsets from the shoulder, body frame (x outward from the midline, y up,
 * z toward the back), in arm lengths.
 *
 * The reference design put the macro pole above and in front of the avatar.
 * With anatomical shoulder limits (joint_limits.c: the upper arm's twist is
 * bounded) an elbow bent up and forward on a far reach needs more twist than a
 * shoulder has, and the wrist then misses its target: over the scripted motion
 * the reference's poles left the wrist up to 26 cm off reachable targets. A
 * reaching arm's elbow points out, down and back, so the macro pole sits there
 * (measured: no miss outside the turning phase). The micro pole keeps the
 * reference's "below and in front", with the elbow out. */
static const vec3 macro_offset = {0.5f, -0.5f, 0.5f};  /* out, below, behind */
static const vec3 micro_offset = {0.5f, -1.0f, -0.2f}; /* out, below, a little in front */

/* Signed distance to an axis-aligned box centred at the origin: < 0 inside. */
static float
box_distance(const vec3 p, const vec3 half_extent)
{
	vec3 q, outside;
	for (int i = 0; i < 3; i++)
		q[i] = fabsf(p[i]) - half_extent[i];
	glm_vec3_maxv(q, GLM_VEC3_ZERO, outside);
	return glm_vec3_norm(outside) + glm_min(glm_vec3_max(q), 0.0f);
}

void
eb_pole_target(eb_side side, const eb_pole_frame *frame, const vec3 wrist, vec3 out_pole,
               float *out_macro_weight)
{
	const float out = side == EB_SIDE_LEFT ? -1.0f : 1.0f;
	const float arm = frame->arm_length > 0.0f ? frame->arm_length : 0.5f;
	versor body_inv;
	glm_quat_conjugate((float *)frame->body, body_inv);

	vec3 local;
	glm_vec3_sub((float *)wrist, (float *)frame->chest, local);
	glm_quat_rotatev(body_inv, local, local);
	const float reach = EB_BOX_REACH_FACTOR * arm + frame->shoulder_half_width;
	vec3 half = {frame->shoulder_half_width + EB_BOX_SIDE_MARGIN, reach, reach};
	float band = EB_BLEND_BAND * arm;
	float w = glm_smoothstep(-band, band, box_distance(local, half));

	vec3 offset;
	glm_vec3_lerp((float *)micro_offset, (float *)macro_offset, w, offset);
	offset[0] *= out;
	glm_vec3_scale(offset, arm, offset);
	glm_quat_rotatev((float *)frame->body, offset, offset);
	glm_vec3_add((float *)frame->shoulder, offset, out_pole);
	if (out_macro_weight != NULL)
		*out_macro_weight = w;
}

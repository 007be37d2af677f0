#include "swivel.h"

#include <math.h>
#include <stdbool.h>

#include <cglm/cglm.h>

#include "arm_chain.h"
#include "joint_limits.h"

/* v minus its component along the unit u. */
static void perpendicular(const vec3 v, const vec3 u, vec3 out_v)
{
	glm_vec3_copy((float *)v, out_v);
	glm_vec3_muladds((float *)u, -glm_vec3_dot((float *)v, (float *)u), out_v);
}

/* Directions probed around the elbow's circle for an allowed swivel when the
 * wanted one is not, and the halvings from the nearest allowed one toward it
 * (ending within 30/64 deg of the limit). */
#define EB_SWIVEL_PROBES 12
#define EB_SWIVEL_BISECTIONS 6

/* An arm reaching along u with the shoulder's angle off that line fixed;
 * only the swivel is open. (The shoulder's limits bound the upper arm alone,
 * so the elbow's flexion does not enter.) */
typedef struct arm_shape {
	vec3 u;
	float cos_shoulder, sin_shoulder;
	mat3 frame; /* eb_limit_shoulder_frame's */
} arm_shape;

/* Whether the elbow offset toward n (unit, perpendicular to u) is within the
 * shoulder's range. */
static bool within_shoulder(const eb_arm_goal *goal, const arm_shape *shape, const vec3 n)
{
	vec3 bone, hinge;
	eb_arm_chain chain;
	glm_vec3_scale((float *)shape->u, shape->cos_shoulder, bone);
	glm_vec3_muladds((float *)n, shape->sin_shoulder, bone);
	glm_vec3_normalize(bone);
	glm_vec3_cross((float *)n, (float *)shape->u, hinge);
	mat3 axes;
	eb_arm_axes_from(goal->side, bone, hinge, axes);
	if (eb_limit_shoulder_clearly_within(eb_joint_limits_default(), (vec3 *)shape->frame, axes))
		return true;
	eb_arm_chain_from_axes(goal->side, bone, hinge, 0.0f, &chain);
	return !eb_limit_shoulder(eb_joint_limits_default(), goal->side, (float *)goal->torso, chain.upper);
}

/* from turned by angle toward across (both unit, perpendicular). */
static void turn(const vec3 from, const vec3 across, float angle, vec3 out_n)
{
	glm_vec3_scale((float *)from, cosf(angle), out_n);
	glm_vec3_muladds((float *)across, sinf(angle), out_n);
}

void eb_swivel_pole(const eb_arm_goal *goal, vec3 out_pole)
{
	const eb_joint_limits *limits = eb_joint_limits_default();
	const float l1 = goal->upper_length, l2 = goal->lower_length;
	const float reach_max = l1 + l2;
	const float reach_min = sqrtf(glm_max(l1 * l1 + l2 * l2 + 2.0f * l1 * l2 * limits->cos_elbow_max, 0.0f));
	vec3 u, hand_axis, away, prior, want;

	glm_vec3_copy((float *)goal->pole, out_pole);
	glm_vec3_sub((float *)goal->wrist, (float *)goal->shoulder, u);
	float dist = glm_vec3_norm(u);
	if (!(dist > 1e-6f))
		return;
	glm_vec3_scale(u, 1.0f / dist, u);
	dist = glm_clamp(dist, reach_min, reach_max);

	/* radius of the elbow's circle over the forearm: how far a turn of the
	 * swivel swings the forearm */
	float cos_shoulder = (l1 * l1 + dist * dist - l2 * l2) / (2.0f * l1 * dist);
	float radius = l1 * sqrtf(glm_max(1.0f - cos_shoulder * cos_shoulder, 0.0f));

	/* the forearm runs from the elbow along the hand's axis to the wrist, so
	 * the elbow lies against that axis off the line */
	eb_arm_rest_axis(goal->side, hand_axis);
	glm_quat_rotatev((float *)goal->hand, hand_axis, hand_axis);
	perpendicular(hand_axis, u, away);
	glm_vec3_scale(away, -(radius / l2) / (EB_SWIVEL_WRIST_SIGMA * EB_SWIVEL_WRIST_SIGMA), want);

	vec3 to_pole;
	glm_vec3_sub((float *)goal->pole, (float *)goal->shoulder, to_pole);
	perpendicular(to_pole, u, prior);
	float prior_norm = glm_vec3_norm(prior);
	if (prior_norm > 1e-4f)
		glm_vec3_muladds(prior, 1.0f / (prior_norm * EB_SWIVEL_PRIOR_SIGMA * EB_SWIVEL_PRIOR_SIGMA),
		                 want);

	float want_norm = glm_vec3_norm(want);
	if (!(want_norm > 1e-4f))
		return;
	glm_vec3_scale(want, 1.0f / want_norm, want);

	/* the wanted elbow may need more shoulder than there is (a hand held in
	 * a way no arm of these limits holds it, e.g. a controller in the other
	 * hand, or a prior that no far reach allows): then the wrist would miss.
	 * Keep the wrist: turn the swivel only as far as the shoulder needs. */
	arm_shape shape = {.u = {u[0], u[1], u[2]}};
	shape.cos_shoulder = cos_shoulder;
	shape.sin_shoulder = radius / l1;
	eb_limit_shoulder_frame(limits, goal->side, (float *)goal->torso, shape.frame);
	if (!within_shoulder(goal, &shape, want)) {
		/* the allowed swivel nearest the wanted one: the nearest allowed
		 * of EB_SWIVEL_PROBES around the circle (else the prior's), then
		 * halvings toward the wanted one up to the limit */
		vec3 across, n;
		glm_vec3_cross(u, want, across);
		float anchor = 0.0f;
		for (int k = 1; k <= EB_SWIVEL_PROBES / 2 && anchor == 0.0f; k++) {
			for (int sign = -1; sign <= 1; sign += 2) {
				float angle = sign * k * (2.0f * GLM_PIf / EB_SWIVEL_PROBES);
				turn(want, across, angle, n);
				if (within_shoulder(goal, &shape, n)) {
					anchor = angle;
					break;
				}
			}
		}
		if (anchor == 0.0f && prior_norm > 1e-4f) {
			/* an allowed range narrower than the probes' spacing */
			glm_vec3_scale(prior, 1.0f / prior_norm, n);
			if (within_shoulder(goal, &shape, n))
				anchor = atan2f(glm_vec3_dot(n, across), glm_vec3_dot(n, want));
		}
		if (anchor == 0.0f)
			goto done; /* no swivel is allowed: the solver clamps */
		float good = 1.0f, bad = 0.0f; /* shares of the anchor's angle */
		for (int i = 0; i < EB_SWIVEL_BISECTIONS; i++) {
			float t = 0.5f * (good + bad);
			turn(want, across, t * anchor, n);
			if (within_shoulder(goal, &shape, n))
				good = t;
			else
				bad = t;
		}
		turn(want, across, good * anchor, n);
		glm_vec3_copy(n, want);
	}
done:
	glm_vec3_copy((float *)goal->shoulder, out_pole);
	glm_vec3_muladds(want, reach_max, out_pole);
}

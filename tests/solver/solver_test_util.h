/* Shared helpers for the solver tests: building inputs from joint-level
 * wishes (a head joint, wrist points) and checking joints. */
#ifndef EMBODY_SOLVER_TEST_UTIL_H
#define EMBODY_SOLVER_TEST_UTIL_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include <cglm/cglm.h>

#include "embody/avatar.h"
#include "pose.h"

/* The neutral way of holding a controller, turned to `yaw`: grip pitched 45° up. */
static inline void
tu_grip_orientation(float yaw, versor out_q)
{
	versor q_yaw, q_pitch;
	glm_quatv(q_yaw, yaw, (vec3){0.0f, 1.0f, 0.0f});
	glm_quatv(q_pitch, glm_rad(45.0f), (vec3){1.0f, 0.0f, 0.0f});
	glm_quat_mul(q_yaw, q_pitch, out_q);
}

/* Sets the grip of `side` so that the wrist point lands at `wrist` with the grip orientation `q`. */
static inline void
tu_set_wrist(eb_input *in, const eb_config *c, eb_side side, const vec3 wrist, const versor q)
{
	vec3 offset;
	glm_quat_rotatev((float *)q, (float *)c->grip_to_wrist[side].position, offset);
	glm_vec3_sub((float *)wrist, offset, in->grip[side].position);
	glm_quat_copy((float *)q, in->grip[side].orientation);
	in->grip_valid[side] = true;
}

/* Sets the headset so that the head joint lands at `head` with orientation `q`. */
static inline void
tu_set_head(eb_input *in, const eb_config *c, const vec3 head, const versor q)
{
	eb_pose P_stage_head, P_head_view;
	glm_vec3_copy((float *)head, P_stage_head.position);
	glm_quat_copy((float *)q, P_stage_head.orientation);
	eb_pose_invert(&c->view_to_head, &P_head_view);
	eb_pose_compose(&P_stage_head, &P_head_view, &in->head);
	in->head_valid = true;
}

/* A user standing at the origin facing `yaw`, head joint at `head_height`,
 * hands held in front of the waist. */
static inline void
tu_standing(eb_input *in, const eb_config *c, float yaw, float head_height)
{
	memset(in, 0, sizeof(*in));
	versor q;
	glm_quatv(q, yaw, (vec3){0.0f, 1.0f, 0.0f});
	tu_set_head(in, c, (vec3){0.0f, head_height, 0.0f}, q);
	versor g;
	tu_grip_orientation(yaw, g);
	for (int side = 0; side < EB_SIDE_COUNT; side++) {
		vec3 w = {side == EB_SIDE_LEFT ? -0.2f : 0.2f, head_height - 0.5f, -0.3f};
		glm_quat_rotatev(q, w, w);
		w[1] = head_height - 0.5f;
		tu_set_wrist(in, c, (eb_side)side, w, g);
	}
}

static inline bool
tu_finite_joints(const eb_joint_state *j)
{
	for (int i = 0; i < EB_JOINT_COUNT; i++) {
		for (int k = 0; k < 3; k++)
			if (!isfinite(j[i].pose.position[k]))
				return false;
		float n = 0.0f;
		for (int k = 0; k < 4; k++) {
			if (!isfinite(j[i].pose.orientation[k]))
				return false;
			n += j[i].pose.orientation[k] * j[i].pose.orientation[k];
		}
		if (fabsf(n - 1.0f) > 1e-3f)
			return false;
	}
	return true;
}

/* Largest violation of child = parent ∘ rest offset over every bone but root->hips
 * (the root stays on the floor while the hips follow the head). */
static inline float
tu_max_bone_error(const eb_skeleton *s, const eb_joint_state *j)
{
	float worst = 0.0f;
	for (int i = 0; i < EB_JOINT_COUNT; i++) {
		int p = s->parent[i];
		if (p < 0 || i == EB_JOINT_HIPS)
			continue;
		vec3 expect;
		eb_pose_transform_point(&j[p].pose, s->rest_local[i].position, expect);
		float e = glm_vec3_distance(expect, (float *)j[i].pose.position);
		if (e > worst)
			worst = e;
	}
	return worst;
}

static inline float
tu_distance(const float *a, const float *b)
{
	return glm_vec3_distance((float *)a, (float *)b);
}

/* Deterministic pseudo-random numbers (xorshift), so failures replay. */
static inline uint32_t
tu_rand(uint32_t *state)
{
	uint32_t x = *state;
	x ^= x << 13;
	x ^= x >> 17;
	x ^= x << 5;
	return *state = x;
}

static inline float
tu_uniform(uint32_t *state, float lo, float hi)
{
	return lo + (hi - lo) * (float)(tu_rand(state) >> 8) / 16777216.0f;
}

static inline void
tu_random_quat(uint32_t *state, versor out_q)
{
	for (int k = 0; k < 4; k++)
		out_q[k] = tu_uniform(state, -1.0f, 1.0f);
	glm_quat_normalize(out_q);
}

#endif

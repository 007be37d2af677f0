#include "scripted_motion.h"

#include <math.h>
#include <string.h>

#include <cglm/cglm.h>

#include "proportions.h"

/* Keyframes for a 1.75 m user, in the body frame: origin on the floor under the
 * head, x to the right, y up, z backward (stage axes when the yaw is 0). */
typedef struct ebt_key {
	float t;
	vec3 wrist[EB_SIDE_COUNT]; /* left, right */
	float yaw_deg;             /* body yaw */
	float pitch_deg;           /* head pitch, negative = looking down */
	float crouch;              /* metres the head drops */
} ebt_key;

#define HOLD {{-0.20f, 1.05f, -0.30f}, {0.20f, 1.05f, -0.30f}}

static const ebt_key keys[] = {
	{0.0f, HOLD, 0, 0, 0},
	{1.5f, {{-0.20f, 1.05f, -0.30f}, {0.20f, 1.40f, -0.62f}}, 0, 0, 0},  /* reach forward, past reach */
	{3.0f, {{-0.25f, 1.00f, -0.35f}, {0.25f, 1.95f, -0.05f}}, 0, 0, 0},  /* reach up */
	{4.5f, {{-0.45f, 1.30f, -0.40f}, {0.65f, 1.40f, 0.00f}}, 0, 0, 0},   /* out to the side */
	{6.0f, HOLD, 0, 0, 0},
	{7.5f, {{0.15f, 1.25f, -0.25f}, {-0.15f, 1.30f, -0.22f}}, 0, 0, 0},  /* arms crossed */
	{10.5f, {{0.15f, 1.25f, -0.25f}, {-0.15f, 1.30f, -0.22f}}, 0, 0, 0},
	{12.0f, HOLD, 0, 0, 0},
	{14.0f, HOLD, 90, 0, 0},  /* turning */
	{16.0f, HOLD, -90, 0, 0},
	{18.0f, HOLD, 0, 0, 0},
	{19.5f, HOLD, 0, -60, 0}, /* looking down */
	{22.5f, HOLD, 0, -60, 0},
	{24.0f, HOLD, 0, 0, 0},
	/* crouching with the hands held still in the room (the keys add back the 0.40 m drop) */
	{26.0f, {{-0.20f, 1.45f, -0.32f}, {0.20f, 1.45f, -0.32f}}, 0, 0, 0.40f},
	{28.0f, {{-0.20f, 1.45f, -0.32f}, {0.20f, 1.45f, -0.32f}}, 0, 0, 0.40f},
	{30.0f, HOLD, 0, 0, 0},
};
#define KEY_COUNT ((int)(sizeof(keys) / sizeof(keys[0])))

#define REFERENCE_HEIGHT 1.75f
/* Eye height of the reference user, 0.936 H (Drillis & Contini). */
#define EYE_HEIGHT (0.936f * REFERENCE_HEIGHT)
/* Where the reference user's shoulder joints are, body frame. */
#define SHOULDER_X 0.19f
#define SHOULDER_Y 1.42f

const char *
ebt_scripted_motion_phase(double t)
{
	double u = fmod(t, EBT_MOTION_SECONDS);
	if (u < 0.0)
		u += EBT_MOTION_SECONDS;
	static const char *const names[] = {"reaching", "arms crossed", "turning", "looking down", "crouching"};
	int phase = (int)(u / 6.0);
	return names[phase < 5 ? phase : 4];
}

void
ebt_scripted_motion(double t, const eb_body *body, const eb_config *config, eb_input *out_input)
{
	eb_config defaults;
	if (config == NULL) {
		eb_config_init_default(&defaults);
		config = &defaults;
	}
	eb_proportions p;
	eb_proportions_from_body(body, &p);
	const float scale = p.height / REFERENCE_HEIGHT;

	float u = (float)fmod(t, EBT_MOTION_SECONDS);
	if (u < 0.0f)
		u += (float)EBT_MOTION_SECONDS;
	int k = 0;
	while (k + 2 < KEY_COUNT && keys[k + 1].t <= u)
		k++;
	const ebt_key *a = &keys[k], *b = &keys[k + 1];
	float s = glm_smooth(glm_clamp_zo((u - a->t) / (b->t - a->t)));

	float yaw = glm_rad(glm_lerp(a->yaw_deg, b->yaw_deg, s));
	float pitch = glm_rad(glm_lerp(a->pitch_deg, b->pitch_deg, s));
	float crouch = glm_lerp(a->crouch, b->crouch, s) * scale;
	versor q_body;
	glm_quatv(q_body, yaw, (vec3){0.0f, 1.0f, 0.0f});

	memset(out_input, 0, sizeof(*out_input));

	/* The head nods about its own joint; the view sits where view_to_head says. */
	eb_pose head;
	versor q_pitch;
	glm_quatv(q_pitch, pitch, (vec3){1.0f, 0.0f, 0.0f});
	glm_quat_mul(q_body, q_pitch, head.orientation);
	vec3 eyes_to_head = {config->view_to_head.position[0], config->view_to_head.position[1],
	                     config->view_to_head.position[2]};
	head.position[0] = 0.0f;
	head.position[1] = EYE_HEIGHT * scale + eyes_to_head[1] - crouch;
	head.position[2] = 0.0f;
	/* P_stage_view = P_stage_head ∘ P_head_view, P_head_view = (P_view_head)⁻¹. */
	versor q_vh_inv, q_view;
	glm_quat_conjugate((float *)config->view_to_head.orientation, q_vh_inv);
	glm_quat_mul(head.orientation, q_vh_inv, q_view);
	vec3 head_to_view;
	glm_quat_rotatev(q_vh_inv, eyes_to_head, head_to_view);
	glm_vec3_negate(head_to_view);
	glm_quat_rotatev(head.orientation, head_to_view, head_to_view);
	glm_vec3_add(head.position, head_to_view, out_input->head.position);
	glm_quat_copy(q_view, out_input->head.orientation);
	out_input->head_valid = true;

	/* Controllers held in the neutral way (grip pitched 45° up from the forearm),
	 * the forearm turned halfway from straight ahead toward the reach direction. */
	versor q_grip_neutral;
	glm_quatv(q_grip_neutral, glm_rad(45.0f), (vec3){1.0f, 0.0f, 0.0f});
	for (int side = 0; side < EB_SIDE_COUNT; side++) {
		vec3 w;
		glm_vec3_lerp((float *)a->wrist[side], (float *)b->wrist[side], s, w);
		glm_vec3_scale(w, scale, w);
		w[1] -= crouch;
		vec3 shoulder = {(side == EB_SIDE_LEFT ? -SHOULDER_X : SHOULDER_X) * scale,
		                 SHOULDER_Y * scale - crouch, 0.0f};
		vec3 ahead = {0.0f, 0.0f, -1.0f}, reach, forearm;
		glm_vec3_sub(w, shoulder, reach);
		glm_vec3_normalize(reach);
		glm_vec3_add(ahead, reach, forearm);
		if (glm_vec3_norm2(forearm) < 1e-6f)
			glm_vec3_copy(ahead, forearm);
		glm_vec3_normalize(forearm);
		versor q_aim, q_local, q_grip;
		glm_quat_from_vecs(ahead, forearm, q_aim);
		glm_quat_mul(q_aim, q_grip_neutral, q_local);
		glm_quat_mul(q_body, q_local, q_grip);
		glm_quat_rotatev(q_body, w, w);
		/* grip = wrist - q_grip · p_grip_wrist */
		vec3 offset;
		glm_quat_rotatev(q_grip, (float *)config->grip_to_wrist[side].position, offset);
		glm_vec3_sub(w, offset, out_input->grip[side].position);
		glm_quat_copy(q_grip, out_input->grip[side].orientation);
		out_input->grip_valid[side] = true;
	}
}

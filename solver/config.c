/* The documented defaults of eb_config (docs/skeleton.md repeats them). */
#include <string.h>

#include <cglm/cglm.h>

#include "embody/avatar.h"
#include "pose.h"
#include "proportions.h"

/* OpenXR's grip pose sits at the palm centroid of the closed fist, -Z through
 * the tube of the fingers (little finger to thumb), +X to the right for both
 * hands. Holding a Touch-style controller with the forearm level and pointing
 * forward, that tube points up and forward: the grip frame is pitched about 45°
 * up from the forearm (the figure godot-xr-tools uses between grip and hand). */
#define EB_GRIP_PITCH_DEG 45.0f
/* In that neutral hold, the wrist joint centre is this far from the grip
 * origin: back along the forearm, and toward the back of the hand. */
#define EB_WRIST_BEHIND_GRIP 0.07f
#define EB_WRIST_TO_BACK_OF_HAND 0.02f

/* P_grip_wrist for one side. The hand frame is the rest-pose hand frame (bone
 * along -X for the left hand, +X for the right, palm down) carried to the
 * neutral hold: bone forward along -Z, palm facing the other hand. */
static void
grip_to_wrist_default(eb_side side, eb_pose *out_pose)
{
	const float out = side == EB_SIDE_LEFT ? -1.0f : 1.0f; /* away from the body's midline */
	versor grip_neutral, turn, roll, hand_neutral, grip_inv;

	/* Stage orientation of the grip and of the hand in the neutral hold, body facing -Z. */
	glm_quatv(grip_neutral, glm_rad(EB_GRIP_PITCH_DEG), (vec3){1.0f, 0.0f, 0.0f});
	glm_quatv(turn, out * glm_rad(90.0f), (vec3){0.0f, 1.0f, 0.0f});
	glm_quatv(roll, -out * glm_rad(90.0f), (vec3){0.0f, 0.0f, 1.0f});
	glm_quat_mul(roll, turn, hand_neutral);

	glm_quat_conjugate(grip_neutral, grip_inv);
	glm_quat_mul(grip_inv, hand_neutral, out_pose->orientation);
	glm_quat_normalize(out_pose->orientation);

	vec3 offset_stage = {out * EB_WRIST_TO_BACK_OF_HAND, 0.0f, EB_WRIST_BEHIND_GRIP};
	glm_quat_rotatev(grip_inv, offset_stage, out_pose->position);
}

void
eb_config_init_default(eb_config *out_config)
{
	eb_config *c = out_config;
	memset(c, 0, sizeof(*c));
	c->arm_solver = EB_ARM_SOLVER_TWO_BONE;
	c->forward = EB_FORWARD_HISTORY;

	/* The head joint (atlas) sits below and behind the eyes. */
	eb_body body = eb_body_default();
	eb_proportions p;
	eb_proportions_from_body(&body, &p);
	eb_pose_identity(&c->view_to_head);
	c->view_to_head.position[1] = -p.head_to_eyes_up;
	c->view_to_head.position[2] = p.head_to_eyes_fwd;

	grip_to_wrist_default(EB_SIDE_LEFT, &c->grip_to_wrist[EB_SIDE_LEFT]);
	grip_to_wrist_default(EB_SIDE_RIGHT, &c->grip_to_wrist[EB_SIDE_RIGHT]);

	c->body_back_shift = 0.05f;
	c->ccd_damping_seconds = 0.03f;
	c->ik_max_iterations = 12;
	c->ik_tolerance = 0.001f;
	c->solver_blend_seconds = 0.25f;
	c->calibration.advance_button = EB_BUTTON_RIGHT_A;
	c->calibration.cancel_button = EB_BUTTON_RIGHT_B;
	c->calibration.capture_seconds = 0.5f;
}

/* Body-forward (torso yaw) estimation from the head and the two hands. */
#ifndef EMBODY_FORWARD_H
#define EMBODY_FORWARD_H

#include "embody/avatar.h"

typedef struct eb_forward_input {
	eb_pose head;                /* P_stage_view */
	vec3 hand[EB_SIDE_COUNT];    /* wrist points, stage */
	bool head_valid;
	bool hand_valid[EB_SIDE_COUNT];
} eb_forward_input;

/* Fixed-size state of both estimators; defined in forward_state.h so eb_avatar can embed it. */
#include "forward_state.h"

void eb_forward_init(eb_forward_state *state);
/* Returns the body yaw in radians about +Y (0 = facing -Z), frame-rate independent in dt. */
float eb_forward_step(eb_forward_state *state, eb_forward_kind kind,
                      const eb_forward_input *input, float dt);

#endif

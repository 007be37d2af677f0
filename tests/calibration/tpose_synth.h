/* Synthetic users for the calibration tests: the rest (T-) pose of the skeleton
 * the solver builds for a body, placed in the stage and read the way the layer
 * reads a headset and two controllers. */
#ifndef EBT_TPOSE_SYNTH_H
#define EBT_TPOSE_SYNTH_H

#include <stdbool.h>

#include <cglm/cglm.h>

#include "embody/avatar.h"
#include "calibration_fit.h"

typedef struct ebt_frame {
	eb_input input;
	vec3 wrist[EB_SIDE_COUNT];
	bool wrist_valid[EB_SIDE_COUNT];
} ebt_frame;

/* The T-pose of `body` standing with its root at `origin` (on the floor),
 * turned `yaw` radians about +Y. */
void ebt_tpose(const eb_body *body, float yaw, const vec3 origin, eb_tpose *out_tpose);

/* An input frame showing `tpose`, everything tracked, no button held. */
void ebt_frame_from_tpose(const eb_tpose *tpose, ebt_frame *out_frame);

/* Moves a point of the pose by `offset` expressed in the body's frame
 * (+X to the user's right, +Y up, -Z forward). */
void ebt_move(float yaw, vec3 point, const vec3 body_offset);

#endif

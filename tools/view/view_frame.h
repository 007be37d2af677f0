/* One avatar frame as embody-view draws it, whichever source it came from:
 * a live shared-memory block or a JSON line ("joints": [{name, position,
 * orientation, flags}], as printed by embody-dump and the client's --avatar). */
#ifndef EBT_VIEW_FRAME_H
#define EBT_VIEW_FRAME_H

#include <stdbool.h>
#include <stdint.h>

#include <cglm/types.h>

#include "shm_reader.h"

#ifdef __cplusplus
extern "C" {
#endif

#define EBT_VIEW_MAX_JOINTS 64
#define EBT_VIEW_NAME_MAX 32

typedef struct ebt_view_joint {
	char name[EBT_VIEW_NAME_MAX];
	vec3 position;      /* P_stage_joint position */
	versor orientation; /* x, y, z, w */
	uint32_t flags;     /* EB_JOINT_* (XrSpaceLocationFlags bits) */
} ebt_view_joint;

typedef struct ebt_view_frame {
	int joint_count;
	ebt_view_joint joints[EBT_VIEW_MAX_JOINTS];
	bool has_frame_number;
	uint64_t frame_number;
	bool has_time;
	double time_seconds;
	char calibration_state[32]; /* "" when unknown */
	bool has_active;
	bool active;
} ebt_view_frame;

void ebt_view_frame_from_snapshot(const ebt_shm_snapshot *snapshot, ebt_view_frame *out_frame);

/* Index of the joint called `name`, or -1. */
int ebt_view_frame_find(const ebt_view_frame *frame, const char *name);

/* Index of the joint's parent in the embody skeleton, or -1 (root, a joint
 * of another skeleton, or a parent missing from the frame). */
int ebt_view_frame_parent(const ebt_view_frame *frame, int joint);

/* The body-forward direction on the floor (unit, y = 0) from the root's
 * orientation (the hips' when there is no root); false if neither is there
 * with a valid orientation. */
bool ebt_view_frame_forward(const ebt_view_frame *frame, vec3 out_forward);

#ifdef __cplusplus
}
#endif

#endif

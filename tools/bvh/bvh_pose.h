/* A pose of a whole BVH skeleton: one rotation and one position per file
 * joint (local: P_parent_joint, or world: the file's axes and units). */
#ifndef EMBODY_BVH_POSE_H
#define EMBODY_BVH_POSE_H

#include <stdbool.h>

#include <cglm/types.h>

#include "bvh_parse.h"

typedef struct bvh_pose {
	versor *rotation; /* heap, joint_count */
	vec3 *position;   /* heap, joint_count */
} bvh_pose;

bool bvh_pose_alloc(bvh_pose *pose, int joint_count);
void bvh_pose_free(bvh_pose *pose);
void bvh_pose_copy(const bvh_pose *from, bvh_pose *to, int joint_count);

/* Per joint: rotations slerped the short way round, positions lerped. */
void bvh_pose_blend(const bvh_pose *p, const bvh_pose *q, float u, bvh_pose *out, int joint_count);

/* Local poses of one file frame; of the rest pose (offsets, no rotation). */
void bvh_pose_of_frame(const bvh_file *file, int frame, bvh_pose *out_local);
void bvh_pose_rest(const bvh_file *file, bvh_pose *out_local);

/* Local poses at `clip` seconds from the file's first frame, blended between
 * the two frames around it (exactly a file frame's when it falls on one),
 * clamped to the clip. `scratch_a` and `scratch_b` are working space. */
void bvh_pose_sample(const bvh_file *file, double clip, bvh_pose *scratch_a, bvh_pose *scratch_b,
                     bvh_pose *out_local);

/* World poses by forward kinematics. */
void bvh_pose_world(const bvh_file *file, const bvh_pose *local, bvh_pose *out_world);

#endif

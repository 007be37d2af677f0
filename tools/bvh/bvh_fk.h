/* Forward kinematics of a BVH skeleton: the world pose of every joint and end
 * site in one frame, in the file's axes and units.
 *
 * A joint's local translation is its OFFSET, except that a position channel
 * sets that axis (files that carry position channels on every joint write the
 * offset there); its local rotation is the product of its rotation channels in
 * the file's order (CHANNELS ... Zrotation Xrotation Yrotation is Rz·Rx·Ry), so
 * P_parent_joint maps a point p in the joint's frame to R·p + t. */
#ifndef EMBODY_BVH_FK_H
#define EMBODY_BVH_FK_H

#include <cglm/types.h>

#include "bvh_parse.h"

void bvh_fk_local(const bvh_file *file, int joint, const float *values, versor out_rotation,
                  vec3 out_translation);

/* World rotations and positions from local ones (arrays of joint_count). */
void bvh_fk_world(const bvh_file *file, const versor *local_rotation, const vec3 *local_translation,
                  versor *out_rotation, vec3 *out_position);

/* Both steps for one row of channel values. */
void bvh_fk_frame(const bvh_file *file, const float *values, versor *out_rotation,
                  vec3 *out_position);

#endif

/* The fixed joint table: parents, names, XR_FB_body_tracking indices, and the
 * rest (T-) pose built from proportions. */
#ifndef EMBODY_SKELETON_H
#define EMBODY_SKELETON_H

#include "embody/avatar.h"
#include "proportions.h"

/* Parent of `joint`, -1 for the root. */
int eb_joint_parent(eb_joint joint);

/* Fills parents, rest_local (P_parent_joint) and rest (P_root_joint) for a
 * T-pose facing -Z: root on the floor, torso straight up, arms along -X (left)
 * and +X (right), every orientation the identity. */
void eb_skeleton_build(const eb_proportions *proportions, eb_skeleton *out_skeleton);

/* Length of the bone from the parent of `joint` to `joint` in the rest pose. */
float eb_skeleton_bone_length(const eb_skeleton *skeleton, eb_joint joint);

#endif

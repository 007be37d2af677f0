/* Shared geometry of the arm solvers: rest axes, forward kinematics, building
 * a chain from a bone direction and a hinge axis, the pole direction, and the
 * finished pose (hand, wrist limit, forearm twist).
 *
 * Axes per side (rest pose, bone-local = stage when the orientation is the
 * identity): the upper and lower arm point along a = -X (left) / +X (right).
 * The elbow hinge axis is h = a x (0,0,-1) = -Y (left) / +Y (right), so a
 * positive flexion about h turns the forearm from a toward -Z (forward). For a
 * bent arm, h = n x u where u points from the shoulder to the wrist and n from
 * that line toward the elbow. */
#ifndef EMBODY_ARM_CHAIN_H
#define EMBODY_ARM_CHAIN_H

#include <stdbool.h>

#include "arm_solver.h"

/* Inline: every solver step asks for these a few dozen times. */
static inline float eb_arm_side_sign(eb_side side) /* -1 left, +1 right */
{
	return side == EB_SIDE_LEFT ? -1.0f : 1.0f;
}

static inline void eb_arm_rest_axis(eb_side side, vec3 out_axis)
{
	out_axis[0] = eb_arm_side_sign(side);
	out_axis[1] = 0.0f;
	out_axis[2] = 0.0f;
}

static inline void eb_arm_hinge_axis(eb_side side, vec3 out_axis)
{
	out_axis[0] = 0.0f;
	out_axis[1] = eb_arm_side_sign(side);
	out_axis[2] = 0.0f;
}

/* Elbow and wrist positions of a stage-space chain. */
void eb_arm_chain_positions(const eb_arm_goal *goal, const eb_arm_chain *chain,
                            vec3 out_elbow, vec3 out_wrist);

/* The hinge-only forearm orientation (no twist share). */
void eb_arm_chain_lower(eb_side side, const eb_arm_chain *chain, versor out_lower);

/* Stage hinge axis of a stage-space chain. */
void eb_arm_chain_hinge(eb_side side, const eb_arm_chain *chain, vec3 out_hinge);

/* A chain whose upper arm points along `bone` (unit) with the elbow hinge
 * along `hinge` (made perpendicular to `bone` here; must not be parallel). */
void eb_arm_chain_from_axes(eb_side side, vec3 bone, vec3 hinge, float elbow,
                            eb_arm_chain *out_chain);

/* The upper arm's stage axes of that chain (columns: images of +X, +Y, +Z). */
void eb_arm_axes_from(eb_side side, vec3 bone, vec3 hinge, mat3 out_axes);

/* The chain with those upper-arm axes. */
void eb_arm_chain_from_axes_mat3(mat3 axes, float elbow, eb_arm_chain *out_chain);

/* Unit direction perpendicular to `u` (unit) toward which the elbow should
 * move: toward the goal's pole, else (pole on the line) the one implied by
 * `hinge_hint`, else by the torso. */
void eb_arm_pole_direction(const eb_arm_goal *goal, vec3 u, vec3 hinge_hint, vec3 out_n);

/* Its first choice alone: false when the pole is on the line through u. */
bool eb_arm_pole_side(const eb_arm_goal *goal, vec3 u, vec3 out_n);

/* Rotates the chain about the shoulder-to-wrist line (the wrist stays put) so
 * the elbow lies on the pole's side in the plane of shoulder, wrist and pole. */
void eb_arm_chain_swivel_to_pole(const eb_arm_goal *goal, eb_arm_chain *chain);

/* The elbow flexion (within the elbow's limits) that puts the wrist at the
 * goal's distance from the shoulder. */
float eb_arm_flexion_for_reach(const eb_arm_goal *goal);

/* Whether an iterative solver starting from flexion `elbow` should restart
 * from `fitting` instead: more than a quarter less or a third more than it.
 * From there CCD and FABRIK crawl (near full extension a change of flexion
 * barely changes the reach, so each iteration gains little; a straight arm
 * with the goal on its line does not move at all). The iterations then
 * refine the restarted arm under the joint limits. */
bool eb_arm_flexion_needs_restart(float elbow, float fitting);

/* Restarts a chain from flexion `fitting`, bent toward the pole. */
void eb_arm_chain_restart(const eb_arm_goal *goal, float fitting, eb_arm_chain *chain);

/* The rest chain (T-pose arm, slightly bent so iterative solvers can start). */
void eb_arm_chain_rest(eb_arm_chain *out_chain);

/* The stage pose of a chain: positions, the forearm with its share of the
 * hand's twist, and the hand from goal->hand within the wrist limits. */
void eb_arm_chain_finish(const eb_arm_goal *goal, const eb_arm_chain *chain, eb_arm_pose *out_pose);

/* Chain interpolation: slerp of the upper arm, lerp of the flexion. */
void eb_arm_chain_mix(const eb_arm_chain *from, const eb_arm_chain *to, float t,
                      eb_arm_chain *out_chain);

/* Stage <-> torso-relative. */
void eb_arm_chain_to_local(const eb_arm_goal *goal, const eb_arm_chain *stage, eb_arm_chain *out_local);
void eb_arm_chain_to_stage(const eb_arm_goal *goal, const eb_arm_chain *local, eb_arm_chain *out_stage);

/* Slerp along the shorter arc, normalised. */
void eb_quat_slerp_short(versor from, versor to, float t, versor out_q);

#endif

/* The BVH-to-trace conversion: axes and units, the reference pose and the
 * T-pose, then one trace frame per output tick (calibration, blend, motion). */
#include "bvh_to_trace.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "bvh_fk.h"
#include "pose.h"

#define TORSO_UPRIGHT_COS 0.9063f  /* cos 25°: a rest pose this close to upright */
#define SHOULDERS_APART 0.25f      /* rest shoulder width, relative to hips-to-head */
#define LEGS_BELOW_HIPS 0.25f      /* legs reach this far below the hips, relative to
                                      hips-to-head, or the T-pose keeps the clip's hip height */

typedef struct pose_buffers {
	versor *rotation; /* local or world, one per file joint */
	vec3 *position;
} pose_buffers;

typedef struct converter {
	const bvh_file *file;
	const bvh_convert_options *options;
	bvh_conversion *info;
	const int *map;                     /* info->mapping.joint */
	int bone_end[EB_JOINT_COUNT];       /* file point ending each mapped joint's bone, or -1 */
	versor T[EB_JOINT_COUNT];           /* O_stage_joint = R · G_file_joint · T */
	versor R, R_inv;
	float scale;
	vec3 t;
	vec3 up_file;                       /* unit axis */
	pose_buffers a, b, local, world, ref_local, ref_world, tpose;
	char *err;
	size_t err_size;
} converter;

__attribute__((format(printf, 2, 3))) static bool fail(converter *c, const char *fmt, ...)
{
	if (c->err != NULL && c->err_size > 0) {
		va_list args;
		va_start(args, fmt);
		vsnprintf(c->err, c->err_size, fmt, args);
		va_end(args);
	}
	return false;
}

void bvh_convert_options_init_default(bvh_convert_options *out_options)
{
	bvh_convert_options *o = out_options;
	memset(o, 0, sizeof(*o));
	o->rate = 90.0;
	o->units = BVH_UNITS_AUTO;
	o->calibration = true;
	eb_config config;
	eb_config_init_default(&config);
	eb_pose_invert(&config.view_to_head, &o->head_to_view);
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		eb_pose_invert(&config.grip_to_wrist[s], &o->wrist_to_grip[s]);
		glm_quatv(o->grip_to_aim[s].orientation, glm_rad(-45.0f), (vec3){1.0f, 0.0f, 0.0f});
		glm_vec3_copy((vec3){0.0f, 0.0f, -0.05f}, o->grip_to_aim[s].position);
	}
}

void bvh_conversion_point(const bvh_conversion *info, const vec3 p_file, vec3 out_p_stage)
{
	vec3 p;
	glm_vec3_scale((float *)p_file, (float)info->scale, p);
	glm_quat_rotatev((float *)info->R_stage_file, p, out_p_stage);
	glm_vec3_add(out_p_stage, (float *)info->t_stage_file, out_p_stage);
}

static void to_stage(const converter *c, const vec3 p_file, vec3 out_p_stage)
{
	vec3 p;
	glm_vec3_scale((float *)p_file, c->scale, p);
	glm_quat_rotatev((float *)c->R, p, out_p_stage);
	glm_vec3_add(out_p_stage, (float *)c->t, out_p_stage);
}

static bool buffers_alloc(pose_buffers *p, int n)
{
	p->rotation = calloc((size_t)n, sizeof(versor));
	p->position = calloc((size_t)n, sizeof(vec3));
	return p->rotation != NULL && p->position != NULL;
}

static void buffers_free(pose_buffers *p)
{
	free(p->rotation);
	free(p->position);
}

static void buffers_copy(const pose_buffers *from, pose_buffers *to, int n)
{
	memcpy(to->rotation, from->rotation, (size_t)n * sizeof(versor));
	memcpy(to->position, from->position, (size_t)n * sizeof(vec3));
}

/* Slerp the short way round. Nearly equal rotations (where cglm's slerp
 * returns `from` once the float dot product rounds to 1) are nlerped. */
static void slerp_shortest(const versor from, const versor to, float u, versor out)
{
	versor target;
	glm_quat_copy((float *)to, target);
	float dot = glm_quat_dot((float *)from, target);
	if (dot < 0.0f) {
		glm_vec4_negate(target);
		dot = -dot;
	}
	if (dot > 0.9995f)
		glm_quat_nlerp((float *)from, target, u, out);
	else
		glm_quat_slerp((float *)from, target, u, out);
	glm_quat_normalize(out);
}

static void blend(const pose_buffers *p, const pose_buffers *q, float u, pose_buffers *out, int n)
{
	for (int i = 0; i < n; i++) {
		slerp_shortest(p->rotation[i], q->rotation[i], u, out->rotation[i]);
		glm_vec3_lerp(p->position[i], q->position[i], u, out->position[i]);
	}
}

static void frame_local(const bvh_file *f, int frame, pose_buffers *out)
{
	const float *values = bvh_frame_values(f, frame);
	for (int i = 0; i < f->joint_count; i++)
		bvh_fk_local(f, i, values, out->rotation[i], out->position[i]);
}

/* Local poses at clip seconds `clip` (from the file's first frame). */
static void sample_clip(converter *c, double clip, pose_buffers *out)
{
	const bvh_file *f = c->file;
	double x = clip / f->frame_time;
	double nearest = floor(x + 0.5);
	if (fabs(x - nearest) < 1e-6) /* on a file frame: no interpolation at all */
		x = nearest;
	int i0 = (int)floor(x);
	double u = x - i0;
	if (i0 < 0) {
		i0 = 0;
		u = 0.0;
	}
	if (i0 >= f->frame_count - 1) {
		i0 = f->frame_count - 1;
		u = 0.0;
	}
	frame_local(f, i0, &c->a);
	if (u <= 1e-9) {
		buffers_copy(&c->a, out, f->joint_count);
		return;
	}
	frame_local(f, i0 + 1, &c->b);
	blend(&c->a, &c->b, (float)u, out, f->joint_count);
}

static void world_from_local(const converter *c, const pose_buffers *local, pose_buffers *world)
{
	bvh_fk_world(c->file, (const versor *)local->rotation, (const vec3 *)local->position,
	             world->rotation, world->position);
}

static void rest_local(const bvh_file *f, pose_buffers *out)
{
	for (int i = 0; i < f->joint_count; i++) {
		glm_quat_identity(out->rotation[i]);
		glm_vec3_copy(f->joints[i].offset, out->position[i]);
	}
}

/* The descendant of `joint` (joint or end site) farthest from it in `world`. */
static int farthest_descendant(const bvh_file *f, int joint, const pose_buffers *world)
{
	int best = -1;
	float best_d = 0.0f;
	for (int i = joint + 1; i < f->joint_count; i++) {
		if (!bvh_is_ancestor(f, joint, i))
			continue;
		float d = glm_vec3_distance2(world->position[i], world->position[joint]);
		if (d > best_d) {
			best_d = d;
			best = i;
		}
	}
	return best;
}

static bool is_torso(int j)
{
	return j >= EB_JOINT_HIPS && j <= EB_JOINT_HEAD;
}

/* The T-pose bone direction of a joint, in the stage. */
static void tpose_direction(int j, vec3 out)
{
	glm_vec3_zero(out);
	if (is_torso(j))
		out[1] = 1.0f;
	else
		out[0] = j < EB_JOINT_RIGHT_CLAVICLE ? -1.0f : 1.0f;
}

/* Which point ends each mapped joint's bone. */
static void find_bone_ends(converter *c)
{
	const int *m = c->map;
	for (int j = 0; j < EB_JOINT_COUNT; j++)
		c->bone_end[j] = -1;
	c->bone_end[EB_JOINT_HIPS] = m[EB_JOINT_SPINE] >= 0 ? m[EB_JOINT_SPINE] : m[EB_JOINT_CHEST];
	c->bone_end[EB_JOINT_SPINE] = m[EB_JOINT_SPINE] >= 0 ? m[EB_JOINT_CHEST] : -1;
	c->bone_end[EB_JOINT_CHEST] = m[EB_JOINT_NECK];
	c->bone_end[EB_JOINT_NECK] = m[EB_JOINT_HEAD];
	c->bone_end[EB_JOINT_HEAD] = farthest_descendant(c->file, m[EB_JOINT_HEAD], &c->ref_world);
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		int clavicle = s == EB_SIDE_LEFT ? EB_JOINT_LEFT_CLAVICLE : EB_JOINT_RIGHT_CLAVICLE;
		for (int r = 0; r < 3; r++)
			c->bone_end[clavicle + r] = m[clavicle + r + 1];
		c->bone_end[clavicle + 3] = farthest_descendant(c->file, m[clavicle + 3], &c->ref_world);
	}
}

/* Unit stage direction of a joint's bone in the reference pose; when the
 * bone has no length, the direction from its parent joint. */
static void reference_direction(const converter *c, int j, vec3 out)
{
	const vec3 *p = (const vec3 *)c->ref_world.position;
	int from = c->map[j], to = c->bone_end[j];
	vec3 d = GLM_VEC3_ZERO_INIT;
	if (to >= 0)
		glm_vec3_sub((float *)p[to], (float *)p[from], d);
	if (glm_vec3_norm(d) < 1e-6f && (j == EB_JOINT_HEAD || j == EB_JOINT_LEFT_HAND ||
	                                 j == EB_JOINT_RIGHT_HAND)) {
		int parent = c->map[j == EB_JOINT_HEAD ? EB_JOINT_NECK : j - 1];
		glm_vec3_sub((float *)p[from], (float *)p[parent], d);
	}
	if (glm_vec3_norm(d) < 1e-6f) {
		tpose_direction(j, out);
		glm_quat_rotatev((float *)c->R_inv, out, d);
	}
	glm_quat_rotatev((float *)c->R, d, out);
	glm_vec3_normalize(out);
}

/* F: the reference pose's rotation of joint j away from the T-pose (stage).
 * An arm bone's is the chest's, then the shortest swing (in the chest's
 * frame) from the T-pose direction onto the bone, so that the arm's twist
 * does not depend on how the file's rest pose holds the arm. */
static void reference_from_tpose(const converter *c, int j, const versor chest, versor out)
{
	vec3 u, t;
	reference_direction(c, j, u);
	tpose_direction(j, t);
	if (!is_torso(j)) {
		versor chest_inv, swing;
		vec3 u_chest;
		glm_quat_conjugate((float *)chest, chest_inv);
		glm_quat_rotatev(chest_inv, u, u_chest);
		glm_quat_from_vecs(t, u_chest, swing);
		glm_quat_mul((float *)chest, swing, out);
		glm_quat_normalize(out);
		return;
	}
	const vec3 *p = (const vec3 *)c->ref_world.position;
	vec3 right_file, right;
	glm_vec3_sub((float *)p[c->map[EB_JOINT_RIGHT_UPPER_ARM]],
	             (float *)p[c->map[EB_JOINT_LEFT_UPPER_ARM]], right_file);
	glm_quat_rotatev((float *)c->R, right_file, right);
	glm_vec3_muladds(u, -(glm_vec3_dot(right, u)), right);
	if (glm_vec3_norm(right) < 1e-6f) {
		glm_quat_from_vecs(t, u, out);
		return;
	}
	glm_vec3_normalize(right);
	mat3 m;
	glm_vec3_copy(right, m[0]);
	glm_vec3_copy(u, m[1]);
	glm_vec3_cross(right, u, m[2]);
	glm_mat3_quat(m, out);
	glm_quat_normalize(out);
}

/* The file's up axis (hips to head over the clip) and the lowest point. */
static bool find_up(converter *c, int first, int last, float *out_lowest)
{
	const bvh_file *f = c->file;
	vec3 sum = GLM_VEC3_ZERO_INIT;
	for (int i = first; i <= last; i++) {
		frame_local(f, i, &c->local);
		world_from_local(c, &c->local, &c->world);
		vec3 d;
		glm_vec3_sub(c->world.position[c->map[EB_JOINT_HEAD]], c->world.position[c->map[EB_JOINT_HIPS]], d);
		glm_vec3_add(sum, d, sum);
	}
	int axis = 0;
	for (int a = 1; a < 3; a++)
		if (fabsf(sum[a]) > fabsf(sum[axis]))
			axis = a;
	if (!(fabsf(sum[axis]) > 0.0f))
		return fail(c, "the head never leaves the hips: cannot tell which way is up");
	glm_vec3_zero(c->up_file);
	c->up_file[axis] = sum[axis] > 0.0f ? 1.0f : -1.0f;
	c->info->up_axis = axis;
	c->info->up_sign = sum[axis] > 0.0f ? 1 : -1;
	float lowest = INFINITY;
	for (int i = first; i <= last; i++) {
		frame_local(f, i, &c->local);
		world_from_local(c, &c->local, &c->world);
		for (int j = 0; j < f->joint_count; j++)
			lowest = fminf(lowest, glm_vec3_dot(c->world.position[j], c->up_file));
	}
	*out_lowest = lowest;
	return true;
}

/* R: the file's right-minus-left shoulder line at the clip start to +X, up to +Y. */
static bool find_facing(converter *c)
{
	sample_clip(c, c->info->clip_start, &c->local);
	world_from_local(c, &c->local, &c->world);
	vec3 right;
	glm_vec3_sub(c->world.position[c->map[EB_JOINT_RIGHT_UPPER_ARM]],
	             c->world.position[c->map[EB_JOINT_LEFT_UPPER_ARM]], right);
	glm_vec3_muladds(c->up_file, -(glm_vec3_dot(right, c->up_file)), right);
	if (glm_vec3_norm(right) < 1e-6f)
		return fail(c, "the shoulders are not apart across the body in the first frame");
	glm_vec3_normalize(right);
	mat3 m; /* rows: right, up, back */
	vec3 back;
	glm_vec3_cross(right, c->up_file, back);
	for (int i = 0; i < 3; i++) {
		m[i][0] = right[i];
		m[i][1] = c->up_file[i];
		m[i][2] = back[i];
	}
	glm_mat3_quat(m, c->R);
	glm_quat_normalize(c->R);
	glm_quat_conjugate(c->R, c->R_inv);
	return true;
}

/* The rest pose if it stands upright with the shoulders apart, else the clip's first frame. */
static void choose_reference(converter *c)
{
	const bvh_file *f = c->file;
	rest_local(f, &c->ref_local);
	world_from_local(c, &c->ref_local, &c->ref_world);
	const vec3 *p = (const vec3 *)c->ref_world.position;
	vec3 torso, shoulders;
	glm_vec3_sub((float *)p[c->map[EB_JOINT_HEAD]], (float *)p[c->map[EB_JOINT_HIPS]], torso);
	glm_vec3_sub((float *)p[c->map[EB_JOINT_RIGHT_UPPER_ARM]],
	             (float *)p[c->map[EB_JOINT_LEFT_UPPER_ARM]], shoulders);
	float height = glm_vec3_dot(torso, c->up_file);
	float length = glm_vec3_norm(torso);
	glm_vec3_muladds(c->up_file, -(glm_vec3_dot(shoulders, c->up_file)), shoulders);
	c->info->reference_is_rest = length > 0.0f && height > TORSO_UPRIGHT_COS * length &&
	                             glm_vec3_norm(shoulders) > SHOULDERS_APART * length;
	if (!c->info->reference_is_rest) {
		sample_clip(c, c->info->clip_start, &c->ref_local);
		world_from_local(c, &c->ref_local, &c->ref_world);
	}
}

/* T per mapped joint, and the T-pose as local poses (not yet placed). */
static void build_tpose(converter *c)
{
	const bvh_file *f = c->file;
	int owner[f->joint_count > 0 ? f->joint_count : 1];
	for (int i = 0; i < f->joint_count; i++)
		owner[i] = -1;
	versor F[EB_JOINT_COUNT];
	for (int j = EB_JOINT_HIPS; j < EB_JOINT_COUNT; j++) {
		if (c->map[j] < 0)
			continue;
		owner[c->map[j]] = j;
		reference_from_tpose(c, j, F[EB_JOINT_CHEST], F[j]);
		versor g_inv, tmp;
		glm_quat_conjugate(c->ref_world.rotation[c->map[j]], g_inv);
		glm_quat_mul(g_inv, c->R_inv, tmp);
		glm_quat_mul(tmp, F[j], c->T[j]);
		glm_quat_normalize(c->T[j]);
	}
	/* world rotations of the T-pose, kept in tpose.rotation first */
	for (int i = 0; i < f->joint_count; i++) {
		int parent = f->joints[i].parent;
		int j = owner[i];
		versor g;
		if (j >= 0) {
			versor f_inv, tmp;
			glm_quat_conjugate(F[j], f_inv);
			glm_quat_mul(c->R_inv, f_inv, tmp);
			glm_quat_mul(tmp, c->R, tmp);
			glm_quat_mul(tmp, c->ref_world.rotation[i], g);
		} else if (parent >= 0) {
			glm_quat_mul(c->tpose.rotation[parent], c->ref_local.rotation[i], g);
		} else {
			glm_quat_copy(c->ref_local.rotation[i], g);
		}
		glm_quat_normalize(g);
		glm_quat_copy(g, c->tpose.rotation[i]);
	}
	/* to local rotations, children first so parents' world rotations stay intact */
	for (int i = f->joint_count - 1; i >= 0; i--) {
		int parent = f->joints[i].parent;
		if (parent >= 0) {
			versor p_inv;
			glm_quat_conjugate(c->tpose.rotation[parent], p_inv);
			glm_quat_mul(p_inv, c->tpose.rotation[i], c->tpose.rotation[i]);
			glm_quat_normalize(c->tpose.rotation[i]);
		}
		glm_vec3_copy(c->ref_local.position[i], c->tpose.position[i]);
	}
}

/* Extent of the T-pose in file units: fingertip span, and height along up. */
static void measure_tpose(converter *c, float *out_span, float *out_height)
{
	const bvh_file *f = c->file;
	world_from_local(c, &c->tpose, &c->world);
	int tips[EB_SIDE_COUNT];
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		int hand = s == EB_SIDE_LEFT ? EB_JOINT_LEFT_HAND : EB_JOINT_RIGHT_HAND;
		tips[s] = c->bone_end[hand] >= 0 ? c->bone_end[hand] : c->map[hand];
	}
	*out_span = glm_vec3_distance(c->world.position[tips[0]], c->world.position[tips[1]]);
	float low = INFINITY, high = -INFINITY;
	for (int i = 0; i < f->joint_count; i++) {
		float h = glm_vec3_dot(c->world.position[i], c->up_file);
		low = fminf(low, h);
		high = fmaxf(high, h);
	}
	*out_height = high - low;
}

/* Puts the T-pose's hips above the stage origin, feet on the floor. */
static void place_tpose(converter *c)
{
	const bvh_file *f = c->file;
	world_from_local(c, &c->tpose, &c->world);
	vec3 hips, head;
	to_stage(c, c->world.position[c->map[EB_JOINT_HIPS]], hips);
	to_stage(c, c->world.position[c->map[EB_JOINT_HEAD]], head);
	float lowest = INFINITY;
	for (int i = 0; i < f->joint_count; i++) {
		vec3 p;
		to_stage(c, c->world.position[i], p);
		lowest = fminf(lowest, p[1]);
	}
	float target_height = hips[1] - lowest;
	if (target_height < LEGS_BELOW_HIPS * (head[1] - hips[1])) {
		sample_clip(c, c->info->clip_start, &c->local);
		world_from_local(c, &c->local, &c->world);
		vec3 first;
		to_stage(c, c->world.position[c->map[EB_JOINT_HIPS]], first);
		target_height = first[1];
	}
	vec3 delta_stage = {-hips[0], target_height - hips[1], -hips[2]}, delta;
	glm_quat_rotatev(c->R_inv, delta_stage, delta);
	glm_vec3_scale(delta, 1.0f / c->scale, delta);
	for (int i = 0; i < f->joint_count; i++)
		if (f->joints[i].parent < 0)
			glm_vec3_add(c->tpose.position[i], delta, c->tpose.position[i]);
}

/* The float nearest to v rounded to `decimals`, so that it prints short. */
static float round_to(float v, double per_unit)
{
	return (float)(round((double)v * per_unit) / per_unit);
}

static void round_pose(eb_pose *p, int decimals)
{
	if (decimals <= 0)
		return;
	double per_unit = pow(10.0, decimals);
	for (int i = 0; i < 3; i++)
		p->position[i] = round_to(p->position[i], per_unit);
	for (int i = 0; i < 4; i++)
		p->orientation[i] = round_to(p->orientation[i], per_unit);
}

/* One trace frame from world poses of the file's joints. */
static void make_frame(const converter *c, const pose_buffers *world, double time, bool press,
                       ebt_frame *out)
{
	const bvh_convert_options *o = c->options;
	ebt_frame_init(out);
	out->time = time;
	for (int j = EB_JOINT_HIPS; j < EB_JOINT_COUNT; j++) {
		int i = c->map[j];
		if (i < 0)
			continue;
		to_stage(c, world->position[i], out->truth[j].position);
		glm_quat_mul((float *)c->R, world->rotation[i], out->truth[j].orientation);
		glm_quat_mul(out->truth[j].orientation, (float *)c->T[j], out->truth[j].orientation);
		glm_quat_normalize(out->truth[j].orientation);
		out->truth_mask |= 1u << j;
	}
	const eb_pose *hips = &out->truth[EB_JOINT_HIPS];
	vec3 right;
	glm_quat_rotatev((float *)hips->orientation, (vec3){1.0f, 0.0f, 0.0f}, right);
	eb_quat_yaw(atan2f(-right[2], right[0]), out->truth[EB_JOINT_ROOT].orientation);
	glm_vec3_copy((vec3){hips->position[0], 0.0f, hips->position[2]},
	              out->truth[EB_JOINT_ROOT].position);
	out->truth_mask |= 1u << EB_JOINT_ROOT;

	eb_pose_compose(&out->truth[EB_JOINT_HEAD], &o->head_to_view, &out->head.pose);
	out->head.valid = true;
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		const eb_pose *wrist =
			&out->truth[s == EB_SIDE_LEFT ? EB_JOINT_LEFT_HAND : EB_JOINT_RIGHT_HAND];
		ebt_hand *hand = &out->hands[s];
		eb_pose_compose(wrist, &o->wrist_to_grip[s], &hand->grip.pose);
		eb_pose_compose(&hand->grip.pose, &o->grip_to_aim[s], &hand->aim.pose);
		hand->grip.valid = hand->aim.valid = true;
	}
	out->hands[EB_SIDE_RIGHT].buttons.primary = press;

	round_pose(&out->head.pose, o->decimals);
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		round_pose(&out->hands[s].grip.pose, o->decimals);
		round_pose(&out->hands[s].aim.pose, o->decimals);
	}
	for (int j = 0; j < EB_JOINT_COUNT; j++)
		if (out->truth_mask & (1u << j))
			round_pose(&out->truth[j], o->decimals);
}

static bool pressed_at(double t)
{
	return (t >= BVH_CALIBRATION_PRESS_START &&
	        t < BVH_CALIBRATION_PRESS_START + BVH_CALIBRATION_PRESS_SECONDS) ||
	       (t >= BVH_CALIBRATION_PRESS_ADVANCE &&
	        t < BVH_CALIBRATION_PRESS_ADVANCE + BVH_CALIBRATION_PRESS_SECONDS);
}

static bool write_frames(converter *c, ebt_trace *trace)
{
	const bvh_convert_options *o = c->options;
	bvh_conversion *info = c->info;
	int n = c->file->joint_count;
	long first_motion = 0;
	if (o->calibration)
		first_motion = (long)ceil((BVH_CALIBRATION_HOLD_END + BVH_CALIBRATION_BLEND_SECONDS) *
		                          o->rate - 1e-6);
	info->motion_start = (double)first_motion / o->rate;
	long last = first_motion + (long)floor(info->clip_duration * o->rate + 1e-6);
	pose_buffers start = {0};
	bool ok = buffers_alloc(&start, n);
	if (ok)
		sample_clip(c, info->clip_start, &start);
	ebt_frame *frame = malloc(sizeof(*frame));
	ok = ok && frame != NULL;
	for (long k = 0; ok && k <= last; k++) {
		double t = (double)k / o->rate;
		if (k >= first_motion) {
			sample_clip(c, info->clip_start + (double)(k - first_motion) / o->rate, &c->local);
		} else if (t < BVH_CALIBRATION_HOLD_END) {
			buffers_copy(&c->tpose, &c->local, n);
		} else {
			double u = (t - BVH_CALIBRATION_HOLD_END) / (info->motion_start - BVH_CALIBRATION_HOLD_END);
			u = glm_clamp(u, 0.0, 1.0);
			blend(&c->tpose, &start, (float)(u * u * (3.0 - 2.0 * u)), &c->local, n);
		}
		world_from_local(c, &c->local, &c->world);
		make_frame(c, &c->world, t, o->calibration && pressed_at(t), frame);
		ok = ebt_trace_append(trace, frame, c->err, c->err_size);
	}
	free(frame);
	buffers_free(&start);
	return ok;
}

static void segment_lengths(converter *c)
{
	world_from_local(c, &c->tpose, &c->world);
	for (int j = 0; j < EB_JOINT_COUNT; j++) {
		c->info->segment_length[j] = 0.0;
		if (c->map[j] >= 0 && c->bone_end[j] >= 0)
			c->info->segment_length[j] =
				c->scale * glm_vec3_distance(c->world.position[c->map[j]],
				                             c->world.position[c->bone_end[j]]);
	}
}

static bool convert(converter *c, ebt_trace *trace)
{
	const bvh_file *f = c->file;
	const bvh_convert_options *o = c->options;
	bvh_conversion *info = c->info;
	double length = (f->frame_count - 1) * f->frame_time;
	if (!(o->rate > 0.0 && o->rate <= 10000.0))
		return fail(c, "the output rate must be 0 to 10000 frames per second, not %g", o->rate);
	if (!(o->start >= 0.0) || o->start > length + 1e-9)
		return fail(c, "the clip is %g s long: the start is past its end", length);
	if (!(o->duration >= 0.0))
		return fail(c, "the duration must be zero or more seconds, not %g", o->duration);
	info->clip_start = o->start;
	info->clip_duration = length - o->start;
	if (o->duration > 0.0 && o->duration < info->clip_duration)
		info->clip_duration = o->duration;
	int first = (int)floor(info->clip_start / f->frame_time + 1e-6);
	int last = (int)ceil((info->clip_start + info->clip_duration) / f->frame_time - 1e-6);
	if (last > f->frame_count - 1)
		last = f->frame_count - 1;

	float lowest = 0.0f;
	if (!find_up(c, first, last, &lowest) || !find_facing(c))
		return false;
	choose_reference(c);
	find_bone_ends(c);
	build_tpose(c);

	float span, height;
	measure_tpose(c, &span, &height);
	info->units = o->units;
	if (o->scale > 0.0) {
		info->units = BVH_UNITS_AUTO;
		info->scale = o->scale;
	} else {
		if (o->units == BVH_UNITS_AUTO &&
		    !bvh_units_detect(fmax(span, height), &info->units, c->err, c->err_size))
			return false;
		info->scale = bvh_units_metres(info->units);
	}
	c->scale = (float)info->scale;
	info->arm_span = span * info->scale;
	info->height = height * info->scale;

	/* the stage: hips of the first frame above the origin, the floor at the lowest point */
	sample_clip(c, info->clip_start, &c->local);
	world_from_local(c, &c->local, &c->world);
	glm_vec3_zero(c->t);
	vec3 hips;
	to_stage(c, c->world.position[c->map[EB_JOINT_HIPS]], hips);
	c->t[0] = -hips[0];
	c->t[1] = -lowest * c->scale;
	c->t[2] = -hips[2];
	glm_quat_copy(c->R, info->R_stage_file);
	glm_vec3_copy(c->t, info->t_stage_file);

	place_tpose(c);
	segment_lengths(c);
	return write_frames(c, trace);
}

bool bvh_to_trace(const bvh_file *file, const bvh_mapping *mapping,
                  const bvh_convert_options *options, ebt_trace *out_trace,
                  bvh_conversion *out_info, char *err, size_t err_size)
{
	bvh_conversion local_info;
	bvh_conversion *info = out_info != NULL ? out_info : &local_info;
	memset(info, 0, sizeof(*info));
	memset(out_trace, 0, sizeof(*out_trace));
	if (mapping != NULL)
		info->mapping = *mapping;
	else if (!bvh_naming_detect(file, &info->mapping, err, err_size))
		return false;

	converter c = {.file = file, .options = options, .info = info, .map = info->mapping.joint,
	               .err = err, .err_size = err_size};
	int n = file->joint_count;
	bool ok = buffers_alloc(&c.a, n) && buffers_alloc(&c.b, n) && buffers_alloc(&c.local, n) &&
	          buffers_alloc(&c.world, n) && buffers_alloc(&c.ref_local, n) &&
	          buffers_alloc(&c.ref_world, n) && buffers_alloc(&c.tpose, n);
	if (!ok)
		fail(&c, "out of memory for %d joints", n);
	if (ok && !ebt_trace_init(out_trace, options->rate,
	                          options->source != NULL ? options->source : "BVH motion capture",
	                          options->licence != NULL ? options->licence : "unknown",
	                          options->description))
		ok = fail(&c, "out of memory");
	ok = ok && convert(&c, out_trace);
	if (!ok)
		ebt_trace_fini(out_trace);
	pose_buffers *all[] = {&c.a, &c.b, &c.local, &c.world, &c.ref_local, &c.ref_world, &c.tpose};
	for (size_t i = 0; i < sizeof(all) / sizeof(all[0]); i++)
		buffers_free(all[i]);
	return ok;
}

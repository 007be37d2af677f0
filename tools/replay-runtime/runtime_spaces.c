/* Reference and action spaces and where they are. LOCAL is STAGE moved to
 * eye height and turned: P_stage_local = ebr_stage_local (docs/replay-runtime
 * section of docs/trace-format.md). */
#include "runtime.h"

#include <math.h>
#include <string.h>

#include <cglm/quat.h>
#include <cglm/vec3.h>

/* 0.2 m right, 1.6 m up, 0.3 m forward (-Z), turned 30 degrees left (about +Y). */
const XrPosef ebr_stage_local = {
	{0.0f, 0.25881904510252074f, 0.0f, 0.9659258262890683f},
	{0.2f, 1.6f, -0.3f},
};

static const XrPosef identity = {{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};

static ebr_space *space_get(XrSpace handle)
{
	return ebr_handle_get(EBR_HANDLE(handle), EBR_TYPE_SPACE);
}

static bool hand_pose(const ebr_session *session, int hand, ebr_source source, XrTime time,
                      XrPosef *out_pose)
{
	ebt_frame f;
	ebr_session_sample(session, time, &f);
	const ebt_tracked_pose *p =
		source == EBR_SOURCE_AIM_POSE ? &f.hands[hand].aim : &f.hands[hand].grip;
	if (!p->valid)
		return false;
	*out_pose = ebr_pose_from_eb(&p->pose);
	return true;
}

bool ebr_space_pose(const ebr_space *space, XrTime time, XrPosef *out_pose)
{
	XrPosef origin;
	if (space->kind == EBR_SPACE_REFERENCE) {
		switch (space->reference) {
		case XR_REFERENCE_SPACE_TYPE_VIEW: {
			ebt_frame f;
			ebr_session_sample(space->session, time, &f);
			if (!f.head.valid)
				return false;
			origin = ebr_pose_from_eb(&f.head.pose);
			break;
		}
		case XR_REFERENCE_SPACE_TYPE_LOCAL:
			origin = ebr_stage_local;
			break;
		default:
			origin = identity;
			break;
		}
	} else {
		const ebr_action *a = space->action;
		if (!a->base.alive)
			return false;
		const ebr_action_state *st = &a->states[space->subaction_index];
		if (!st->active ||
		    !hand_pose(space->session, st->pose_hand, st->pose_source, time, &origin))
			return false;
	}
	ebr_pose_compose(&origin, &space->offset, out_pose);
	return true;
}

/* P_base_space, if both are locatable. */
static bool relative_pose(const ebr_space *space, const ebr_space *base, XrTime time,
                          XrPosef *out_pose)
{
	XrPosef stage_space, stage_base, base_stage;
	if (!ebr_space_pose(space, time, &stage_space) || !ebr_space_pose(base, time, &stage_base))
		return false;
	ebr_pose_invert(&stage_base, &base_stage);
	ebr_pose_compose(&base_stage, &stage_space, out_pose);
	return true;
}

#define ALL_LOCATION_FLAGS                                                                 \
	(XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |   \
	 XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT)

/* Backward difference over 1 ms: the trace is piecewise linear between frames. */
static void velocity(const ebr_space *space, const ebr_space *base, XrTime time,
                     const XrPosef *now, XrSpaceVelocity *out_velocity)
{
	const XrTime dt = 1000000;
	XrPosef before;
	out_velocity->velocityFlags = 0;
	if (time <= dt || !relative_pose(space, base, time - dt, &before))
		return;
	float seconds = (float)dt * 1e-9f;
	out_velocity->linearVelocity.x = (now->position.x - before.position.x) / seconds;
	out_velocity->linearVelocity.y = (now->position.y - before.position.y) / seconds;
	out_velocity->linearVelocity.z = (now->position.z - before.position.z) / seconds;
	versor q0 = {before.orientation.x, before.orientation.y, before.orientation.z,
	             before.orientation.w};
	versor q1 = {now->orientation.x, now->orientation.y, now->orientation.z,
	             now->orientation.w};
	versor q0i, delta;
	glm_quat_inv(q0, q0i);
	glm_quat_mul(q1, q0i, delta);
	if (delta[3] < 0.0f)
		glm_vec4_negate(delta);
	vec3 axis = {0.0f, 0.0f, 0.0f};
	float angle = 0.0f;
	float s = glm_vec3_norm(delta);
	if (s > 1e-9f) {
		angle = 2.0f * atan2f(s, delta[3]);
		glm_vec3_scale(delta, 1.0f / s, axis);
	}
	out_velocity->angularVelocity.x = axis[0] * angle / seconds;
	out_velocity->angularVelocity.y = axis[1] * angle / seconds;
	out_velocity->angularVelocity.z = axis[2] * angle / seconds;
	out_velocity->velocityFlags =
		XR_SPACE_VELOCITY_LINEAR_VALID_BIT | XR_SPACE_VELOCITY_ANGULAR_VALID_BIT;
}

static XrResult locate_space(XrSpace space, XrSpace baseSpace, XrTime time,
                             XrSpaceLocation *location)
{
	ebr_space *s = space_get(space);
	ebr_space *b = space_get(baseSpace);
	if (s == NULL || b == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(location, XR_TYPE_SPACE_LOCATION);
	if (s->session != b->session)
		return XR_ERROR_VALIDATION_FAILURE;
	if (time <= 0)
		return XR_ERROR_TIME_INVALID;
	XrSpaceVelocity *v = NULL;
	for (XrBaseOutStructure *n = location->next; n != NULL; n = n->next)
		if (n->type == XR_TYPE_SPACE_VELOCITY)
			v = (XrSpaceVelocity *)n;
	XrPosef pose;
	if (relative_pose(s, b, time, &pose)) {
		location->pose = pose;
		location->locationFlags = ALL_LOCATION_FLAGS;
		if (v != NULL)
			velocity(s, b, time, &pose, v);
	} else {
		location->pose = identity;
		location->locationFlags = 0;
		if (v != NULL)
			v->velocityFlags = 0;
	}
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrLocateSpace(XrSpace space, XrSpace baseSpace, XrTime time,
                                             XrSpaceLocation *location)
{
	EBR_LOCKED(locate_space(space, baseSpace, time, location));
}

static XrResult locate_views(XrSession session, const XrViewLocateInfo *info,
                             XrViewState *state, uint32_t capacity, uint32_t *out_count,
                             XrView *views)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_VIEW_LOCATE_INFO);
	EBR_CHECK_TYPE(state, XR_TYPE_VIEW_STATE);
	ebr_space *base = space_get(info->space);
	if (base == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (base->session != s)
		return XR_ERROR_VALIDATION_FAILURE;
	if (info->viewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
		return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
	if (info->displayTime <= 0)
		return XR_ERROR_TIME_INVALID;
	bool fill;
	XrResult r = ebr_two_call(capacity, out_count, views, 2, &fill);
	if (!fill)
		return r;
	for (int i = 0; i < 2; i++)
		if (views[i].type != XR_TYPE_VIEW)
			return XR_ERROR_VALIDATION_FAILURE;
	ebr_space view_space = {.session = s, .kind = EBR_SPACE_REFERENCE,
	                        .reference = XR_REFERENCE_SPACE_TYPE_VIEW, .offset = identity};
	XrPosef base_view;
	bool located = relative_pose(&view_space, base, info->displayTime, &base_view);
	state->viewStateFlags = located ? ALL_LOCATION_FLAGS : 0;
	for (int i = 0; i < 2; i++) {
		XrPosef view_eye = identity;
		view_eye.position.x = (i == 0 ? -0.5f : 0.5f) * EBR_IPD;
		if (located)
			ebr_pose_compose(&base_view, &view_eye, &views[i].pose);
		else
			views[i].pose = identity;
		views[i].fov.angleLeft = -0.785398f;
		views[i].fov.angleRight = 0.785398f;
		views[i].fov.angleUp = 0.785398f;
		views[i].fov.angleDown = -0.785398f;
	}
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrLocateViews(XrSession session,
                                             const XrViewLocateInfo *viewLocateInfo,
                                             XrViewState *viewState, uint32_t viewCapacityInput,
                                             uint32_t *viewCountOutput, XrView *views)
{
	EBR_LOCKED(locate_views(session, viewLocateInfo, viewState, viewCapacityInput,
	                        viewCountOutput, views));
}

static bool reference_supported(XrReferenceSpaceType type)
{
	return type == XR_REFERENCE_SPACE_TYPE_VIEW || type == XR_REFERENCE_SPACE_TYPE_LOCAL ||
	       type == XR_REFERENCE_SPACE_TYPE_STAGE;
}

static XrResult enumerate_reference_spaces(XrSession session, uint32_t capacity,
                                           uint32_t *out_count, XrReferenceSpaceType *spaces)
{
	if (ebr_session_get(session) == NULL)
		return XR_ERROR_HANDLE_INVALID;
	bool fill;
	XrResult r = ebr_two_call(capacity, out_count, spaces, 3, &fill);
	if (fill) {
		spaces[0] = XR_REFERENCE_SPACE_TYPE_VIEW;
		spaces[1] = XR_REFERENCE_SPACE_TYPE_LOCAL;
		spaces[2] = XR_REFERENCE_SPACE_TYPE_STAGE;
	}
	return r;
}

static XrResult XRAPI_CALL ebr_xrEnumerateReferenceSpaces(XrSession session,
                                                          uint32_t spaceCapacityInput,
                                                          uint32_t *spaceCountOutput,
                                                          XrReferenceSpaceType *spaces)
{
	EBR_LOCKED(enumerate_reference_spaces(session, spaceCapacityInput, spaceCountOutput,
	                                      spaces));
}

static XrResult create_reference_space(XrSession session, const XrReferenceSpaceCreateInfo *info,
                                       XrSpace *out_space)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_REFERENCE_SPACE_CREATE_INFO);
	if (out_space == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	XrReferenceSpaceType t = info->referenceSpaceType;
	bool known = (t >= XR_REFERENCE_SPACE_TYPE_VIEW && t <= XR_REFERENCE_SPACE_TYPE_STAGE) ||
	             t == 1000038000 /* UNBOUNDED_MSFT */ || t == 1000121000 /* COMBINED_EYE_VARJO */;
	if (!known)
		return XR_ERROR_VALIDATION_FAILURE;
	if (!reference_supported(t))
		return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
	if (!ebr_pose_is_valid(&info->poseInReferenceSpace))
		return XR_ERROR_POSE_INVALID;
	ebr_space *sp = ebr_object_create(s->instance, EBR_TYPE_SPACE, sizeof(*sp));
	if (sp == NULL)
		return XR_ERROR_OUT_OF_MEMORY;
	sp->session = s;
	sp->kind = EBR_SPACE_REFERENCE;
	sp->reference = t;
	sp->offset = info->poseInReferenceSpace;
	*out_space = (XrSpace)(uintptr_t)sp->base.handle;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrCreateReferenceSpace(XrSession session,
                                                      const XrReferenceSpaceCreateInfo *createInfo,
                                                      XrSpace *space)
{
	EBR_LOCKED(create_reference_space(session, createInfo, space));
}

static XrResult get_bounds(XrSession session, XrReferenceSpaceType type, XrExtent2Df *bounds)
{
	if (ebr_session_get(session) == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (bounds == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	if (!reference_supported(type))
		return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
	if (type != XR_REFERENCE_SPACE_TYPE_STAGE) {
		bounds->width = bounds->height = 0.0f;
		return XR_SPACE_BOUNDS_UNAVAILABLE;
	}
	bounds->width = 4.0f;
	bounds->height = 4.0f;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrGetReferenceSpaceBoundsRect(XrSession session,
                                                             XrReferenceSpaceType referenceSpaceType,
                                                             XrExtent2Df *bounds)
{
	EBR_LOCKED(get_bounds(session, referenceSpaceType, bounds));
}

static XrResult create_action_space(XrSession session, const XrActionSpaceCreateInfo *info,
                                    XrSpace *out_space)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_ACTION_SPACE_CREATE_INFO);
	if (out_space == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	ebr_action *a = ebr_handle_get(EBR_HANDLE(info->action), EBR_TYPE_ACTION);
	if (a == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (a->set->instance != s->instance)
		return XR_ERROR_VALIDATION_FAILURE;
	if (a->type != XR_ACTION_TYPE_POSE_INPUT)
		return XR_ERROR_ACTION_TYPE_MISMATCH;
	int index;
	XrResult r = ebr_action_subaction(s->instance, a, info->subactionPath, &index);
	if (r != XR_SUCCESS)
		return r;
	if (!ebr_pose_is_valid(&info->poseInActionSpace))
		return XR_ERROR_POSE_INVALID;
	ebr_space *sp = ebr_object_create(s->instance, EBR_TYPE_SPACE, sizeof(*sp));
	if (sp == NULL)
		return XR_ERROR_OUT_OF_MEMORY;
	sp->session = s;
	sp->kind = EBR_SPACE_ACTION;
	sp->action = a;
	sp->subaction_index = (uint32_t)index;
	sp->offset = info->poseInActionSpace;
	*out_space = (XrSpace)(uintptr_t)sp->base.handle;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrCreateActionSpace(XrSession session,
                                                   const XrActionSpaceCreateInfo *createInfo,
                                                   XrSpace *space)
{
	EBR_LOCKED(create_action_space(session, createInfo, space));
}

static XrResult destroy_space(XrSpace space)
{
	ebr_space *s = space_get(space);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	ebr_object_kill(&s->base);
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrDestroySpace(XrSpace space)
{
	EBR_LOCKED(destroy_space(space));
}

const ebr_proc ebr_space_procs[] = {
	EBR_PROC(xrEnumerateReferenceSpaces),
	EBR_PROC(xrCreateReferenceSpace),
	EBR_PROC(xrGetReferenceSpaceBoundsRect),
	EBR_PROC(xrCreateActionSpace),
	EBR_PROC(xrLocateSpace),
	EBR_PROC(xrDestroySpace),
	EBR_PROC(xrLocateViews),
	EBR_PROC_END,
};

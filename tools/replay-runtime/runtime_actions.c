/* The input system: action sets, actions, suggested bindings, attachment,
 * xrSyncActions (active sets, subaction filters, priorities) and action
 * states read from the trace at the display time of the latest xrWaitFrame. */
#include "runtime.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- names */

static XrResult check_name(const char *name, size_t size)
{
	if (memchr(name, '\0', size) == NULL || name[0] == '\0')
		return XR_ERROR_NAME_INVALID;
	for (const char *c = name; *c != '\0'; c++) {
		bool ok = (*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-' ||
		          *c == '_' || *c == '.';
		if (!ok)
			return XR_ERROR_PATH_FORMAT_INVALID;
	}
	return XR_SUCCESS;
}

static XrResult check_localized(const char *name, size_t size)
{
	if (memchr(name, '\0', size) == NULL || name[0] == '\0')
		return XR_ERROR_LOCALIZED_NAME_INVALID;
	return XR_SUCCESS;
}

static bool is_top_level_path(const ebr_instance *inst, XrPath path)
{
	const char *s = ebr_path_string(&inst->paths, path);
	if (s == NULL)
		return false;
	static const char *const tops[] = {"/user/hand/left", "/user/hand/right", "/user/head",
	                                   "/user/gamepad", "/user/treadmill"};
	for (size_t i = 0; i < sizeof(tops) / sizeof(tops[0]); i++)
		if (strcmp(s, tops[i]) == 0)
			return true;
	return false;
}

static XrPath hand_path(const ebr_instance *inst, int hand)
{
	return hand == 0 ? inst->path_left : inst->path_right;
}

int ebr_action_subaction_index(const ebr_action *action, XrPath path)
{
	if (path == XR_NULL_PATH)
		return 0;
	for (uint32_t i = 0; i < action->subaction_count; i++)
		if (action->subaction_paths[i] == path)
			return (int)i + 1;
	return -1;
}

XrResult ebr_action_subaction(const ebr_instance *instance, const ebr_action *action, XrPath path,
                              int *out_index)
{
	if (path != XR_NULL_PATH && ebr_path_string(&instance->paths, path) == NULL)
		return XR_ERROR_PATH_INVALID;
	*out_index = ebr_action_subaction_index(action, path);
	return *out_index < 0 ? XR_ERROR_PATH_UNSUPPORTED : XR_SUCCESS;
}

static bool set_attached_to(const ebr_session *s, const ebr_action_set *set)
{
	for (uint32_t i = 0; i < s->attached_count; i++)
		if (s->attached_sets[i] == set)
			return true;
	return false;
}

/* ---- action sets */

static XrResult create_action_set(XrInstance instance, const XrActionSetCreateInfo *info,
                                  XrActionSet *out_set)
{
	ebr_instance *inst = ebr_handle_get(EBR_HANDLE(instance), EBR_TYPE_INSTANCE);
	if (inst == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_ACTION_SET_CREATE_INFO);
	if (out_set == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	XrResult r = check_name(info->actionSetName, sizeof(info->actionSetName));
	if (r == XR_SUCCESS)
		r = check_localized(info->localizedActionSetName, sizeof(info->localizedActionSetName));
	if (r != XR_SUCCESS)
		return r;
	for (ebr_action_set *s = inst->action_sets; s != NULL; s = s->next) {
		if (!s->base.alive)
			continue;
		if (strcmp(s->name, info->actionSetName) == 0)
			return XR_ERROR_NAME_DUPLICATED;
		if (strcmp(s->localized, info->localizedActionSetName) == 0)
			return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
	}
	ebr_action_set *set = ebr_object_create(inst, EBR_TYPE_ACTION_SET, sizeof(*set));
	if (set == NULL)
		return XR_ERROR_OUT_OF_MEMORY;
	set->instance = inst;
	snprintf(set->name, sizeof(set->name), "%s", info->actionSetName);
	snprintf(set->localized, sizeof(set->localized), "%s", info->localizedActionSetName);
	set->priority = info->priority;
	set->next = inst->action_sets;
	inst->action_sets = set;
	*out_set = (XrActionSet)(uintptr_t)set->base.handle;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrCreateActionSet(XrInstance instance,
                                                 const XrActionSetCreateInfo *createInfo,
                                                 XrActionSet *actionSet)
{
	EBR_LOCKED(create_action_set(instance, createInfo, actionSet));
}

static XrResult destroy_action_set(XrActionSet actionSet)
{
	ebr_action_set *set = ebr_handle_get(EBR_HANDLE(actionSet), EBR_TYPE_ACTION_SET);
	if (set == NULL)
		return XR_ERROR_HANDLE_INVALID;
	for (ebr_action *a = set->actions; a != NULL; a = a->next)
		ebr_object_kill(&a->base);
	ebr_object_kill(&set->base);
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrDestroyActionSet(XrActionSet actionSet)
{
	EBR_LOCKED(destroy_action_set(actionSet));
}

/* ---- actions */

static XrResult create_action(XrActionSet actionSet, const XrActionCreateInfo *info,
                              XrAction *out_action)
{
	ebr_action_set *set = ebr_handle_get(EBR_HANDLE(actionSet), EBR_TYPE_ACTION_SET);
	if (set == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_ACTION_CREATE_INFO);
	if (out_action == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	switch (info->actionType) {
	case XR_ACTION_TYPE_BOOLEAN_INPUT:
	case XR_ACTION_TYPE_FLOAT_INPUT:
	case XR_ACTION_TYPE_VECTOR2F_INPUT:
	case XR_ACTION_TYPE_POSE_INPUT:
	case XR_ACTION_TYPE_VIBRATION_OUTPUT:
		break;
	default:
		return XR_ERROR_VALIDATION_FAILURE;
	}
	if (info->countSubactionPaths > 0 && info->subactionPaths == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	if (set->attached)
		return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
	XrResult r = check_name(info->actionName, sizeof(info->actionName));
	if (r == XR_SUCCESS)
		r = check_localized(info->localizedActionName, sizeof(info->localizedActionName));
	if (r != XR_SUCCESS)
		return r;
	for (ebr_action *a = set->actions; a != NULL; a = a->next) {
		if (!a->base.alive)
			continue;
		if (strcmp(a->name, info->actionName) == 0)
			return XR_ERROR_NAME_DUPLICATED;
		if (strcmp(a->localized, info->localizedActionName) == 0)
			return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
	}
	ebr_instance *inst = set->instance;
	for (uint32_t i = 0; i < info->countSubactionPaths; i++) {
		XrPath p = info->subactionPaths[i];
		if (ebr_path_string(&inst->paths, p) == NULL)
			return XR_ERROR_PATH_INVALID;
		if (!is_top_level_path(inst, p))
			return XR_ERROR_PATH_UNSUPPORTED;
		for (uint32_t j = 0; j < i; j++)
			if (info->subactionPaths[j] == p)
				return XR_ERROR_PATH_UNSUPPORTED;
	}
	ebr_action *a = ebr_object_create(inst, EBR_TYPE_ACTION, sizeof(*a));
	if (a == NULL)
		return XR_ERROR_OUT_OF_MEMORY;
	a->set = set;
	a->type = info->actionType;
	snprintf(a->name, sizeof(a->name), "%s", info->actionName);
	snprintf(a->localized, sizeof(a->localized), "%s", info->localizedActionName);
	a->subaction_count = info->countSubactionPaths;
	a->subaction_paths = calloc(a->subaction_count + 1, sizeof(XrPath));
	a->states = calloc(a->subaction_count + 1, sizeof(ebr_action_state));
	if (a->subaction_paths == NULL || a->states == NULL) {
		ebr_object_kill(&a->base); /* freed with the instance */
		return XR_ERROR_OUT_OF_MEMORY;
	}
	if (a->subaction_count > 0)
		memcpy(a->subaction_paths, info->subactionPaths, a->subaction_count * sizeof(XrPath));
	a->next = set->actions;
	set->actions = a;
	*out_action = (XrAction)(uintptr_t)a->base.handle;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrCreateAction(XrActionSet actionSet,
                                              const XrActionCreateInfo *createInfo,
                                              XrAction *action)
{
	EBR_LOCKED(create_action(actionSet, createInfo, action));
}

static XrResult destroy_action(XrAction action)
{
	ebr_action *a = ebr_handle_get(EBR_HANDLE(action), EBR_TYPE_ACTION);
	if (a == NULL)
		return XR_ERROR_HANDLE_INVALID;
	ebr_object_kill(&a->base);
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrDestroyAction(XrAction action)
{
	EBR_LOCKED(destroy_action(action));
}

/* ---- suggested bindings */

static XrResult suggest(XrInstance instance, const XrInteractionProfileSuggestedBinding *info)
{
	ebr_instance *inst = ebr_handle_get(EBR_HANDLE(instance), EBR_TYPE_INSTANCE);
	if (inst == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING);
	if (info->countSuggestedBindings == 0 || info->suggestedBindings == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	const char *profile_path = ebr_path_string(&inst->paths, info->interactionProfile);
	if (profile_path == NULL)
		return XR_ERROR_PATH_INVALID;
	int profile = ebr_profile_find(profile_path);
	if (profile < 0)
		return XR_ERROR_PATH_UNSUPPORTED;
	uint32_t n = info->countSuggestedBindings;
	for (uint32_t i = 0; i < n; i++) {
		const XrActionSuggestedBinding *b = &info->suggestedBindings[i];
		ebr_action *a = ebr_handle_get(EBR_HANDLE(b->action), EBR_TYPE_ACTION);
		if (a == NULL)
			return XR_ERROR_HANDLE_INVALID;
		if (a->set->instance != inst)
			return XR_ERROR_VALIDATION_FAILURE;
		const char *path = ebr_path_string(&inst->paths, b->binding);
		if (path == NULL)
			return XR_ERROR_PATH_INVALID;
		int hand;
		const char *subpath;
		if (!ebr_binding_split(path, &hand, &subpath) ||
		    !ebr_profile_accepts(&ebr_profiles[profile], hand, subpath))
			return XR_ERROR_PATH_UNSUPPORTED;
		if (a->set->attached)
			return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
	}
	ebr_suggestion *list = malloc(n * sizeof(*list));
	if (list == NULL)
		return XR_ERROR_OUT_OF_MEMORY;
	for (uint32_t i = 0; i < n; i++) {
		const XrActionSuggestedBinding *b = &info->suggestedBindings[i];
		list[i].action = ebr_handle_get(EBR_HANDLE(b->action), EBR_TYPE_ACTION);
		list[i].binding = b->binding;
		ebr_binding_split(ebr_path_string(&inst->paths, b->binding), &list[i].hand,
		                  &list[i].subpath);
	}
	/* a later suggestion for the same profile replaces the earlier one */
	free(inst->suggestions[profile]);
	inst->suggestions[profile] = list;
	inst->suggestion_count[profile] = n;
	inst->suggested[profile] = true;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrSuggestInteractionProfileBindings(
	XrInstance instance, const XrInteractionProfileSuggestedBinding *suggestedBindings)
{
	EBR_LOCKED(suggest(instance, suggestedBindings));
}

/* ---- attaching */

/* The emulated controller: EMBODY_REPLAY_CONTROLLER (touch, index, simple;
 * default touch). Its profile is used when the application suggested it,
 * otherwise the first suggested one in the order touch, index, simple. */
static int choose_profile(const ebr_instance *inst)
{
	const char *want = getenv("EMBODY_REPLAY_CONTROLLER");
	int physical = EBR_PROFILE_TOUCH;
	if (want != NULL && strcmp(want, "index") == 0)
		physical = EBR_PROFILE_INDEX;
	else if (want != NULL && strcmp(want, "simple") == 0)
		physical = EBR_PROFILE_SIMPLE;
	if (inst->suggested[physical])
		return physical;
	for (int p = 0; p < EBR_PROFILE_COUNT; p++)
		if (inst->suggested[p])
			return p;
	return -1;
}

static XrResult resolve_bindings(ebr_session *s)
{
	ebr_instance *inst = s->instance;
	s->profile = choose_profile(inst);
	if (s->profile < 0)
		return XR_SUCCESS;
	const ebr_profile *profile = &ebr_profiles[s->profile];
	uint32_t n = inst->suggestion_count[s->profile];
	s->bindings = calloc(n > 0 ? n : 1, sizeof(*s->bindings));
	if (s->bindings == NULL)
		return XR_ERROR_OUT_OF_MEMORY;
	for (uint32_t i = 0; i < n; i++) {
		const ebr_suggestion *sug = &inst->suggestions[s->profile][i];
		ebr_action *a = sug->action;
		if (!a->base.alive || !set_attached_to(s, a->set))
			continue;
		/* an action with subaction paths only hears those top-level paths */
		if (a->subaction_count > 0 &&
		    ebr_action_subaction_index(a, hand_path(inst, sug->hand)) < 0)
			continue;
		const ebr_input *in = ebr_profile_resolve(profile, sug->hand, sug->subpath, a->type);
		if (in == NULL)
			continue; /* the action type does not fit the input: ignored */
		char full[XR_MAX_PATH_LENGTH];
		snprintf(full, sizeof(full), "%s%s", ebr_path_string(&inst->paths, hand_path(inst, sug->hand)),
		         in->subpath);
		XrPath p;
		if (ebr_path_intern(&inst->paths, full, &p) != XR_SUCCESS)
			return XR_ERROR_RUNTIME_FAILURE;
		ebr_binding *b = &s->bindings[s->binding_count++];
		b->action = a;
		b->hand = sug->hand;
		b->input = in;
		b->path = p;
	}
	return XR_SUCCESS;
}

static XrResult attach(XrSession session, const XrSessionActionSetsAttachInfo *info)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO);
	if (info->countActionSets == 0 || info->actionSets == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	for (uint32_t i = 0; i < info->countActionSets; i++) {
		ebr_action_set *set =
			ebr_handle_get(EBR_HANDLE(info->actionSets[i]), EBR_TYPE_ACTION_SET);
		if (set == NULL)
			return XR_ERROR_HANDLE_INVALID;
		if (set->instance != s->instance)
			return XR_ERROR_VALIDATION_FAILURE;
	}
	if (s->attached)
		return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
	s->attached_sets = calloc(info->countActionSets, sizeof(*s->attached_sets));
	if (s->attached_sets == NULL)
		return XR_ERROR_OUT_OF_MEMORY;
	for (uint32_t i = 0; i < info->countActionSets; i++) {
		ebr_action_set *set =
			ebr_handle_get(EBR_HANDLE(info->actionSets[i]), EBR_TYPE_ACTION_SET);
		if (!set_attached_to(s, set))
			s->attached_sets[s->attached_count++] = set;
		set->attached = true;
	}
	s->attached = true;
	XrResult r = resolve_bindings(s);
	if (r != XR_SUCCESS)
		return r;
	if (s->profile >= 0) {
		XrEventDataInteractionProfileChanged e = {
			.type = XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED,
			.session = session,
		};
		ebr_event_push(s->instance, &e, sizeof(e));
	}
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrAttachSessionActionSets(XrSession session,
                                                         const XrSessionActionSetsAttachInfo *attachInfo)
{
	EBR_LOCKED(attach(session, attachInfo));
}

static XrResult current_profile(XrSession session, XrPath top, XrInteractionProfileState *state)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(state, XR_TYPE_INTERACTION_PROFILE_STATE);
	if (!s->attached)
		return XR_ERROR_ACTIONSET_NOT_ATTACHED;
	if (ebr_path_string(&s->instance->paths, top) == NULL)
		return XR_ERROR_PATH_INVALID;
	if (!is_top_level_path(s->instance, top))
		return XR_ERROR_PATH_UNSUPPORTED;
	state->interactionProfile = XR_NULL_PATH;
	if (s->profile >= 0 && (top == s->instance->path_left || top == s->instance->path_right)) {
		XrPath p;
		if (ebr_path_intern(&s->instance->paths, ebr_profiles[s->profile].path, &p) !=
		    XR_SUCCESS)
			return XR_ERROR_RUNTIME_FAILURE;
		state->interactionProfile = p;
	}
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrGetCurrentInteractionProfile(XrSession session,
                                                              XrPath topLevelUserPath,
                                                              XrInteractionProfileState *interactionProfile)
{
	EBR_LOCKED(current_profile(session, topLevelUserPath, interactionProfile));
}

/* ---- syncing */

static bool source_bool(const ebt_frame *f, int hand, ebr_source source)
{
	const ebt_buttons *b = &f->hands[hand].buttons;
	switch (source) {
	case EBR_SOURCE_PRIMARY:
		return b->primary;
	case EBR_SOURCE_SECONDARY:
		return b->secondary;
	case EBR_SOURCE_MENU:
		return b->menu;
	case EBR_SOURCE_MENU_OR_SECONDARY:
		return b->menu || b->secondary;
	case EBR_SOURCE_SELECT:
		return b->trigger_click || b->primary;
	case EBR_SOURCE_TRIGGER_CLICK:
		return b->trigger_click;
	case EBR_SOURCE_TRIGGER_TOUCH:
		return b->trigger > 0.0f || b->trigger_click;
	case EBR_SOURCE_SQUEEZE_CLICK:
		return b->squeeze_click;
	default:
		return false;
	}
}

static float source_float(const ebt_frame *f, int hand, const ebr_input *in)
{
	const ebt_buttons *b = &f->hands[hand].buttons;
	if (in->source == EBR_SOURCE_TRIGGER_VALUE)
		return b->trigger;
	if (in->source == EBR_SOURCE_SQUEEZE_VALUE)
		return b->squeeze;
	if (in->kind == EBR_KIND_BOOLEAN)
		return source_bool(f, hand, in->source) ? 1.0f : 0.0f;
	return 0.0f;
}

/* A boolean action bound to an analog input is pressed from this value on. */
#define EBR_PRESS_THRESHOLD 0.5f

static void compute_state(const ebr_session *s, const ebt_frame *f, ebr_action *a,
                          uint32_t index, XrTime now)
{
	ebr_action_state st = {0};
	XrPath want = index == 0 ? XR_NULL_PATH : a->subaction_paths[index - 1];
	for (uint32_t i = 0; i < s->binding_count; i++) {
		const ebr_binding *b = &s->bindings[i];
		if (!b->live || b->action != a ||
		    (want != XR_NULL_PATH && hand_path(s->instance, b->hand) != want))
			continue;
		const ebr_input *in = b->input;
		switch (a->type) {
		case XR_ACTION_TYPE_BOOLEAN_INPUT:
			st.boolean |= in->kind == EBR_KIND_BOOLEAN
			                      ? source_bool(f, b->hand, in->source)
			                      : source_float(f, b->hand, in) >= EBR_PRESS_THRESHOLD;
			break;
		case XR_ACTION_TYPE_FLOAT_INPUT: {
			float v = source_float(f, b->hand, in);
			if (!st.active || fabsf(v) > fabsf(st.value))
				st.value = v;
			break;
		}
		case XR_ACTION_TYPE_POSE_INPUT:
			if (!st.active) {
				st.pose_hand = b->hand;
				st.pose_source = in->source;
			}
			break;
		default:
			break; /* vector2f inputs here are all at rest; haptics have no state */
		}
		st.active = true;
	}
	ebr_action_state *old = &a->states[index];
	bool differs = st.boolean != old->boolean || st.value != old->value ||
	               st.vector.x != old->vector.x || st.vector.y != old->vector.y;
	st.changed = st.active && old->active && differs;
	st.last_change = (st.changed || (st.active && !old->active)) ? now : old->last_change;
	*old = st;
}

static XrResult sync_actions(XrSession session, const XrActionsSyncInfo *info)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_ACTIONS_SYNC_INFO);
	if (info->countActiveActionSets > 0 && info->activeActionSets == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	if (ebr_session_fault(s, EBR_FAIL_SYNC_ACTIONS))
		return XR_ERROR_SESSION_LOST;
	ebr_instance *inst = s->instance;
	for (uint32_t i = 0; i < info->countActiveActionSets; i++) {
		const XrActiveActionSet *act = &info->activeActionSets[i];
		ebr_action_set *set = ebr_handle_get(EBR_HANDLE(act->actionSet), EBR_TYPE_ACTION_SET);
		if (set == NULL)
			return XR_ERROR_HANDLE_INVALID;
		if (!set_attached_to(s, set))
			return XR_ERROR_ACTIONSET_NOT_ATTACHED;
		if (act->subactionPath != XR_NULL_PATH) {
			if (ebr_path_string(&inst->paths, act->subactionPath) == NULL)
				return XR_ERROR_PATH_INVALID;
			/* it must be a subaction path of some action in the set */
			bool declared = false;
			for (const ebr_action *a = set->actions; a != NULL && !declared; a = a->next)
				declared = a->base.alive &&
				           ebr_action_subaction_index(a, act->subactionPath) > 0;
			if (!declared)
				return XR_ERROR_PATH_UNSUPPORTED;
		}
	}
	bool focused = s->state == XR_SESSION_STATE_FOCUSED;
	/* which bindings the active sets make live, at what priority */
	for (uint32_t i = 0; i < s->binding_count; i++) {
		ebr_binding *b = &s->bindings[i];
		b->live = false;
		if (!focused || !b->action->base.alive)
			continue;
		for (uint32_t k = 0; k < info->countActiveActionSets; k++) {
			const XrActiveActionSet *act = &info->activeActionSets[k];
			ebr_action_set *set =
				ebr_handle_get(EBR_HANDLE(act->actionSet), EBR_TYPE_ACTION_SET);
			if (set == b->action->set &&
			    (act->subactionPath == XR_NULL_PATH ||
			     act->subactionPath == hand_path(inst, b->hand)))
				b->live = true;
		}
	}
	/* an input used by several active sets goes to the highest priority only */
	for (uint32_t i = 0; i < s->binding_count; i++) {
		ebr_binding *b = &s->bindings[i];
		for (uint32_t j = 0; j < s->binding_count && b->live; j++) {
			const ebr_binding *o = &s->bindings[j];
			if (o->live && o->input == b->input && o->hand == b->hand &&
			    o->action->set != b->action->set &&
			    o->action->set->priority > b->action->set->priority)
				b->live = false;
		}
	}
	/* before any xrWaitFrame: t0, or with EMBODY_REPLAY_INPUT_NOW the moment
	 * of the sync from the session's second sync on */
	XrTime now = s->frames_waited > 0 ? s->last_display
	             : inst->input_now && s->calls[EBR_FAIL_SYNC_ACTIONS] > 1 ? ebr_now() : s->t0;
	ebt_frame f;
	ebr_session_sample(s, now, &f);
	for (uint32_t k = 0; k < s->attached_count; k++)
		for (ebr_action *a = s->attached_sets[k]->actions; a != NULL; a = a->next)
			for (uint32_t index = 0; index <= a->subaction_count; index++)
				compute_state(s, &f, a, index, now);
	return focused ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

static XrResult XRAPI_CALL ebr_xrSyncActions(XrSession session, const XrActionsSyncInfo *syncInfo)
{
	EBR_LOCKED(sync_actions(session, syncInfo));
}

/* ---- reading states */

static XrResult get_state(XrSession session, const XrActionStateGetInfo *info,
                          XrActionType type, const ebr_action_state **out_state)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_ACTION_STATE_GET_INFO);
	ebr_action *a = ebr_handle_get(EBR_HANDLE(info->action), EBR_TYPE_ACTION);
	if (a == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (a->type != type)
		return XR_ERROR_ACTION_TYPE_MISMATCH;
	if (!set_attached_to(s, a->set))
		return XR_ERROR_ACTIONSET_NOT_ATTACHED;
	int index;
	XrResult r = ebr_action_subaction(s->instance, a, info->subactionPath, &index);
	if (r == XR_SUCCESS)
		*out_state = &a->states[index];
	return r;
}

static XrResult get_boolean(XrSession session, const XrActionStateGetInfo *info,
                            XrActionStateBoolean *state)
{
	const ebr_action_state *st;
	XrResult r = get_state(session, info, XR_ACTION_TYPE_BOOLEAN_INPUT, &st);
	if (r != XR_SUCCESS)
		return r;
	EBR_CHECK_TYPE(state, XR_TYPE_ACTION_STATE_BOOLEAN);
	state->currentState = st->boolean;
	state->changedSinceLastSync = st->changed;
	state->lastChangeTime = st->last_change;
	state->isActive = st->active;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrGetActionStateBoolean(XrSession session,
                                                       const XrActionStateGetInfo *getInfo,
                                                       XrActionStateBoolean *state)
{
	EBR_LOCKED(get_boolean(session, getInfo, state));
}

static XrResult get_float(XrSession session, const XrActionStateGetInfo *info,
                          XrActionStateFloat *state)
{
	const ebr_action_state *st;
	XrResult r = get_state(session, info, XR_ACTION_TYPE_FLOAT_INPUT, &st);
	if (r != XR_SUCCESS)
		return r;
	EBR_CHECK_TYPE(state, XR_TYPE_ACTION_STATE_FLOAT);
	state->currentState = st->value;
	state->changedSinceLastSync = st->changed;
	state->lastChangeTime = st->last_change;
	state->isActive = st->active;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrGetActionStateFloat(XrSession session,
                                                     const XrActionStateGetInfo *getInfo,
                                                     XrActionStateFloat *state)
{
	EBR_LOCKED(get_float(session, getInfo, state));
}

static XrResult get_vector(XrSession session, const XrActionStateGetInfo *info,
                           XrActionStateVector2f *state)
{
	const ebr_action_state *st;
	XrResult r = get_state(session, info, XR_ACTION_TYPE_VECTOR2F_INPUT, &st);
	if (r != XR_SUCCESS)
		return r;
	EBR_CHECK_TYPE(state, XR_TYPE_ACTION_STATE_VECTOR2F);
	state->currentState = st->vector;
	state->changedSinceLastSync = st->changed;
	state->lastChangeTime = st->last_change;
	state->isActive = st->active;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrGetActionStateVector2f(XrSession session,
                                                        const XrActionStateGetInfo *getInfo,
                                                        XrActionStateVector2f *state)
{
	EBR_LOCKED(get_vector(session, getInfo, state));
}

static XrResult get_pose(XrSession session, const XrActionStateGetInfo *info,
                         XrActionStatePose *state)
{
	const ebr_action_state *st;
	XrResult r = get_state(session, info, XR_ACTION_TYPE_POSE_INPUT, &st);
	if (r != XR_SUCCESS)
		return r;
	EBR_CHECK_TYPE(state, XR_TYPE_ACTION_STATE_POSE);
	state->isActive = st->active;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrGetActionStatePose(XrSession session,
                                                    const XrActionStateGetInfo *getInfo,
                                                    XrActionStatePose *state)
{
	EBR_LOCKED(get_pose(session, getInfo, state));
}

static XrResult bound_sources(XrSession session, const XrBoundSourcesForActionEnumerateInfo *info,
                              uint32_t capacity, uint32_t *out_count, XrPath *sources)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO);
	ebr_action *a = ebr_handle_get(EBR_HANDLE(info->action), EBR_TYPE_ACTION);
	if (a == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (!set_attached_to(s, a->set))
		return XR_ERROR_ACTIONSET_NOT_ATTACHED;
	uint32_t n = 0;
	for (uint32_t i = 0; i < s->binding_count; i++)
		n += s->bindings[i].action == a;
	bool fill;
	XrResult r = ebr_two_call(capacity, out_count, sources, n, &fill);
	if (!fill)
		return r;
	uint32_t k = 0;
	for (uint32_t i = 0; i < s->binding_count; i++)
		if (s->bindings[i].action == a)
			sources[k++] = s->bindings[i].path;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrEnumerateBoundSourcesForAction(
	XrSession session, const XrBoundSourcesForActionEnumerateInfo *enumerateInfo,
	uint32_t sourceCapacityInput, uint32_t *sourceCountOutput, XrPath *sources)
{
	EBR_LOCKED(bound_sources(session, enumerateInfo, sourceCapacityInput, sourceCountOutput,
	                         sources));
}

static XrResult localized_name(XrSession session, const XrInputSourceLocalizedNameGetInfo *info,
                               uint32_t capacity, uint32_t *out_count, char *buffer)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO);
	const XrInputSourceLocalizedNameFlags all =
		XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
		XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
		XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;
	if (info->whichComponents == 0 || (info->whichComponents & ~all) != 0)
		return XR_ERROR_VALIDATION_FAILURE;
	if (!s->attached)
		return XR_ERROR_ACTIONSET_NOT_ATTACHED;
	const char *path = ebr_path_string(&s->instance->paths, info->sourcePath);
	if (path == NULL)
		return XR_ERROR_PATH_INVALID;
	int hand;
	const char *subpath;
	if (!ebr_binding_split(path, &hand, &subpath) || s->profile < 0 ||
	    !ebr_profile_accepts(&ebr_profiles[s->profile], hand, subpath))
		return XR_ERROR_PATH_UNSUPPORTED;
	char name[256] = "";
	size_t len = 0;
	if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT)
		len += (size_t)snprintf(name + len, sizeof(name) - len, "%s",
		                        hand == 0 ? "Left Hand" : "Right Hand");
	if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT)
		len += (size_t)snprintf(name + len, sizeof(name) - len, "%s%s", len ? " " : "",
		                        ebr_profiles[s->profile].localized);
	if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT)
		snprintf(name + len, sizeof(name) - len, "%s%s", len ? " " : "", subpath);
	uint32_t n = (uint32_t)strlen(name) + 1;
	bool fill;
	XrResult r = ebr_two_call(capacity, out_count, buffer, n, &fill);
	if (fill)
		memcpy(buffer, name, n);
	return r;
}

static XrResult XRAPI_CALL ebr_xrGetInputSourceLocalizedName(
	XrSession session, const XrInputSourceLocalizedNameGetInfo *getInfo,
	uint32_t bufferCapacityInput, uint32_t *bufferCountOutput, char *buffer)
{
	EBR_LOCKED(localized_name(session, getInfo, bufferCapacityInput, bufferCountOutput, buffer));
}

/* ---- haptics: accepted and checked, felt by nobody */

static XrResult haptic_check(XrSession session, const XrHapticActionInfo *info)
{
	ebr_session *s = ebr_session_get(session);
	if (s == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_HAPTIC_ACTION_INFO);
	ebr_action *a = ebr_handle_get(EBR_HANDLE(info->action), EBR_TYPE_ACTION);
	if (a == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (a->type != XR_ACTION_TYPE_VIBRATION_OUTPUT)
		return XR_ERROR_ACTION_TYPE_MISMATCH;
	if (!set_attached_to(s, a->set))
		return XR_ERROR_ACTIONSET_NOT_ATTACHED;
	int index;
	XrResult r = ebr_action_subaction(s->instance, a, info->subactionPath, &index);
	if (r != XR_SUCCESS)
		return r;
	return s->state == XR_SESSION_STATE_FOCUSED ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

static XrResult apply_haptic(XrSession session, const XrHapticActionInfo *info,
                             const XrHapticBaseHeader *feedback)
{
	XrResult r = haptic_check(session, info);
	if (XR_FAILED(r))
		return r;
	EBR_CHECK_TYPE(feedback, XR_TYPE_HAPTIC_VIBRATION);
	return r;
}

static XrResult XRAPI_CALL ebr_xrApplyHapticFeedback(XrSession session,
                                                     const XrHapticActionInfo *hapticActionInfo,
                                                     const XrHapticBaseHeader *hapticFeedback)
{
	EBR_LOCKED(apply_haptic(session, hapticActionInfo, hapticFeedback));
}

static XrResult XRAPI_CALL ebr_xrStopHapticFeedback(XrSession session,
                                                    const XrHapticActionInfo *hapticActionInfo)
{
	EBR_LOCKED(haptic_check(session, hapticActionInfo));
}

const ebr_proc ebr_action_procs[] = {
	EBR_PROC(xrCreateActionSet),
	EBR_PROC(xrDestroyActionSet),
	EBR_PROC(xrCreateAction),
	EBR_PROC(xrDestroyAction),
	EBR_PROC(xrSuggestInteractionProfileBindings),
	EBR_PROC(xrAttachSessionActionSets),
	EBR_PROC(xrGetCurrentInteractionProfile),
	EBR_PROC(xrSyncActions),
	EBR_PROC(xrGetActionStateBoolean),
	EBR_PROC(xrGetActionStateFloat),
	EBR_PROC(xrGetActionStateVector2f),
	EBR_PROC(xrGetActionStatePose),
	EBR_PROC(xrEnumerateBoundSourcesForAction),
	EBR_PROC(xrGetInputSourceLocalizedName),
	EBR_PROC(xrApplyHapticFeedback),
	EBR_PROC(xrStopHapticFeedback),
	EBR_PROC_END,
};

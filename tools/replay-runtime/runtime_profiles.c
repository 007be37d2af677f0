/* The interaction profiles the runtime offers, their input paths (the
 * specification's allowlists) and which part of a trace frame each reads. */
#include "runtime.h"

#include <string.h>

#define L 1u
#define R 2u
#define LR 3u
#define IN(path, hands, kind, source) {path, hands, EBR_KIND_##kind, EBR_SOURCE_##source}

static const ebr_input touch_inputs[] = {
	IN("/input/x/click", L, BOOLEAN, PRIMARY),
	IN("/input/x/touch", L, BOOLEAN, PRIMARY),
	IN("/input/y/click", L, BOOLEAN, SECONDARY),
	IN("/input/y/touch", L, BOOLEAN, SECONDARY),
	IN("/input/menu/click", L, BOOLEAN, MENU),
	IN("/input/a/click", R, BOOLEAN, PRIMARY),
	IN("/input/a/touch", R, BOOLEAN, PRIMARY),
	IN("/input/b/click", R, BOOLEAN, SECONDARY),
	IN("/input/b/touch", R, BOOLEAN, SECONDARY),
	IN("/input/system/click", R, BOOLEAN, FALSE),
	IN("/input/squeeze/value", LR, FLOAT, SQUEEZE_VALUE),
	IN("/input/trigger/value", LR, FLOAT, TRIGGER_VALUE),
	IN("/input/trigger/touch", LR, BOOLEAN, TRIGGER_TOUCH),
	IN("/input/thumbstick", LR, VECTOR2F, ZERO_VECTOR2F),
	IN("/input/thumbstick/x", LR, FLOAT, ZERO),
	IN("/input/thumbstick/y", LR, FLOAT, ZERO),
	IN("/input/thumbstick/click", LR, BOOLEAN, FALSE),
	IN("/input/thumbstick/touch", LR, BOOLEAN, FALSE),
	IN("/input/thumbrest/touch", LR, BOOLEAN, FALSE),
	IN("/input/grip/pose", LR, POSE, GRIP_POSE),
	IN("/input/aim/pose", LR, POSE, AIM_POSE),
	IN("/output/haptic", LR, HAPTIC, HAPTIC),
};

static const ebr_input index_inputs[] = {
	IN("/input/system/click", LR, BOOLEAN, FALSE),
	IN("/input/system/touch", LR, BOOLEAN, FALSE),
	IN("/input/a/click", LR, BOOLEAN, PRIMARY),
	IN("/input/a/touch", LR, BOOLEAN, PRIMARY),
	IN("/input/b/click", LR, BOOLEAN, SECONDARY),
	IN("/input/b/touch", LR, BOOLEAN, SECONDARY),
	IN("/input/squeeze/value", LR, FLOAT, SQUEEZE_VALUE),
	IN("/input/squeeze/force", LR, FLOAT, SQUEEZE_VALUE),
	IN("/input/trigger/click", LR, BOOLEAN, TRIGGER_CLICK),
	IN("/input/trigger/value", LR, FLOAT, TRIGGER_VALUE),
	IN("/input/trigger/touch", LR, BOOLEAN, TRIGGER_TOUCH),
	IN("/input/thumbstick", LR, VECTOR2F, ZERO_VECTOR2F),
	IN("/input/thumbstick/x", LR, FLOAT, ZERO),
	IN("/input/thumbstick/y", LR, FLOAT, ZERO),
	IN("/input/thumbstick/click", LR, BOOLEAN, FALSE),
	IN("/input/thumbstick/touch", LR, BOOLEAN, FALSE),
	IN("/input/trackpad", LR, VECTOR2F, ZERO_VECTOR2F),
	IN("/input/trackpad/x", LR, FLOAT, ZERO),
	IN("/input/trackpad/y", LR, FLOAT, ZERO),
	IN("/input/trackpad/force", LR, FLOAT, ZERO),
	IN("/input/trackpad/touch", LR, BOOLEAN, FALSE),
	IN("/input/grip/pose", LR, POSE, GRIP_POSE),
	IN("/input/aim/pose", LR, POSE, AIM_POSE),
	IN("/output/haptic", LR, HAPTIC, HAPTIC),
};

static const ebr_input simple_inputs[] = {
	IN("/input/select/click", LR, BOOLEAN, SELECT),
	IN("/input/menu/click", LR, BOOLEAN, MENU_OR_SECONDARY),
	IN("/input/grip/pose", LR, POSE, GRIP_POSE),
	IN("/input/aim/pose", LR, POSE, AIM_POSE),
	IN("/output/haptic", LR, HAPTIC, HAPTIC),
};

#define COUNT(a) (uint32_t)(sizeof(a) / sizeof((a)[0]))

const ebr_profile ebr_profiles[EBR_PROFILE_COUNT] = {
	[EBR_PROFILE_TOUCH] = {"/interaction_profiles/oculus/touch_controller",
	                       "Oculus Touch Controller", touch_inputs, COUNT(touch_inputs)},
	[EBR_PROFILE_INDEX] = {"/interaction_profiles/valve/index_controller",
	                       "Valve Index Controller", index_inputs, COUNT(index_inputs)},
	[EBR_PROFILE_SIMPLE] = {"/interaction_profiles/khr/simple_controller",
	                        "Khronos Simple Controller", simple_inputs, COUNT(simple_inputs)},
};

int ebr_profile_find(const char *path)
{
	for (int p = 0; p < EBR_PROFILE_COUNT; p++)
		if (strcmp(ebr_profiles[p].path, path) == 0)
			return p;
	return -1;
}

bool ebr_binding_split(const char *binding, int *out_hand, const char **out_subpath)
{
	static const char *const hands[2] = {"/user/hand/left", "/user/hand/right"};
	for (int h = 0; h < 2; h++) {
		size_t n = strlen(hands[h]);
		if (strncmp(binding, hands[h], n) == 0 && binding[n] == '/') {
			*out_hand = h;
			*out_subpath = binding + n;
			return true;
		}
	}
	return false;
}

static const ebr_input *find_input(const ebr_profile *profile, int hand, const char *subpath)
{
	for (uint32_t i = 0; i < profile->input_count; i++) {
		const ebr_input *in = &profile->inputs[i];
		if ((in->hands & (1u << hand)) && strcmp(in->subpath, subpath) == 0)
			return in;
	}
	return NULL;
}

/* The component of an identifier ("/input/trigger" + "/value"). */
static const ebr_input *find_component(const ebr_profile *profile, int hand,
                                       const char *identifier, const char *component)
{
	char path[XR_MAX_PATH_LENGTH];
	size_t n = strlen(identifier) + strlen(component) + 2;
	if (n > sizeof(path))
		return NULL;
	strcpy(path, identifier);
	strcat(path, "/");
	strcat(path, component);
	return find_input(profile, hand, path);
}

static bool is_identifier(const ebr_profile *profile, int hand, const char *subpath)
{
	size_t n = strlen(subpath);
	for (uint32_t i = 0; i < profile->input_count; i++) {
		const ebr_input *in = &profile->inputs[i];
		if ((in->hands & (1u << hand)) && strncmp(in->subpath, subpath, n) == 0 &&
		    in->subpath[n] == '/')
			return true;
	}
	return false;
}

bool ebr_profile_accepts(const ebr_profile *profile, int hand, const char *subpath)
{
	return find_input(profile, hand, subpath) != NULL || is_identifier(profile, hand, subpath);
}

static bool fits(XrActionType type, ebr_kind kind)
{
	switch (type) {
	case XR_ACTION_TYPE_BOOLEAN_INPUT:
	case XR_ACTION_TYPE_FLOAT_INPUT:
		return kind == EBR_KIND_BOOLEAN || kind == EBR_KIND_FLOAT;
	case XR_ACTION_TYPE_VECTOR2F_INPUT:
		return kind == EBR_KIND_VECTOR2F;
	case XR_ACTION_TYPE_POSE_INPUT:
		return kind == EBR_KIND_POSE;
	case XR_ACTION_TYPE_VIBRATION_OUTPUT:
		return kind == EBR_KIND_HAPTIC;
	default:
		return false;
	}
}

const ebr_input *ebr_profile_resolve(const ebr_profile *profile, int hand, const char *subpath,
                                     XrActionType type)
{
	const ebr_input *in = find_input(profile, hand, subpath);
	if (in != NULL && fits(type, in->kind))
		return in;
	/* an identifier: the runtime picks the component that suits the action */
	static const char *const boolean_order[] = {"click", "value", "touch", NULL};
	static const char *const float_order[] = {"value", "click", "force", NULL};
	static const char *const pose_order[] = {"pose", NULL};
	const char *const *order = NULL;
	if (type == XR_ACTION_TYPE_BOOLEAN_INPUT)
		order = boolean_order;
	else if (type == XR_ACTION_TYPE_FLOAT_INPUT)
		order = float_order;
	else if (type == XR_ACTION_TYPE_POSE_INPUT)
		order = pose_order;
	for (int i = 0; order != NULL && order[i] != NULL; i++) {
		in = find_component(profile, hand, subpath, order[i]);
		if (in != NULL && fits(type, in->kind))
			return in;
	}
	return NULL;
}

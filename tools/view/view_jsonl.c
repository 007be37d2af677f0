#include "view_jsonl.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include <embody/avatar.h>

static bool read_numbers(const cJSON *array, float *out, int count)
{
	if (!cJSON_IsArray(array) || cJSON_GetArraySize(array) != count)
		return false;
	int i = 0;
	const cJSON *item;
	cJSON_ArrayForEach(item, array) {
		if (!cJSON_IsNumber(item) || !isfinite(item->valuedouble) || fabs(item->valuedouble) > 1e6)
			return false;
		out[i++] = (float)item->valuedouble;
	}
	return true;
}

static ebt_view_line fail(char *out_error, size_t size, const char *message, int joint)
{
	if (joint >= 0)
		snprintf(out_error, size, "joint %d %s", joint, message);
	else
		snprintf(out_error, size, "the line %s", message);
	return EBT_VIEW_LINE_ERROR;
}

static ebt_view_line parse_object(const cJSON *root, ebt_view_frame *out, char *err, size_t size)
{
	if (!cJSON_IsObject(root))
		return fail(err, size, "is not a JSON object", -1);
	const cJSON *joints = cJSON_GetObjectItemCaseSensitive(root, "joints");
	if (joints == NULL || cJSON_IsNull(joints))
		return EBT_VIEW_LINE_SKIPPED;
	if (!cJSON_IsArray(joints))
		return fail(err, size, "\"joints\" is not an array", -1);
	if (cJSON_GetArraySize(joints) > EBT_VIEW_MAX_JOINTS)
		return fail(err, size, "\"joints\" has more joints than embody-view draws (64)", -1);

	memset(out, 0, sizeof(*out));
	const cJSON *joint;
	cJSON_ArrayForEach(joint, joints) {
		int index = out->joint_count;
		ebt_view_joint *j = &out->joints[index];
		if (!cJSON_IsObject(joint))
			return fail(err, size, "is not an object", index);
		const cJSON *name = cJSON_GetObjectItemCaseSensitive(joint, "name");
		if (!cJSON_IsString(name) || name->valuestring[0] == '\0' ||
			strlen(name->valuestring) >= sizeof(j->name))
			return fail(err, size, "has no \"name\" string (of 1 to 31 characters)", index);
		snprintf(j->name, sizeof(j->name), "%s", name->valuestring);
		if (!read_numbers(cJSON_GetObjectItemCaseSensitive(joint, "position"), j->position, 3))
			return fail(err, size, "has no \"position\" of 3 finite numbers (metres)", index);
		const cJSON *orientation = cJSON_GetObjectItemCaseSensitive(joint, "orientation");
		const cJSON *flags = cJSON_GetObjectItemCaseSensitive(joint, "flags");
		j->orientation[3] = 1.0f;
		j->flags = EB_JOINT_POSITION_VALID;
		if (orientation != NULL) {
			if (!read_numbers(orientation, j->orientation, 4))
				return fail(err, size, "has an \"orientation\" that is not 4 finite numbers (x, y, z, w)", index);
			j->flags |= EB_JOINT_ORIENTATION_VALID;
		}
		if (flags != NULL) {
			if (!cJSON_IsNumber(flags) || flags->valuedouble < 0 || flags->valuedouble > 0xffffffffu ||
				flags->valuedouble != floor(flags->valuedouble))
				return fail(err, size, "has \"flags\" that are not a whole number from 0 to 2^32-1", index);
			j->flags = (uint32_t)flags->valuedouble;
		}
		out->joint_count++;
	}

	const cJSON *frame = cJSON_GetObjectItemCaseSensitive(root, "frame");
	if (cJSON_IsNumber(frame) && frame->valuedouble >= 0 && frame->valuedouble < 1.8e19) {
		out->has_frame_number = true;
		out->frame_number = (uint64_t)frame->valuedouble;
	}
	const cJSON *time = cJSON_GetObjectItemCaseSensitive(root, "time");
	if (cJSON_IsNumber(time) && isfinite(time->valuedouble)) {
		out->has_time = true;
		out->time_seconds = time->valuedouble * 1e-9;
	}
	/* embody-dump puts these at the top; the client's --avatar in "avatar" */
	const cJSON *avatar = cJSON_GetObjectItemCaseSensitive(root, "avatar");
	const cJSON *state = cJSON_GetObjectItemCaseSensitive(root, "calibration_state");
	if (!state && cJSON_IsObject(avatar))
		state = cJSON_GetObjectItemCaseSensitive(avatar, "calibration");
	if (cJSON_IsString(state))
		snprintf(out->calibration_state, sizeof(out->calibration_state), "%s", state->valuestring);
	const cJSON *active = cJSON_GetObjectItemCaseSensitive(root, "active");
	if (!active && cJSON_IsObject(avatar))
		active = cJSON_GetObjectItemCaseSensitive(avatar, "active");
	if (cJSON_IsBool(active)) {
		out->has_active = true;
		out->active = cJSON_IsTrue(active);
	}
	return EBT_VIEW_LINE_FRAME;
}

ebt_view_line ebt_view_parse_line(const char *text, size_t length, ebt_view_frame *out_frame,
	char *out_error, size_t error_size)
{
	size_t start = 0;
	while (start < length && (text[start] == ' ' || text[start] == '\t' || text[start] == '\r' || text[start] == '\n'))
		start++;
	if (start == length)
		return EBT_VIEW_LINE_SKIPPED;
	cJSON *root = cJSON_ParseWithLength(text + start, length - start);
	if (root == NULL)
		return fail(out_error, error_size, "is not valid JSON", -1);
	ebt_view_line result = parse_object(root, out_frame, out_error, error_size);
	cJSON_Delete(root);
	return result;
}

bool ebt_view_read_file(const char *path, ebt_view_frame **out_frames, size_t *out_count,
	char *out_error, size_t error_size)
{
	*out_frames = NULL;
	*out_count = 0;
	bool from_stdin = strcmp(path, "-") == 0;
	FILE *f = from_stdin ? stdin : fopen(path, "r");
	if (f == NULL) {
		snprintf(out_error, error_size, "cannot open %s: %s", path, strerror(errno));
		return false;
	}
	char *line = NULL;
	size_t line_capacity = 0;
	ssize_t length;
	size_t line_number = 0, capacity = 0, count = 0;
	ebt_view_frame *frames = NULL;
	bool ok = true;
	while ((length = getline(&line, &line_capacity, f)) >= 0) {
		line_number++;
		if (count == capacity) {
			size_t grown = capacity == 0 ? 64 : capacity * 2;
			ebt_view_frame *bigger = realloc(frames, grown * sizeof(*frames));
			if (bigger == NULL) {
				snprintf(out_error, error_size, "%s:%zu: out of memory", path, line_number);
				ok = false;
				break;
			}
			frames = bigger;
			capacity = grown;
		}
		char problem[160];
		ebt_view_line result = ebt_view_parse_line(line, (size_t)length, &frames[count], problem, sizeof(problem));
		if (result == EBT_VIEW_LINE_ERROR) {
			snprintf(out_error, error_size, "%s:%zu: %s", path, line_number, problem);
			ok = false;
			break;
		}
		if (result == EBT_VIEW_LINE_FRAME)
			count++;
	}
	if (ok && ferror(f)) {
		snprintf(out_error, error_size, "cannot read %s: %s", path, strerror(errno));
		ok = false;
	}
	free(line);
	if (!from_stdin)
		fclose(f);
	if (ok && count == 0) {
		snprintf(out_error, error_size, "%s has no line with a \"joints\" array", path);
		ok = false;
	}
	if (!ok) {
		free(frames);
		return false;
	}
	*out_frames = frames;
	*out_count = count;
	return true;
}

/* Reading a trace from its JSON form (docs/trace-format.md). Every failure
 * names the frame (or "header") and the field. */
#include "trace_fields.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/quat.h>
#include <cjson/cJSON.h>

/* Where the reader is, for messages: "header" or "frame N". */
typedef struct reader {
	char where[32];
	char *err;
	size_t err_size;
} reader;

static const cJSON *field(reader *r, const cJSON *object, const char *path, const char *key)
{
	const cJSON *item = cJSON_GetObjectItemCaseSensitive(object, key);
	if (item == NULL)
		ebt_fail(r->err, r->err_size, "%s: field %s%s%s: missing", r->where, path,
		         path[0] ? "." : "", key);
	return item;
}

static bool wrong_type(reader *r, const char *path, const char *key, const char *expected)
{
	return ebt_fail(r->err, r->err_size, "%s: field %s%s%s: expected %s", r->where, path,
	                path[0] ? "." : "", key, expected);
}

static bool read_number(reader *r, const cJSON *object, const char *path, const char *key,
                        double *out_value)
{
	const cJSON *item = field(r, object, path, key);
	if (item == NULL)
		return false;
	if (!cJSON_IsNumber(item))
		return wrong_type(r, path, key, "a number");
	*out_value = item->valuedouble;
	return true;
}

static bool read_float(reader *r, const cJSON *object, const char *path, const char *key,
                       float *out_value)
{
	double v;
	if (!read_number(r, object, path, key, &v))
		return false;
	*out_value = (float)v;
	return true;
}

static bool read_bool(reader *r, const cJSON *object, const char *path, const char *key,
                      bool *out_value)
{
	const cJSON *item = field(r, object, path, key);
	if (item == NULL)
		return false;
	if (!cJSON_IsBool(item))
		return wrong_type(r, path, key, "true or false");
	*out_value = cJSON_IsTrue(item);
	return true;
}

static const cJSON *read_object(reader *r, const cJSON *object, const char *path, const char *key)
{
	const cJSON *item = field(r, object, path, key);
	if (item != NULL && !cJSON_IsObject(item)) {
		wrong_type(r, path, key, "an object");
		return NULL;
	}
	return item;
}

static bool read_floats(reader *r, const cJSON *object, const char *path, const char *key,
                        float *out_values, int count)
{
	const cJSON *item = field(r, object, path, key);
	if (item == NULL)
		return false;
	char expected[40];
	snprintf(expected, sizeof(expected), "an array of %d numbers", count);
	if (!cJSON_IsArray(item) || cJSON_GetArraySize(item) != count)
		return wrong_type(r, path, key, expected);
	int i = 0;
	const cJSON *element;
	cJSON_ArrayForEach(element, item)
	{
		if (!cJSON_IsNumber(element))
			return wrong_type(r, path, key, expected);
		out_values[i++] = (float)element->valuedouble;
	}
	return true;
}

static bool read_pose(reader *r, const cJSON *object, const char *path, eb_pose *out_pose)
{
	return read_floats(r, object, path, "position", out_pose->position, 3) &&
	       read_floats(r, object, path, "orientation", out_pose->orientation, 4);
}

static bool read_tracked(reader *r, const cJSON *object, const char *path, const char *key,
                         ebt_tracked_pose *out_pose)
{
	const cJSON *item = read_object(r, object, path, key);
	if (item == NULL)
		return false;
	char sub[64];
	snprintf(sub, sizeof(sub), "%s%s%s", path, path[0] ? "." : "", key);
	return read_bool(r, item, sub, "valid", &out_pose->valid) &&
	       read_pose(r, item, sub, &out_pose->pose);
}

static bool read_buttons(reader *r, const cJSON *hand, int side, ebt_buttons *out_buttons)
{
	char path[32];
	snprintf(path, sizeof(path), "%s", ebt_side_key[side]);
	const cJSON *b = read_object(r, hand, path, "buttons");
	if (b == NULL)
		return false;
	snprintf(path, sizeof(path), "%s.buttons", ebt_side_key[side]);
	if (!read_bool(r, b, path, ebt_primary_key[side], &out_buttons->primary) ||
	    !read_bool(r, b, path, ebt_secondary_key[side], &out_buttons->secondary) ||
	    !read_float(r, b, path, "trigger", &out_buttons->trigger) ||
	    !read_bool(r, b, path, "trigger_click", &out_buttons->trigger_click) ||
	    !read_float(r, b, path, "squeeze", &out_buttons->squeeze) ||
	    !read_bool(r, b, path, "squeeze_click", &out_buttons->squeeze_click))
		return false;
	out_buttons->menu = false;
	if (side == EB_SIDE_LEFT)
		return read_bool(r, b, path, "menu", &out_buttons->menu);
	if (cJSON_GetObjectItemCaseSensitive(b, "menu") != NULL)
		return ebt_fail(r->err, r->err_size,
		                "%s: field right.buttons.menu: the right hand has no menu button",
		                r->where);
	return true;
}

static bool read_truth(reader *r, const cJSON *frame, ebt_frame *out_frame)
{
	const cJSON *truth = cJSON_GetObjectItemCaseSensitive(frame, "truth");
	if (truth == NULL)
		return true;
	if (!cJSON_IsObject(truth))
		return wrong_type(r, "", "truth", "an object");
	const cJSON *joint;
	cJSON_ArrayForEach(joint, truth)
	{
		int found = -1;
		for (int j = 0; j < EB_JOINT_COUNT && found < 0; j++)
			if (strcmp(joint->string, eb_joint_name((eb_joint)j)) == 0)
				found = j;
		if (found < 0)
			return ebt_fail(r->err, r->err_size, "%s: field truth.%s: not a joint name",
			                r->where, joint->string);
		char path[64];
		snprintf(path, sizeof(path), "truth.%s", joint->string);
		if (!cJSON_IsObject(joint))
			return wrong_type(r, "truth", joint->string, "an object");
		if (!read_pose(r, joint, path, &out_frame->truth[found]))
			return false;
		out_frame->truth_mask |= 1u << found;
	}
	return true;
}

static bool read_frame(reader *r, const cJSON *frame, ebt_frame *out_frame)
{
	ebt_frame_init(out_frame);
	if (!cJSON_IsObject(frame))
		return ebt_fail(r->err, r->err_size, "%s: expected an object", r->where);
	if (!read_number(r, frame, "", "time", &out_frame->time) ||
	    !read_tracked(r, frame, "", "head", &out_frame->head))
		return false;
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		const cJSON *hand = read_object(r, frame, "", ebt_side_key[s]);
		if (hand == NULL || !read_tracked(r, hand, ebt_side_key[s], "grip", &out_frame->hands[s].grip) ||
		    !read_tracked(r, hand, ebt_side_key[s], "aim", &out_frame->hands[s].aim) ||
		    !read_buttons(r, hand, s, &out_frame->hands[s].buttons))
			return false;
	}
	return read_truth(r, frame, out_frame);
}

static char *read_string(reader *r, const cJSON *root, const char *key, bool required)
{
	const cJSON *item = cJSON_GetObjectItemCaseSensitive(root, key);
	if (item == NULL) {
		if (required)
			ebt_fail(r->err, r->err_size, "header: field %s: missing", key);
		return NULL;
	}
	if (!cJSON_IsString(item)) {
		wrong_type(r, "", key, "a string");
		return NULL;
	}
	size_t n = strlen(item->valuestring) + 1;
	char *copy = malloc(n);
	if (copy == NULL)
		ebt_fail(r->err, r->err_size, "header: field %s: out of memory", key);
	else
		memcpy(copy, item->valuestring, n);
	return copy;
}

static bool read_header(reader *r, const cJSON *root, ebt_trace *trace)
{
	const cJSON *item = field(r, root, "", "format");
	if (item == NULL)
		return false;
	if (!cJSON_IsString(item) || strcmp(item->valuestring, EBT_TRACE_FORMAT) != 0)
		return wrong_type(r, "", "format", "\"" EBT_TRACE_FORMAT "\"");
	double version;
	if (!read_number(r, root, "", "version", &version))
		return false;
	if (version != EBT_TRACE_VERSION)
		return ebt_fail(r->err, r->err_size,
		                "header: field version: unsupported version %g (known: %d)", version,
		                EBT_TRACE_VERSION);
	trace->version = EBT_TRACE_VERSION;
	item = field(r, root, "", "units");
	if (item == NULL)
		return false;
	if (!cJSON_IsString(item) || strcmp(item->valuestring, "m") != 0)
		return wrong_type(r, "", "units", "\"m\"");
	item = field(r, root, "", "space");
	if (item == NULL)
		return false;
	if (!cJSON_IsString(item) || strcmp(item->valuestring, "stage") != 0)
		return wrong_type(r, "", "space", "\"stage\"");
	if (!read_number(r, root, "", "frame_rate", &trace->frame_rate))
		return false;
	trace->source = read_string(r, root, "source", true);
	if (trace->source == NULL)
		return false;
	trace->licence = read_string(r, root, "licence", true);
	if (trace->licence == NULL)
		return false;
	if (cJSON_GetObjectItemCaseSensitive(root, "description") != NULL) {
		trace->description = read_string(r, root, "description", false);
		if (trace->description == NULL)
			return false;
	}
	return ebt_header_check(trace, r->err, r->err_size);
}

static void syntax_error(reader *r, const char *json, size_t length, const char *at)
{
	size_t offset = (at != NULL && at >= json && at <= json + length) ? (size_t)(at - json) : 0;
	size_t line = 1, column = 1;
	for (size_t i = 0; i < offset; i++) {
		if (json[i] == '\n') {
			line++;
			column = 1;
		} else {
			column++;
		}
	}
	ebt_fail(r->err, r->err_size, "header: not JSON (syntax error near line %zu, column %zu)",
	         line, column);
}

/* Hand-written quaternions ("0.7071") are made unit; ones already unit to
 * float precision are left bit for bit as written. */
static void renormalise(versor q)
{
	if (fabsf(glm_quat_norm(q) - 1.0f) > 1e-6f)
		glm_quat_normalize(q);
}

static bool parse_root(reader *r, const cJSON *root, ebt_trace *trace)
{
	if (!cJSON_IsObject(root))
		return ebt_fail(r->err, r->err_size, "header: expected a JSON object");
	if (!read_header(r, root, trace))
		return false;
	const cJSON *frames = field(r, root, "", "frames");
	if (frames == NULL)
		return false;
	if (!cJSON_IsArray(frames))
		return wrong_type(r, "", "frames", "an array");
	int count = cJSON_GetArraySize(frames);
	if (count <= 0)
		return ebt_fail(r->err, r->err_size,
		                "header: field frames: a trace needs at least one frame");
	trace->frames = malloc((size_t)count * sizeof(*trace->frames));
	if (trace->frames == NULL)
		return ebt_fail(r->err, r->err_size, "header: field frames: out of memory");
	trace->frame_capacity = (size_t)count;
	const cJSON *frame;
	cJSON_ArrayForEach(frame, frames)
	{
		size_t i = trace->frame_count;
		snprintf(r->where, sizeof(r->where), "frame %zu", i);
		ebt_frame *f = &trace->frames[i];
		if (!read_frame(r, frame, f) ||
		    !ebt_frame_check(f, i, i > 0 ? f - 1 : NULL, r->err, r->err_size))
			return false;
		renormalise(f->head.pose.orientation);
		for (int s = 0; s < EB_SIDE_COUNT; s++) {
			renormalise(f->hands[s].grip.pose.orientation);
			renormalise(f->hands[s].aim.pose.orientation);
		}
		for (int j = 0; j < EB_JOINT_COUNT; j++)
			renormalise(f->truth[j].orientation);
		trace->frame_count++;
	}
	return true;
}

bool ebt_trace_parse(const char *json, size_t length, ebt_trace *out_trace, char *err,
                     size_t err_size)
{
	memset(out_trace, 0, sizeof(*out_trace));
	reader r = {.where = "header", .err = err, .err_size = err_size};
	if (json == NULL)
		return ebt_fail(err, err_size, "header: no data");
	const char *end = NULL;
	cJSON *root = cJSON_ParseWithLengthOpts(json, length, &end, false);
	if (root == NULL) {
		syntax_error(&r, json, length, end != NULL ? end : cJSON_GetErrorPtr());
		return false;
	}
	bool ok = parse_root(&r, root, out_trace);
	cJSON_Delete(root);
	if (!ok)
		ebt_trace_fini(out_trace);
	return ok;
}

bool ebt_trace_read_file(const char *path, ebt_trace *out_trace, char *err, size_t err_size)
{
	memset(out_trace, 0, sizeof(*out_trace));
	FILE *f = fopen(path, "rb");
	if (f == NULL)
		return ebt_fail(err, err_size, "%s: cannot open: %s", path, strerror(errno));
	char *data = NULL;
	size_t size = 0, capacity = 0;
	for (;;) {
		if (size == capacity) {
			capacity = capacity ? capacity * 2 : 65536;
			char *grown = realloc(data, capacity);
			if (grown == NULL) {
				free(data);
				fclose(f);
				return ebt_fail(err, err_size, "%s: out of memory", path);
			}
			data = grown;
		}
		size_t n = fread(data + size, 1, capacity - size, f);
		size += n;
		if (n == 0)
			break;
	}
	bool failed = ferror(f) != 0;
	fclose(f);
	if (failed) {
		free(data);
		return ebt_fail(err, err_size, "%s: read error", path);
	}
	char message[EBT_ERR_SIZE];
	bool ok = ebt_trace_parse(data, size, out_trace, message, sizeof(message));
	free(data);
	if (!ok)
		return ebt_fail(err, err_size, "%s: %s", path, message);
	return true;
}

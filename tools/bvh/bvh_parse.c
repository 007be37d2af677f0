/* Reading BVH text: the hierarchy as a flat joint list, then one line of
 * channel values per frame. Every failure names the line it found. */
#include "bvh_parse.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define MAX_JOINTS 4096
#define MAX_NAME 255
#define MAX_VALUES (1u << 28)

typedef struct lexer {
	const char *p, *end;
	int line;
	char *err;
	size_t err_size;
	bool failed;
} lexer;

typedef struct token {
	const char *start;
	size_t length;
	int line;
} token;

static bool fail(lexer *lx, int line, const char *fmt, ...)
{
	if (lx->failed)
		return false;
	lx->failed = true;
	if (lx->err != NULL && lx->err_size > 0) {
		char message[BVH_ERR_SIZE];
		va_list args;
		va_start(args, fmt);
		vsnprintf(message, sizeof(message), fmt, args);
		va_end(args);
		snprintf(lx->err, lx->err_size, "line %d: %s", line, message);
	}
	return false;
}

static bool is_space(char c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/* Skips spaces; stops at a newline unless `cross_lines`. */
static void skip_space(lexer *lx, bool cross_lines)
{
	while (lx->p < lx->end && is_space(*lx->p)) {
		if (*lx->p == '\n') {
			if (!cross_lines)
				return;
			lx->line++;
		}
		lx->p++;
	}
}

/* The next whitespace-separated word; length 0 at the end of the text. */
static token next_token(lexer *lx)
{
	skip_space(lx, true);
	token t = {lx->p, 0, lx->line};
	while (lx->p < lx->end && !is_space(*lx->p) && *lx->p != '\0')
		lx->p++;
	t.length = (size_t)(lx->p - t.start);
	if (t.length == 0 && lx->p < lx->end && *lx->p == '\0')
		lx->p = lx->end; /* a NUL byte ends the text */
	return t;
}

static bool token_is(token t, const char *word)
{
	return t.length == strlen(word) && strncasecmp(t.start, word, t.length) == 0;
}

/* Quotes a token for a message (shortened, control characters replaced). */
static const char *shown(token t, char *buf, size_t size)
{
	if (t.length == 0)
		return "the end of the file";
	size_t n = t.length < size - 3 ? t.length : size - 3;
	buf[0] = '\'';
	for (size_t i = 0; i < n; i++) {
		unsigned char c = (unsigned char)t.start[i];
		buf[i + 1] = (c < 0x20 || c >= 0x7f) ? '?' : (char)c;
	}
	buf[n + 1] = '\'';
	buf[n + 2] = '\0';
	return buf;
}

static bool expect(lexer *lx, const char *word, const char *where)
{
	token t = next_token(lx);
	if (token_is(t, word))
		return true;
	char buf[48];
	return fail(lx, t.line, "expected %s %s, found %s", word, where, shown(t, buf, sizeof(buf)));
}

/* A finite number in a token. */
static bool token_number(token t, double *out_value)
{
	char buf[64];
	if (t.length == 0 || t.length >= sizeof(buf))
		return false;
	memcpy(buf, t.start, t.length);
	buf[t.length] = '\0';
	char *end = NULL;
	errno = 0;
	double v = strtod(buf, &end);
	if (end != buf + t.length || errno == ERANGE || !isfinite(v) || fabs(v) > 1e30)
		return false;
	*out_value = v;
	return true;
}

static bool read_number(lexer *lx, const char *what, double *out_value)
{
	token t = next_token(lx);
	if (token_number(t, out_value))
		return true;
	char buf[48];
	return fail(lx, t.line, "%s must be a finite number, found %s", what, shown(t, buf, sizeof(buf)));
}

/* The rest of the line, trimmed, as a joint name. */
static char *read_name(lexer *lx, int keyword_line, bool *out_brace)
{
	skip_space(lx, false);
	const char *start = lx->p;
	while (lx->p < lx->end && *lx->p != '\n' && *lx->p != '\0')
		lx->p++;
	const char *stop = lx->p;
	while (stop > start && is_space(stop[-1]))
		stop--;
	*out_brace = false;
	if (stop > start && stop[-1] == '{') { /* "JOINT Chest {" on one line */
		*out_brace = true;
		stop--;
		while (stop > start && is_space(stop[-1]))
			stop--;
	}
	size_t n = (size_t)(stop - start);
	if (n == 0) {
		fail(lx, keyword_line, "a joint has no name");
		return NULL;
	}
	if (n > MAX_NAME) {
		fail(lx, keyword_line, "a joint name is longer than %d characters", MAX_NAME);
		return NULL;
	}
	char *name = malloc(n + 1);
	if (name == NULL) {
		fail(lx, keyword_line, "out of memory");
		return NULL;
	}
	memcpy(name, start, n);
	name[n] = '\0';
	return name;
}

static const char *const channel_names[BVH_MAX_CHANNELS] = {
	"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation",
};

static bool read_channels(lexer *lx, bvh_joint *j, int *channel_total)
{
	if (!expect(lx, "CHANNELS", "after the OFFSET"))
		return false;
	token t = next_token(lx);
	double count;
	char buf[48];
	if (!token_number(t, &count) || count != floor(count) || count < 0 || count > BVH_MAX_CHANNELS)
		return fail(lx, t.line, "CHANNELS needs a count from 0 to %d, found %s", BVH_MAX_CHANNELS,
		            shown(t, buf, sizeof(buf)));
	j->channel_count = (int)count;
	j->first_channel = *channel_total;
	for (int i = 0; i < j->channel_count; i++) {
		token c = next_token(lx);
		int kind = -1;
		for (int k = 0; k < BVH_MAX_CHANNELS; k++)
			if (token_is(c, channel_names[k]))
				kind = k;
		if (kind < 0)
			return fail(lx, c.line,
			            "joint '%s' declares %d channels but channel %d is %s, not a channel name",
			            j->name, j->channel_count, i + 1, shown(c, buf, sizeof(buf)));
		for (int k = 0; k < i; k++)
			if ((int)j->channels[k] == kind)
				return fail(lx, c.line, "joint '%s' lists %s twice", j->name, channel_names[kind]);
		j->channels[i] = (bvh_channel)kind;
	}
	*channel_total += j->channel_count;
	return true;
}

typedef struct joint_list {
	bvh_joint *joints;
	int count, capacity;
} joint_list;

static bvh_joint *add_joint(lexer *lx, joint_list *list, int line)
{
	if (list->count >= MAX_JOINTS) {
		fail(lx, line, "more than %d joints", MAX_JOINTS);
		return NULL;
	}
	if (list->count == list->capacity) {
		int capacity = list->capacity ? list->capacity * 2 : 64;
		bvh_joint *grown = realloc(list->joints, (size_t)capacity * sizeof(*grown));
		if (grown == NULL) {
			fail(lx, line, "out of memory");
			return NULL;
		}
		list->joints = grown;
		list->capacity = capacity;
	}
	bvh_joint *j = &list->joints[list->count++];
	memset(j, 0, sizeof(*j));
	j->line = line;
	return j;
}

/* One ROOT/JOINT/End Site header: name, brace, OFFSET, CHANNELS. */
static bool read_joint_header(lexer *lx, joint_list *list, int parent, bool end_site, int line,
                              int *channel_total)
{
	bvh_joint *j = add_joint(lx, list, line);
	if (j == NULL)
		return false;
	j->parent = parent;
	j->end_site = end_site;
	bool brace = false;
	if (end_site) {
		const char *parent_name = list->joints[parent].name;
		size_t n = strlen(parent_name) + sizeof("/End Site");
		j->name = malloc(n);
		if (j->name == NULL)
			return fail(lx, line, "out of memory");
		snprintf(j->name, n, "%s/End Site", parent_name);
		token after = next_token(lx);
		if (token_is(after, "{")) {
			brace = true;
		} else {
			lx->p = after.start; /* let expect() below report it */
			lx->line = after.line;
		}
	} else {
		j->name = read_name(lx, line, &brace);
		if (j->name == NULL)
			return false;
		for (int i = 0; i < list->count - 1; i++)
			if (!list->joints[i].end_site && strcmp(list->joints[i].name, j->name) == 0)
				return fail(lx, line, "a second joint named '%s' (the first is on line %d)",
				            j->name, list->joints[i].line);
	}
	if (!brace && !expect(lx, "{", "after the joint name"))
		return false;
	if (!expect(lx, "OFFSET", "at the start of a joint"))
		return false;
	for (int a = 0; a < 3; a++) {
		double v = 0.0;
		if (!read_number(lx, "an OFFSET value", &v))
			return false;
		j->offset[a] = (float)v;
	}
	if (!end_site && !read_channels(lx, j, channel_total))
		return false;
	return true;
}

static bool read_hierarchy(lexer *lx, joint_list *list, int *out_channels)
{
	if (lx->end - lx->p >= 3 && memcmp(lx->p, "\xEF\xBB\xBF", 3) == 0)
		lx->p += 3; /* UTF-8 byte order mark */
	if (!expect(lx, "HIERARCHY", "at the start of the file"))
		return false;
	int channels = 0;
	int current = -1; /* innermost open joint */
	char buf[48];
	for (;;) {
		token t = next_token(lx);
		if (current < 0) {
			if (token_is(t, "ROOT")) {
				if (!read_joint_header(lx, list, -1, false, t.line, &channels))
					return false;
				current = list->count - 1;
				continue;
			}
			if (token_is(t, "MOTION") && list->count > 0)
				break;
			if (t.length == 0)
				return fail(lx, t.line, list->count ? "the file ends before MOTION"
				                                    : "the file ends before any ROOT joint");
			return fail(lx, t.line, "expected %s, found %s", list->count ? "ROOT or MOTION" : "ROOT",
			            shown(t, buf, sizeof(buf)));
		}
		bvh_joint *open = &list->joints[current];
		if (t.length == 0)
			return fail(lx, t.line, "the file ends inside %s '%s' (opened on line %d)",
			            open->end_site ? "end site" : "joint", open->name, open->line);
		if (token_is(t, "}")) {
			current = open->parent;
			continue;
		}
		if (open->end_site)
			return fail(lx, t.line, "expected } to close '%s', found %s", open->name,
			            shown(t, buf, sizeof(buf)));
		if (token_is(t, "JOINT")) {
			if (!read_joint_header(lx, list, current, false, t.line, &channels))
				return false;
			current = list->count - 1;
		} else if (token_is(t, "End")) {
			if (!expect(lx, "Site", "after End"))
				return false;
			if (!read_joint_header(lx, list, current, true, t.line, &channels))
				return false;
			current = list->count - 1;
		} else {
			return fail(lx, t.line, "expected JOINT, End Site or } in joint '%s', found %s",
			            open->name, shown(t, buf, sizeof(buf)));
		}
	}
	*out_channels = channels;
	return true;
}

static bool read_motion(lexer *lx, bvh_file *f)
{
	char buf[48];
	if (!expect(lx, "Frames:", "after MOTION"))
		return false;
	token t = next_token(lx);
	double frames;
	if (!token_number(t, &frames) || frames != floor(frames) || frames < 1 || frames > 1e7)
		return fail(lx, t.line, "Frames: needs a whole number of frames from 1, found %s",
		            shown(t, buf, sizeof(buf)));
	if (!expect(lx, "Frame", "after the frame count") || !expect(lx, "Time:", "after Frame"))
		return false;
	double frame_time;
	t = next_token(lx);
	if (!token_number(t, &frame_time) || !(frame_time > 0.0) || frame_time > 10.0)
		return fail(lx, t.line, "Frame Time: needs seconds per frame (0 to 10), found %s",
		            shown(t, buf, sizeof(buf)));
	if (f->channel_count == 0)
		return fail(lx, t.line, "the hierarchy declares no channels, so there is no motion");
	f->declared_frame_count = (int)frames;
	f->frame_time = frame_time;
	if ((size_t)f->declared_frame_count * (size_t)f->channel_count > MAX_VALUES)
		return fail(lx, t.line, "%d frames of %d channels is too much motion",
		            f->declared_frame_count, f->channel_count);

	size_t capacity = 0;
	int frame = 0;
	skip_space(lx, false);
	if (lx->p < lx->end && *lx->p == '\n') {
		lx->p++;
		lx->line++;
	}
	for (;;) {
		/* blank lines between frames are allowed; rows past the declared
		 * count (some exporters write one more) are kept */
		skip_space(lx, true);
		bool at_end = lx->p >= lx->end || *lx->p == '\0';
		if (at_end && frame < f->declared_frame_count)
			return fail(lx, lx->line, "the file ends after %d of the %d frames that Frames: declares",
			            frame, f->declared_frame_count);
		if (at_end)
			break;
		if ((size_t)(frame + 1) * (size_t)f->channel_count > MAX_VALUES)
			return fail(lx, lx->line, "more than %u motion values", MAX_VALUES);
		size_t need = (size_t)(frame + 1) * (size_t)f->channel_count;
		if (need > capacity) {
			size_t grown_capacity = capacity ? capacity * 2 : (size_t)f->channel_count * 256;
			while (grown_capacity < need)
				grown_capacity *= 2;
			float *grown = realloc(f->motion, grown_capacity * sizeof(float));
			if (grown == NULL)
				return fail(lx, lx->line, "out of memory for the motion");
			f->motion = grown;
			capacity = grown_capacity;
		}
		float *row = f->motion + (size_t)frame * (size_t)f->channel_count;
		int line = lx->line, count = 0;
		for (;;) {
			skip_space(lx, false);
			if (lx->p >= lx->end || *lx->p == '\n' || *lx->p == '\0')
				break;
			token v = next_token(lx);
			double value;
			if (!token_number(v, &value))
				return fail(lx, line, "frame %d, value %d: %s is not a finite number", frame,
				            count + 1, shown(v, buf, sizeof(buf)));
			if (count < f->channel_count)
				row[count] = (float)value;
			count++;
		}
		if (count != f->channel_count)
			return fail(lx, line, "frame %d has %d values but the hierarchy declares %d channels",
			            frame, count, f->channel_count);
		frame++;
	}
	f->frame_count = frame;
	return true;
}

bool bvh_parse(const char *text, size_t length, bvh_file *out_file, char *err, size_t err_size)
{
	memset(out_file, 0, sizeof(*out_file));
	lexer lx = {text, text + length, 1, err, err_size, false};
	joint_list list = {0};
	int channels = 0;
	bool ok = read_hierarchy(&lx, &list, &channels);
	out_file->joints = list.joints;
	out_file->joint_count = list.count;
	out_file->channel_count = channels;
	ok = ok && read_motion(&lx, out_file);
	if (!ok)
		bvh_file_fini(out_file);
	return ok;
}

bool bvh_load(const char *path, bvh_file *out_file, char *err, size_t err_size)
{
	memset(out_file, 0, sizeof(*out_file));
	FILE *f = fopen(path, "rb");
	if (f == NULL) {
		snprintf(err, err_size, "%s: %s", path, strerror(errno));
		return false;
	}
	char *text = NULL;
	size_t length = 0, capacity = 0;
	bool ok = true;
	for (;;) {
		if (length + 65536 > capacity) {
			capacity = capacity ? capacity * 2 : 1 << 20;
			char *grown = realloc(text, capacity);
			if (grown == NULL) {
				ok = false;
				snprintf(err, err_size, "%s: out of memory", path);
				break;
			}
			text = grown;
		}
		size_t n = fread(text + length, 1, capacity - length, f);
		length += n;
		if (n == 0) {
			if (ferror(f)) {
				ok = false;
				snprintf(err, err_size, "%s: read error: %s", path, strerror(errno));
			}
			break;
		}
	}
	fclose(f);
	if (ok) {
		char message[BVH_ERR_SIZE];
		ok = bvh_parse(text, length, out_file, message, sizeof(message));
		if (!ok)
			snprintf(err, err_size, "%s: %s", path, message);
	}
	free(text);
	return ok;
}

void bvh_file_fini(bvh_file *file)
{
	if (file == NULL)
		return;
	for (int i = 0; i < file->joint_count; i++)
		free(file->joints[i].name);
	free(file->joints);
	free(file->motion);
	memset(file, 0, sizeof(*file));
}

int bvh_find_joint(const bvh_file *file, const char *name)
{
	for (int i = 0; i < file->joint_count; i++)
		if (!file->joints[i].end_site && strcmp(file->joints[i].name, name) == 0)
			return i;
	return -1;
}

/* BVH motion capture files: the hierarchy (joints, offsets, channels) and the
 * motion (one row of channel values per frame), as written in the file.
 * Offsets and positions are in the file's units, rotations in degrees. */
#ifndef EMBODY_BVH_PARSE_H
#define EMBODY_BVH_PARSE_H

#include <stdbool.h>
#include <stddef.h>

#include <cglm/types.h>

#define BVH_ERR_SIZE 256
#define BVH_MAX_CHANNELS 6

typedef enum bvh_channel {
	BVH_X_POSITION = 0,
	BVH_Y_POSITION,
	BVH_Z_POSITION,
	BVH_X_ROTATION,
	BVH_Y_ROTATION,
	BVH_Z_ROTATION,
} bvh_channel;

/* A joint or an end site. Parents come before children. */
typedef struct bvh_joint {
	char *name;          /* "End Site" names are "<parent>/End Site" (heap, owned) */
	int parent;          /* -1 for a root */
	bool end_site;
	vec3 offset;         /* from the parent, in the parent's frame */
	int channel_count;
	bvh_channel channels[BVH_MAX_CHANNELS]; /* in the file's order */
	int first_channel;   /* index of channels[0] in a frame's values */
	int line;            /* where the joint is declared */
} bvh_joint;

typedef struct bvh_file {
	int joint_count;
	bvh_joint *joints;   /* heap, owned */
	int channel_count;   /* values per frame */
	int frame_count;     /* frame rows read */
	int declared_frame_count; /* what "Frames:" said; fewer rows is an error, more are kept */
	double frame_time;   /* seconds */
	float *motion;       /* frame_count * channel_count values (heap, owned) */
} bvh_file;

/* Parses a whole file's text. On failure *out_file is left empty (nothing to
 * free) and `err` says what was wrong and on which line. */
bool bvh_parse(const char *text, size_t length, bvh_file *out_file, char *err, size_t err_size);
bool bvh_load(const char *path, bvh_file *out_file, char *err, size_t err_size);
void bvh_file_fini(bvh_file *file);

/* Values of one frame (channel_count floats). */
static inline const float *bvh_frame_values(const bvh_file *file, int frame)
{
	return file->motion + (size_t)frame * (size_t)file->channel_count;
}

/* Index of the joint (not end site) named `name`, compared exactly; -1 if none. */
int bvh_find_joint(const bvh_file *file, const char *name);

#endif

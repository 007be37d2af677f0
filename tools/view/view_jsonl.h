/* Reads avatar frames from JSON lines: one object per line with a "joints"
 * array of {"name", "position": [x,y,z], "orientation": [x,y,z,w], "flags"}
 * (orientation and flags optional), and optionally "frame", "time" (XrTime
 * ns), "calibration_state" and "active" (embody-dump), or "avatar":
 * {"calibration", "active"} (embody-client --avatar). Lines without
 * "joints", or with "joints": null, are skipped; anything else malformed is
 * an error naming the line and the problem. */
#ifndef EBT_VIEW_JSONL_H
#define EBT_VIEW_JSONL_H

#include <stddef.h>

#include "view_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ebt_view_line {
	EBT_VIEW_LINE_FRAME = 0,
	EBT_VIEW_LINE_SKIPPED, /* valid JSON without "joints", or a blank line */
	EBT_VIEW_LINE_ERROR,
} ebt_view_line;

ebt_view_line ebt_view_parse_line(const char *text, size_t length, ebt_view_frame *out_frame,
	char *out_error, size_t error_size);

/* All frames of a file ("-" is stdin); free() *out_frames. False with a
 * message ("trace.jsonl:12: joint 3 has no position") on the first bad line. */
bool ebt_view_read_file(const char *path, ebt_view_frame **out_frames, size_t *out_count,
	char *out_error, size_t error_size);

#ifdef __cplusplus
}
#endif

#endif

/* embody traces: a recorded or synthesised session held in memory, and its
 * JSON form (docs/trace-format.md). All poses are in the trace's tracking
 * space ("stage": floor-level origin, +Y up, metres); P_stage_view is the
 * headset, P_stage_grip / P_stage_aim the controllers, and the optional truth
 * is P_stage_joint for the solver's joints (EB_JOINT_*, named by
 * eb_joint_name). Functions that can fail return false (or NULL) and write a
 * one-line message naming the frame and field into `err` (may be NULL). */
#ifndef EMBODY_TRACE_H
#define EMBODY_TRACE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <embody/avatar.h>

#ifdef __cplusplus
extern "C" {
#endif

#define EBT_TRACE_FORMAT "embody-trace"
#define EBT_TRACE_VERSION 1
#define EBT_ERR_SIZE 256

typedef struct ebt_tracked_pose {
	eb_pose pose;
	bool valid;
} ebt_tracked_pose;

/* One hand's buttons. In JSON the right hand names primary/secondary "a"/"b",
 * the left hand "x"/"y"; "menu" exists on the left hand only (the right
 * hand's menu is always false). Values are 0..1. */
typedef struct ebt_buttons {
	bool primary;   /* A (right) or X (left) */
	bool secondary; /* B (right) or Y (left) */
	bool menu;      /* left only */
	float trigger;
	bool trigger_click;
	float squeeze;
	bool squeeze_click;
} ebt_buttons;

typedef struct ebt_hand {
	ebt_tracked_pose grip; /* P_stage_grip */
	ebt_tracked_pose aim;  /* P_stage_aim */
	ebt_buttons buttons;
} ebt_hand;

typedef struct ebt_frame {
	double time;                       /* seconds, strictly increasing */
	ebt_tracked_pose head;             /* P_stage_view */
	ebt_hand hands[EB_SIDE_COUNT];     /* EB_SIDE_LEFT, EB_SIDE_RIGHT */
	uint32_t truth_mask;               /* bit (1u << joint) set: truth[joint] present */
	eb_pose truth[EB_JOINT_COUNT];     /* P_stage_joint from motion capture */
} ebt_frame;

typedef struct ebt_trace {
	int version;          /* EBT_TRACE_VERSION when read */
	double frame_rate;    /* nominal frames per second, > 0 */
	char *source;         /* where the data came from (heap, owned) */
	char *licence;        /* licence of the source data (heap, owned) */
	char *description;    /* optional, may be NULL (heap, owned) */
	size_t frame_count;
	size_t frame_capacity;
	ebt_frame *frames;    /* heap, owned */
} ebt_trace;

/* Identity poses, everything invalid, buttons released, no truth. */
void ebt_frame_init(ebt_frame *out_frame);

/* An empty trace; strings are copied (description may be NULL). */
bool ebt_trace_init(ebt_trace *out_trace, double frame_rate, const char *source,
                    const char *licence, const char *description);
void ebt_trace_fini(ebt_trace *trace);

/* Copies the frame in. Fails (and appends nothing) if its time is not after
 * the last frame's, or it holds NaN/infinite values. */
bool ebt_trace_append(ebt_trace *trace, const ebt_frame *frame, char *err, size_t err_size);

/* Checks everything the reader checks (header, finite values, unit
 * quaternions, button ranges, strictly increasing time). */
bool ebt_trace_validate(const ebt_trace *trace, char *err, size_t err_size);

/* Reading: on failure *out_trace is left zeroed (nothing to free). */
bool ebt_trace_parse(const char *json, size_t length, ebt_trace *out_trace, char *err,
                     size_t err_size);
bool ebt_trace_read_file(const char *path, ebt_trace *out_trace, char *err, size_t err_size);

/* Writing: the JSON text (free() it), or a file written to a temporary name
 * and renamed, so a failed write never leaves a truncated trace behind. */
char *ebt_trace_to_json(const ebt_trace *trace, char *err, size_t err_size);
bool ebt_trace_write_file(const char *path, const ebt_trace *trace, char *err, size_t err_size);

/* The state at any time: positions lerped and rotations slerped between the
 * two neighbouring frames where both are valid, otherwise (and for buttons,
 * validity and the truth mask) the state of the latest frame at or before
 * `time`. Clamped to the first/last frame outside the trace; an empty trace
 * gives ebt_frame_init's frame (nothing valid). Allocates nothing. */
void ebt_trace_sample(const ebt_trace *trace, double time, ebt_frame *out_frame);

/* Index of the latest frame with time <= `time` (0 before the first). */
size_t ebt_trace_frame_at(const ebt_trace *trace, double time);

/* Duration from the first to the last frame's time, seconds. */
double ebt_trace_duration(const ebt_trace *trace);

/* The frame as the solver's input, as the layer reads it: head and grip
 * poses with their validity, and every button the solver knows (right A/B
 * are primary/secondary, left X/Y likewise, left menu, both trigger clicks). */
void ebt_frame_to_input(const ebt_frame *frame, eb_input *out_input);

#ifdef __cplusplus
}
#endif

#endif

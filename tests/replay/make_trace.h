/* The synthetic trace of the replay tests (make_trace.c). */
#ifndef EMBODY_TESTS_MAKE_TRACE_H
#define EMBODY_TESTS_MAKE_TRACE_H

#include "trace.h"

#define MAKE_TRACE_START 0.25

void make_trace_frame(int i, double rate, ebt_frame *out_frame);
bool make_trace(int frames, double rate, ebt_trace *out_trace);

/* make_trace() written to a new file named from `path_template` (mkstemp's
 * "XXXXXX" is replaced in place); the frames stay in *out_trace unless it is
 * NULL. */
bool make_trace_file(char *path_template, int frames, double rate, ebt_trace *out_trace);

/* make_trace_file(), and the replay runtime pointed at it: played once, as
 * fast as the application asks for frames, with the trace's own controller. */
bool make_trace_replayed(char *path_template, int frames, double rate, ebt_trace *out_trace);

/* Undoes make_trace_file(): the file removed, the frames (if any) freed. */
void make_trace_remove(const char *path, ebt_trace *trace);

#endif

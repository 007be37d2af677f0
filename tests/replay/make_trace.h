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

/* Points the replay runtime at the trace in `path`: played once, as fast as
 * the application asks for frames, with the trace's own controller. */
void make_trace_replay_env(const char *path);

#endif

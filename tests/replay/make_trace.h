/* The synthetic trace of the replay tests (make_trace.c). */
#ifndef EMBODY_TESTS_MAKE_TRACE_H
#define EMBODY_TESTS_MAKE_TRACE_H

#include "trace.h"

#define MAKE_TRACE_START 0.25

void make_trace_frame(int i, double rate, ebt_frame *out_frame);
bool make_trace(int frames, double rate, ebt_trace *out_trace);

#endif

/* Waiting for a block to appear, as embody-dump and embody-view do with
 * --wait: open it, retrying every 10 ms while it is not there yet. */
#ifndef EBT_SHM_WAIT_H
#define EBT_SHM_WAIT_H

#include <signal.h>
#include <stdbool.h>

#include "shm_reader.h"

typedef struct ebt_shm_wait {
	const char *prefix;            /* NULL: the default */
	long pid;                      /* > 0: that process's block; otherwise the newest */
	double deadline;               /* ebt_shm_clock_seconds() after which it stops retrying */
	bool past_gone_writers;        /* newest only: a block whose writer is gone is waited past too */
	volatile sig_atomic_t *stop;   /* stops retrying once non-zero (set by a signal); may be NULL */
} ebt_shm_wait;

/* Monotonic seconds. */
double ebt_shm_clock_seconds(void);
void ebt_shm_sleep_ms(double ms);

ebt_shm_status ebt_shm_reader_open_waiting(const ebt_shm_wait *wait, ebt_shm_reader **out_reader,
	ebt_shm_error *out_error);

#endif

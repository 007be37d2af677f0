/* embody-eval's --json output (cJSON): one run is
 * {"solver", "estimator", "oracle", "true_torso", "overall": {"elbow_cm":
 *  {"mean", "median", "p95", "max", "count"}, ..., "reachable_share",
 *  "wrist_within_5mm_share", "jitter", "lag_ms", "yaw_lag_ms"}, "clips": [{"clip", "frames", "calibrated", "body": {...},
 *  the same measures}]}; several runs are {"runs": [run, ...]}. */
#ifndef EMBODY_EVAL_JSON_H
#define EMBODY_EVAL_JSON_H

#include <stdbool.h>
#include <stddef.h>

#include "eval_run.h"

typedef struct ebt_eval_run_set {
	ebt_eval_setup setup;
	ebt_eval_result *results;  /* one per clip */
	ebt_eval_summary overall;
} ebt_eval_run_set;

/* The JSON text (free() it), or NULL when out of memory. */
char *ebt_eval_json(const ebt_eval_run_set *runs, size_t run_count, const ebt_eval_clip *clips,
                    size_t clip_count);

#endif

#include "eval_json.h"

#include <cjson/cJSON.h>

#include "solver_options.h"

static bool add_number(cJSON *o, const char *key, double v)
{
	return cJSON_AddNumberToObject(o, key, v) != NULL;
}

static bool add_summary(cJSON *o, const ebt_eval_summary *s)
{
	bool ok = true;
	for (int m = 0; m < EBT_EVAL_METRIC_COUNT; m++) {
		const ebt_eval_stats *st = &s->stats[m];
		cJSON *j = cJSON_AddObjectToObject(o, ebt_eval_metric_key((ebt_eval_metric)m));
		ok = ok && j != NULL && add_number(j, "mean", st->mean) && add_number(j, "median", st->median) &&
		     add_number(j, "p95", st->p95) && add_number(j, "max", st->max) &&
		     add_number(j, "count", (double)st->count);
	}
	ok = ok && add_number(o, "reachable_share", s->reachable_share) &&
	     add_number(o, "wrist_within_5mm_share", s->wrist_within_5mm) && add_number(o, "jitter", s->jitter);
	ok = ok && (s->has_lag ? add_number(o, "lag_ms", s->lag_ms) : cJSON_AddNullToObject(o, "lag_ms") != NULL);
	ok = ok && (s->has_yaw_lag ? add_number(o, "yaw_lag_ms", s->yaw_lag_ms)
	                           : cJSON_AddNullToObject(o, "yaw_lag_ms") != NULL);
	return ok;
}

static cJSON *run_json(const ebt_eval_run_set *run, const ebt_eval_clip *clips, size_t clip_count)
{
	cJSON *o = cJSON_CreateObject();
	const ebt_eval_setup *s = &run->setup;
	bool ok = o != NULL &&
	          cJSON_AddStringToObject(o, "solver", ebt_eval_arms_name(s->arms, s->config.arm_solver)) &&
	          cJSON_AddStringToObject(o, "estimator", ebt_estimator_name(s->config.forward)) &&
	          cJSON_AddBoolToObject(o, "oracle", s->oracle) &&
	          cJSON_AddBoolToObject(o, "true_torso", s->true_torso);
	cJSON *overall = ok ? cJSON_AddObjectToObject(o, "overall") : NULL;
	ok = ok && overall != NULL && add_summary(overall, &run->overall);
	cJSON *list = ok ? cJSON_AddArrayToObject(o, "clips") : NULL;
	ok = ok && list != NULL;
	for (size_t c = 0; ok && c < clip_count; c++) {
		const ebt_eval_result *r = &run->results[c];
		cJSON *clip = cJSON_CreateObject();
		ok = clip != NULL && cJSON_AddItemToArray(list, clip);
		ok = ok && cJSON_AddStringToObject(clip, "clip", clips[c].name) &&
		     add_number(clip, "frames", (double)r->frames) &&
		     cJSON_AddBoolToObject(clip, "calibrated", r->calibrated);
		cJSON *body = ok ? cJSON_AddObjectToObject(clip, "body") : NULL;
		ok = ok && body != NULL && add_number(body, "height", r->body.height) &&
		     add_number(body, "arm_span", r->body.arm_span) && add_summary(clip, &r->summary);
	}
	if (!ok) {
		cJSON_Delete(o);
		return NULL;
	}
	return o;
}

char *ebt_eval_json(const ebt_eval_run_set *runs, size_t run_count, const ebt_eval_clip *clips,
                    size_t clip_count)
{
	cJSON *root = NULL;
	if (run_count == 1) {
		root = run_json(&runs[0], clips, clip_count);
	} else {
		root = cJSON_CreateObject();
		cJSON *list = root != NULL ? cJSON_AddArrayToObject(root, "runs") : NULL;
		bool ok = list != NULL;
		for (size_t i = 0; ok && i < run_count; i++) {
			cJSON *r = run_json(&runs[i], clips, clip_count);
			ok = r != NULL && cJSON_AddItemToArray(list, r);
			if (r != NULL && !ok)
				cJSON_Delete(r);
		}
		if (!ok) {
			cJSON_Delete(root);
			root = NULL;
		}
	}
	if (root == NULL)
		return NULL;
	char *text = cJSON_Print(root);
	cJSON_Delete(root);
	return text;
}

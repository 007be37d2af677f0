/* Writes a synthetic trace with known motion and button presses, for the
 * replay tests: make_trace OUT.json [--frames N] [--rate HZ]. Frame i is at
 * 0.25 + i / rate seconds; what each frame holds is make_trace_frame(). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cglm/quat.h>

#include "make_trace.h"

void make_trace_frame(int i, double rate, ebt_frame *out_frame)
{
	ebt_frame *f = out_frame;
	ebt_frame_init(f);
	double t = MAKE_TRACE_START + i / rate;
	float s = (float)sin(t), c2 = (float)cos(2.0 * t);
	f->time = t;
	f->head.valid = true;
	glm_vec3_copy((vec3){0.1f * s, 1.65f + 0.02f * c2, -0.05f * (float)t}, f->head.pose.position);
	versor yaw, pitch;
	glm_quatv(yaw, 0.5f * s, (vec3){0, 1, 0});
	glm_quatv(pitch, 0.1f + 0.05f * c2, (vec3){1, 0, 0});
	glm_quat_mul(yaw, pitch, f->head.pose.orientation);
	for (int h = 0; h < EB_SIDE_COUNT; h++) {
		float side = h == EB_SIDE_LEFT ? -1.0f : 1.0f;
		ebt_hand *hand = &f->hands[h];
		hand->grip.valid = true;
		glm_vec3_copy((vec3){side * (0.3f + 0.1f * (float)sin(3.0 * t)), 1.1f + 0.2f * s,
		                     -0.3f - 0.1f * c2},
		              hand->grip.pose.position);
		glm_quatv(hand->grip.pose.orientation, side * (0.3f + 0.4f * s), (vec3){0.6f, 0.0f, 0.8f});
		hand->aim.valid = true;
		glm_vec3_copy(hand->grip.pose.position, hand->aim.pose.position);
		hand->aim.pose.position[2] -= 0.05f;
		versor tilt;
		glm_quatv(tilt, -0.7f, (vec3){1, 0, 0});
		glm_quat_mul(hand->grip.pose.orientation, tilt, hand->aim.pose.orientation);
		ebt_buttons *b = &hand->buttons;
		b->trigger = (float)((i * (h + 1)) % 11) / 10.0f;
		b->trigger_click = b->trigger >= 0.8f;
		b->squeeze = (i / 7) % 2 ? 1.0f : 0.25f * (float)h;
		b->squeeze_click = b->squeeze >= 0.9f;
	}
	ebt_buttons *left = &f->hands[EB_SIDE_LEFT].buttons;
	ebt_buttons *right = &f->hands[EB_SIDE_RIGHT].buttons;
	right->primary = i >= 10 && i < 20;
	right->secondary = i >= 30 && i < 35;
	left->primary = i >= 15 && i < 25;
	left->secondary = i >= 40 && i < 45;
	left->menu = i >= 50 && i < 52;
	/* tracking lost for a moment */
	f->hands[EB_SIDE_LEFT].grip.valid = !(i >= 60 && i < 63);
	f->hands[EB_SIDE_RIGHT].aim.valid = !(i >= 70 && i < 72);
	f->head.valid = !(i >= 80 && i < 82);
	f->truth_mask = 1u << EB_JOINT_HEAD;
	f->truth[EB_JOINT_HEAD] = f->head.pose;
}

bool make_trace(int frames, double rate, ebt_trace *out_trace)
{
	char err[EBT_ERR_SIZE];
	if (!ebt_trace_init(out_trace, rate, "tests/replay/make_trace.c (synthetic)",
	                    "CC0-1.0", "synthetic motion and button presses for the replay tests"))
		return false;
	for (int i = 0; i < frames; i++) {
		ebt_frame f;
		make_trace_frame(i, rate, &f);
		if (!ebt_trace_append(out_trace, &f, err, sizeof(err))) {
			fprintf(stderr, "make_trace: %s\n", err);
			ebt_trace_fini(out_trace);
			return false;
		}
	}
	return true;
}

bool make_trace_file(char *path_template, int frames, double rate, ebt_trace *out_trace)
{
	int fd = mkstemp(path_template);
	if (fd < 0)
		return false;
	close(fd);
	ebt_trace trace;
	if (!make_trace(frames, rate, &trace))
		return false;
	char err[EBT_ERR_SIZE];
	bool ok = ebt_trace_write_file(path_template, &trace, err, sizeof(err));
	if (!ok)
		fprintf(stderr, "make_trace: %s\n", err);
	if (ok && out_trace != NULL)
		*out_trace = trace;
	else
		ebt_trace_fini(&trace);
	return ok;
}

bool make_trace_replayed(char *path_template, int frames, double rate, ebt_trace *out_trace)
{
	if (!make_trace_file(path_template, frames, rate, out_trace))
		return false;
	setenv("EMBODY_REPLAY_TRACE", path_template, 1);
	setenv("EMBODY_REPLAY_FAST", "1", 1);
	unsetenv("EMBODY_REPLAY_LOOP");
	unsetenv("EMBODY_REPLAY_CONTROLLER");
	return true;
}

void make_trace_remove(const char *path, ebt_trace *trace)
{
	remove(path);
	if (trace != NULL)
		ebt_trace_fini(trace);
}

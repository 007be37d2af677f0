/* layer-bench: what the layer costs an application per frame. One process
 * runs the same frame loop on the replay runtime (fast mode) without the
 * layer and with it, alternating for several rounds; with the layer the app
 * also reads the avatar every frame (xrLocateAvatarJointsEMBODYX in STAGE),
 * so the figure includes the solver step and the layer's extra runtime calls.
 * Time is the CPU time of the application's thread (the profile-saving
 * thread is not the application's cost). Prints the per-round figures, the medians, and last
 * layer_overhead_us_per_frame=<N>. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "stack_app.h"

#define LAYER "XR_APILAYER_NOVENDOR_embody"
#define MAX_ROUNDS 64

/* CPU time of the application's thread: on a shared machine wall time mostly
 * measures the other processes. */
static double now_us(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return (double)ts.tv_sec * 1e6 + (double)ts.tv_nsec * 1e-3;
}

/* Microseconds per frame of one session of `frames` frames. */
static double run(bool layer, int frames)
{
	setenv("XR_ENABLE_API_LAYERS", layer ? LAYER : "", 1);
	stack_app app = {0};
	if (XR_FAILED(stack_app_open(&app, layer, "/interaction_profiles/oculus/touch_controller"))) {
		fprintf(stderr, "layer-bench: cannot start a session (%s the layer)\n", layer ? "with" : "without");
		exit(1);
	}
	XrAvatarJointLocationEMBODYX joints[XR_AVATAR_JOINT_COUNT_EMBODYX];
	int active = 0;
	double start = now_us();
	for (int i = 0; i < frames; i++) {
		if (!stack_app_frame(&app)) {
			fprintf(stderr, "layer-bench: the session ended after %d frames\n", i);
			exit(1);
		}
		XrSpaceLocation location = {.type = XR_TYPE_SPACE_LOCATION};
		xrLocateSpace(app.view, app.stage, app.display_time, &location);
		for (int side = 0; side < 2; side++)
			xrLocateSpace(app.grip_space[side], app.stage, app.display_time, &location);
		if (layer) {
			XrAvatarJointsLocateInfoEMBODYX info = {.type = XR_TYPE_AVATAR_JOINTS_LOCATE_INFO_EMBODYX,
			                                        .baseSpace = app.stage, .time = app.display_time};
			XrAvatarJointLocationsEMBODYX locations = {.type = XR_TYPE_AVATAR_JOINT_LOCATIONS_EMBODYX,
			                                           .jointCount = XR_AVATAR_JOINT_COUNT_EMBODYX,
			                                           .jointLocations = joints};
			app.locate_joints(app.tracker, &info, &locations);
			active += locations.isActive;
		}
	}
	double elapsed = now_us() - start;
	stack_app_close(&app);
	if (layer && active < frames / 2) {
		fprintf(stderr, "layer-bench: the avatar was active in only %d of %d frames\n", active, frames);
		exit(1);
	}
	return elapsed / frames;
}

static int compare_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double median(double *values, int n)
{
	qsort(values, (size_t)n, sizeof(*values), compare_double);
	return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

int main(int argc, char **argv)
{
	const char *runtime = NULL, *layers = NULL, *trace = NULL;
	int frames = 5000, rounds = 7;
	for (int i = 1; i + 1 < argc; i += 2) {
		if (strcmp(argv[i], "--runtime") == 0)
			runtime = argv[i + 1];
		else if (strcmp(argv[i], "--layers") == 0)
			layers = argv[i + 1];
		else if (strcmp(argv[i], "--trace") == 0)
			trace = argv[i + 1];
		else if (strcmp(argv[i], "--frames") == 0)
			frames = atoi(argv[i + 1]);
		else if (strcmp(argv[i], "--rounds") == 0)
			rounds = atoi(argv[i + 1]);
		else
			runtime = NULL, i = argc;
	}
	if (!runtime || !layers || !trace || frames < 1 || rounds < 1 || rounds > MAX_ROUNDS) {
		fprintf(stderr, "usage: layer-bench --runtime RUNTIME.json --layers MANIFEST_DIR --trace TRACE.json\n"
		                "                   [--frames N (5000)] [--rounds R (7, at most %d)]\n",
		        MAX_ROUNDS);
		return 2;
	}
	/* Calibrations in the trace save a profile: never over the user's. */
	char state_dir[] = "/tmp/layer-bench-XXXXXX";
	if (!mkdtemp(state_dir)) {
		perror("layer-bench: mkdtemp");
		return 1;
	}
	setenv("XDG_STATE_HOME", state_dir, 1);
	setenv("XDG_CONFIG_HOME", state_dir, 1);
	unsetenv("EMBODY_CONFIG");
	setenv("XR_RUNTIME_JSON", runtime, 1);
	setenv("XR_API_LAYER_PATH", layers, 1);
	setenv("EMBODY_REPLAY_TRACE", trace, 1);
	setenv("EMBODY_REPLAY_FAST", "1", 1);
	setenv("EMBODY_REPLAY_LOOP", "1", 1);
	setenv("EMBODY_REPLAY_CONTROLLER", "touch", 1);
	double without[MAX_ROUNDS], with[MAX_ROUNDS], overhead[MAX_ROUNDS];
	run(false, frames / 10 + 1); /* warm the caches and the loader */
	run(true, frames / 10 + 1);
	for (int r = 0; r < rounds; r++) {
		without[r] = run(false, frames);
		with[r] = run(true, frames);
		overhead[r] = with[r] - without[r];
		printf("round=%d without_us_per_frame=%.3f with_us_per_frame=%.3f\n", r, without[r], with[r]);
	}
	printf("frames_per_round=%d rounds=%d\n", frames, rounds);
	printf("without_us_per_frame=%.3f\n", median(without, rounds));
	printf("with_us_per_frame=%.3f\n", median(with, rounds));
	printf("layer_overhead_us_per_frame=%.3f\n", median(overhead, rounds));
	char command[64];
	snprintf(command, sizeof(command), "rm -rf '%s'", state_dir);
	return system(command) == 0 ? 0 : 1;
}

/* embody-demo: plays the scripted motion through the solver and prints the
 * joint positions once per second of motion. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "embody/avatar.h"
#include "scripted_motion.h"
#include "solver_options.h"

int
main(int argc, char **argv)
{
	eb_config config;
	eb_config_init_default(&config);
	double seconds = EBT_MOTION_SECONDS;
	float rate = 90.0f;
	for (int i = 1; i < argc; i++) {
		int used = ebt_parse_solver_option(argc, argv, i, &config);
		if (used < 0)
			return 2;
		if (used > 0) {
			i += used - 1;
		} else if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
			seconds = atof(argv[++i]);
		} else if (strcmp(argv[i], "--rate") == 0 && i + 1 < argc) {
			rate = (float)atof(argv[++i]);
		} else {
			fprintf(stderr,
			        "usage: %s [--solver two_bone|ccd|fabrik] [--estimator history|slerp]"
			        " [--seconds S] [--rate HZ]\n",
			        argv[0]);
			return strcmp(argv[i], "--help") == 0 ? 0 : 2;
		}
	}
	if (!(rate >= 10.0f && rate <= 1000.0f) || !(seconds > 0.0 && seconds <= 3600.0)) {
		fprintf(stderr, "embody-demo: --rate must be 10..1000 Hz and --seconds 0..3600\n");
		return 2;
	}

	eb_avatar *avatar = eb_avatar_create(&config, NULL);
	if (avatar == NULL) {
		fprintf(stderr, "embody-demo: out of memory\n");
		return 1;
	}
	eb_body body = eb_avatar_body(avatar);
	printf("embody solver demo: %s arms, %s body forward, %.2f m tall, %.2f m arm span, %.0f Hz\n",
	       ebt_solver_name(config.arm_solver), ebt_estimator_name(config.forward), body.height,
	       body.arm_span, rate);
	const double dt = 1.0 / rate;
	const long frames = (long)(seconds * rate + 0.5);
	for (long f = 0; f <= frames; f++) {
		double t = f * dt;
		eb_input input;
		ebt_scripted_motion(t, NULL, &config, &input);
		eb_avatar_step(avatar, &input, (float)dt);
		if (f % (long)(rate + 0.5f) != 0)
			continue;
		const eb_joint_state *joints = eb_avatar_joints(avatar);
		printf("\nt=%5.1f s  %-13s body yaw %6.1f°\n", t, ebt_scripted_motion_phase(t),
		       glm_deg(eb_avatar_body_yaw(avatar)));
		for (int j = 0; j < EB_JOINT_COUNT; j++) {
			const float *p = joints[j].pose.position;
			printf("  %-16s %7.3f %7.3f %7.3f%s\n", eb_joint_name((eb_joint)j), p[0], p[1], p[2],
			       (joints[j].flags & EB_JOINT_POSITION_TRACKED) ? "" : "  (not tracked)");
		}
	}
	eb_avatar_destroy(avatar);
	return 0;
}

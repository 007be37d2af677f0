/* embody-demo: plays the scripted motion through the solver and prints the
 * joint positions once per second of motion. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "embody/avatar.h"
#include "scripted_motion.h"
#include "solver_options.h"

/* Counts the frames where a wrist target was in reach and where the wrist got
 * there, and the worst bone-length error, for the closing summary line. */
static void
summarise(const eb_skeleton *skeleton, const eb_config *config, const eb_input *input,
          const eb_joint_state *joints, long *reachable, long *on_target, float *worst_bone)
{
	for (int side = 0; side < EB_SIDE_COUNT; side++) {
		eb_joint shoulder = side == EB_SIDE_LEFT ? EB_JOINT_LEFT_UPPER_ARM : EB_JOINT_RIGHT_UPPER_ARM;
		float reach = glm_vec3_norm((float *)skeleton->rest_local[shoulder + 1].position) +
		              glm_vec3_norm((float *)skeleton->rest_local[shoulder + 2].position);
		vec3 target;
		glm_quat_rotatev((float *)input->grip[side].orientation,
		                 (float *)config->grip_to_wrist[side].position, target);
		glm_vec3_add(target, (float *)input->grip[side].position, target);
		if (glm_vec3_distance(target, (float *)joints[shoulder].pose.position) < 0.999f * reach) {
			(*reachable)++;
			if (glm_vec3_distance(target, (float *)joints[shoulder + 2].pose.position) < 0.001f)
				(*on_target)++;
		}
	}
	for (int j = 0; j < EB_JOINT_COUNT; j++) {
		int p = skeleton->parent[j];
		if (p < 0 || j == EB_JOINT_HIPS)
			continue;
		float want = glm_vec3_norm((float *)skeleton->rest_local[j].position);
		float got = glm_vec3_distance((float *)joints[j].pose.position, (float *)joints[p].pose.position);
		if (fabsf(got - want) > *worst_bone)
			*worst_bone = fabsf(got - want);
	}
}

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
	printf("joint positions in metres, stage space (x right, y up, -z forward), once per second\n");
	const double dt = 1.0 / rate;
	const eb_skeleton *skeleton = eb_avatar_skeleton(avatar);
	long reachable = 0, on_target = 0;
	float worst_bone = 0.0f;
	const long frames = (long)(seconds * rate + 0.5);
	for (long f = 0; f <= frames; f++) {
		double t = f * dt;
		eb_input input;
		ebt_scripted_motion(t, NULL, &config, &input);
		eb_avatar_step(avatar, &input, (float)dt);
		const eb_joint_state *joints = eb_avatar_joints(avatar);
		summarise(skeleton, &config, &input, joints, &reachable, &on_target, &worst_bone);
		if (f % (long)(rate + 0.5f) != 0)
			continue;
		printf("\nt=%5.1f s  %-13s body yaw %6.1f°\n", t, ebt_scripted_motion_phase(t),
		       glm_deg(eb_avatar_body_yaw(avatar)));
		for (int j = 0; j < EB_JOINT_COUNT; j++) {
			const float *p = joints[j].pose.position;
			printf("  %-16s %7.3f %7.3f %7.3f%s\n", eb_joint_name((eb_joint)j), p[0], p[1], p[2],
			       (joints[j].flags & EB_JOINT_POSITION_TRACKED) ? "" : "  (not tracked)");
		}
	}
	printf("\nsummary: wrist within 1 mm of its target in %ld of %ld frames where it was in reach;"
	       " bones kept their length to %.1e m\n",
	       on_target, reachable, worst_bone);
	eb_avatar_destroy(avatar);
	return 0;
}

#include "eval_oracle.h"

#include <cglm/cglm.h>

#include "avatar_internal.h"
#include "skeleton.h"

void ebt_eval_arm_truth_measure(const eb_pose truth[EB_JOINT_COUNT], ebt_eval_arm_truth *out_truth)
{
	float upper = 0.0f, lower = 0.0f;
	const eb_joint chain[EB_SIDE_COUNT][3] = {
		{EB_JOINT_LEFT_UPPER_ARM, EB_JOINT_LEFT_LOWER_ARM, EB_JOINT_LEFT_HAND},
		{EB_JOINT_RIGHT_UPPER_ARM, EB_JOINT_RIGHT_LOWER_ARM, EB_JOINT_RIGHT_HAND},
	};
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		upper += glm_vec3_distance((float *)truth[chain[s][0]].position,
		                           (float *)truth[chain[s][1]].position);
		lower += glm_vec3_distance((float *)truth[chain[s][1]].position,
		                           (float *)truth[chain[s][2]].position);
	}
	out_truth->upper_arm = 0.5f * upper;
	out_truth->lower_arm = 0.5f * lower;
}

void ebt_eval_oracle_apply(eb_avatar *avatar, const ebt_eval_arm_truth *truth)
{
	eb_proportions *p = &avatar->proportions;
	if (p->upper_arm_length == truth->upper_arm && p->lower_arm_length == truth->lower_arm)
		return;
	p->upper_arm_length = truth->upper_arm;
	p->lower_arm_length = truth->lower_arm;
	eb_skeleton_build(p, &avatar->skeleton);
	avatar->skeleton_changed++;
}

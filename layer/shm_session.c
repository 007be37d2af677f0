#include "shm_session.h"

#include <stdatomic.h>
#include <string.h>

#include "hooks.h"
#include "log.h"
#include "shm_writer.h"

/* Set up and torn down by begin/end (session creation and destruction, which
 * OpenXR does not run concurrently with that session's frame calls); read by
 * publish. */
static _Atomic(ebl_session *) owner;
static ebl_shm_writer *writer;
static atomic_bool frame_ended;

void ebl_shm_session_begin(ebl_session *session)
{
	if (!session->instance->config.shared_memory || atomic_load(&owner) != NULL)
		return;
	uint32_t ids[EB_JOINT_COUNT];
	for (uint32_t i = 0; i < EB_JOINT_COUNT; i++)
		ids[i] = i;
	int err = ebl_shm_writer_create(NULL, ids, EB_JOINT_COUNT, &writer);
	if (err != 0) {
		EBL_WARN("cannot create the shared-memory block (%s); the avatar is not published to other processes",
		         strerror(err));
		return;
	}
	atomic_store(&frame_ended, false);
	atomic_store(&owner, session);
	EBL_INFO("publishing the avatar in shared memory %s", ebl_shm_writer_name(writer));
}

static void publish(ebl_session *session)
{
	static const eb_joint_state untracked[EB_JOINT_COUNT];
	eb_avatar *avatar = session->avatar;
	ebl_shm_update update = {
		.time = session->stepped_time,
		.joints = avatar ? eb_avatar_joints(avatar) : untracked,
		.calibration_state = avatar ? (uint32_t)eb_avatar_calibration_state(avatar) : 0,
		.active = avatar && session->step_active && eb_avatar_is_active(avatar),
		.body = avatar ? eb_avatar_body(avatar) : (eb_body){0},
		.skeleton_changed_count = avatar ? eb_avatar_skeleton_changed_count(avatar) : 0,
	};
	ebl_shm_writer_publish(writer, &update);
}

void ebl_shm_session_end_frame(ebl_session *session)
{
	if (atomic_load_explicit(&owner, memory_order_acquire) != session)
		return;
	atomic_store_explicit(&frame_ended, true, memory_order_relaxed);
	publish(session);
}

void ebl_shm_session_after_sync(ebl_session *session)
{
	if (atomic_load_explicit(&owner, memory_order_acquire) != session ||
	    atomic_load_explicit(&frame_ended, memory_order_relaxed) || session->predicted_display_time <= 0)
		return;
	if (pthread_mutex_trylock(&session->lock) != 0)
		return;
	ebl_avatar_update(session, session->predicted_display_time);
	publish(session);
	pthread_mutex_unlock(&session->lock);
}

void ebl_shm_session_end(ebl_session *session)
{
	if (atomic_load(&owner) != session)
		return;
	atomic_store(&owner, NULL);
	ebl_shm_writer_destroy(writer);
	writer = NULL;
}

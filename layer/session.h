/* What the layer keeps per XrSession, and the process-wide session table.
 * Lookups are lock-free; adding and removing take a mutex. A session's avatar
 * state is guarded by `lock`, which the per-frame path only ever try-locks. */
#ifndef EBL_SESSION_H
#define EBL_SESSION_H

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>

#include <openxr/openxr.h>

#include "embody/avatar.h"
#include "instance.h"

#define EBL_MAX_SESSIONS 16
#define EBL_EVENT_QUEUE 32
/* An application that has not attached action sets after this many frames is
 * taken never to attach: the layer then attaches its own set alone. */
#define EBL_ATTACH_ALONE_AFTER_FRAMES 10

typedef struct ebl_session {
	XrSession handle;
	ebl_instance *instance;
	pthread_mutex_t lock;

	XrSpace view_space;
	XrSpace stage_space; /* STAGE, or LOCAL when the runtime has no STAGE: the solver's space */
	XrReferenceSpaceType stage_type;
	XrSpace grip_space[EB_SIDE_COUNT];

	/* Written by the input hooks, read by whichever thread steps the avatar. */
	_Atomic bool app_attached;
	_Atomic bool own_attached; /* our action set is attached (with the app's or alone) */
	_Atomic bool app_synced;   /* the application has called xrSyncActions at least once */
	_Atomic bool focused;
	bool profile_logged;
	uint64_t frame_count;
	XrTime predicted_display_time;

	_Atomic bool button_advance;
	_Atomic bool button_cancel;

	eb_avatar *avatar; /* NULL: avatar inactive */
	eb_calibration_config calibration; /* the buttons the solver listens to */
	bool stepped;
	XrTime stepped_time;
	bool step_active; /* head and at least one grip located at the last step */

	uint32_t tracker_count;
	uint32_t event_head;
	uint32_t event_count;
	eb_calibration_event events[EBL_EVENT_QUEUE];
	uint32_t event_skeleton_count[EBL_EVENT_QUEUE];
} ebl_session;

/* Calloc'd record registered under `handle`; NULL when the table is full or memory short. */
ebl_session *ebl_session_add(ebl_instance *instance, XrSession handle);
ebl_session *ebl_session_find(XrSession handle);
/* The n-th registered session of `instance` (for event polling and teardown), or NULL. */
ebl_session *ebl_session_of_instance(const ebl_instance *instance, int *cursor);
/* Unregisters and frees the record (not what it owns: see ebl_session_release). */
void ebl_session_remove(ebl_session *session);

#endif

/* The layer's shared-memory publication: one block per process (its name
 * carries the pid), owned by the first session that starts while shared
 * memory is on in the config; it ends with that session. */
#ifndef EBL_SHM_SESSION_H
#define EBL_SHM_SESSION_H

#include <openxr/openxr.h>

#include "session.h"

/* At session creation, after the avatar is set up. Failure logs once and
 * leaves the layer running without a block. */
void ebl_shm_session_begin(ebl_session *session);

/* At xrEndFrame, with session->lock held and the avatar stepped: publishes
 * its newest pose. Allocates nothing, waits for nothing, logs nothing. */
void ebl_shm_session_end_frame(ebl_session *session);

/* After the application's xrSyncActions: publishes (stepping at the newest
 * predicted display time) only while the session has never ended a frame. */
void ebl_shm_session_after_sync(ebl_session *session);

/* At session end: the block is closed and its name removed. */
void ebl_shm_session_end(ebl_session *session);

#endif

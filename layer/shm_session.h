/* The layer's shared-memory publication. The block's name carries the pid,
 * so a process has one block at a time: the first session that starts while
 * shared memory is on in the config publishes; when it ends, its block goes
 * and another live session that wants one starts a
 * new block. Sequential sessions each publish in turn. */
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

/* After every successful xrSyncActions of a session that has never ended a
 * frame: steps at ebl_session_now and publishes. Allocates nothing, waits
 * for nothing (the session lock is only tried), logs nothing. */
void ebl_shm_session_after_sync(ebl_session *session);

/* At session end: the block is closed and its name removed; another live
 * session that wants to publish takes over with a block of its own. */
void ebl_shm_session_end(ebl_session *session);

#endif

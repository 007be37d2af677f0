/* Saving the profile on a thread of its own, so that a calibration never puts
 * file I/O (fsync and rename) on the application's thread. */
#ifndef EBL_PROFILE_SAVER_H
#define EBL_PROFILE_SAVER_H

#include "profile.h"

/* Queues `profile` for saving at the default path (a newer request replaces
 * one not yet written). Takes a mutex for a copy; never waits on the disk. */
void ebl_profile_saver_request(const ebl_profile *profile);
/* Waits (at most about a second) until every queued profile is written. */
void ebl_profile_saver_flush(void);

#endif

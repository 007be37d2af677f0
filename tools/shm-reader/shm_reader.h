/* The one reader of the layer's shared-memory block (layer/shm_block.h), used
 * by every tool: find the block, check it, take consistent snapshots under its
 * sequence lock. Read-only: a reader never changes a block. */
#ifndef EBT_SHM_READER_H
#define EBT_SHM_READER_H

#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

#include "shm_block.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ebt_shm_status {
	EBT_SHM_OK = 0,
	EBT_SHM_NO_BLOCK,          /* no block of this user (or of that pid) */
	EBT_SHM_NOT_READY,         /* the writer is still creating it */
	EBT_SHM_ACCESS_DENIED,     /* exists but may not be opened (another user's) */
	EBT_SHM_NOT_A_BLOCK,       /* wrong magic: not an embody block */
	EBT_SHM_VERSION_MISMATCH,  /* an embody block of a version this reader does not read */
	EBT_SHM_SIZE_MISMATCH,     /* object or declared size differs from the layout's */
	EBT_SHM_BAD_HEADER,        /* impossible header values (joint count, pid, state) */
	EBT_SHM_WRITER_GONE,       /* the writer closed the block or its process died */
	EBT_SHM_NO_FRAME,          /* nothing published yet */
	EBT_SHM_BUSY,              /* no consistent snapshot within the retry bound */
	EBT_SHM_SYSTEM_ERROR,      /* a system call failed; see errno_value */
	EBT_SHM_STATUS_COUNT
} ebt_shm_status;

/* Where open failed and why, in words a user can act on. */
typedef struct ebt_shm_error {
	ebt_shm_status status;
	int errno_value;
	char message[256];
} ebt_shm_error;

typedef struct ebt_shm_snapshot {
	int32_t writer_pid;
	uint32_t joint_count;
	uint32_t joint_ids[EBL_SHM_MAX_JOINTS];
	ebl_shm_frame frame;  /* frame.joints[0, joint_count) are filled */
	uint32_t retries;     /* attempts that met a publish in progress */
} ebt_shm_snapshot;

typedef struct ebt_shm_reader ebt_shm_reader;

/* Attempts per read before EBT_SHM_BUSY; the reader yields the CPU between
 * attempts after the first few. */
#define EBT_SHM_READ_ATTEMPTS 256

/* The live block of this user under `prefix` (NULL: the default) created
 * last. Blocks of dead writers are skipped. With no live block the error is
 * the most telling one met (a version mismatch before "no block"). */
ebt_shm_status ebt_shm_reader_open_newest(const char *prefix, ebt_shm_reader **out_reader,
	ebt_shm_error *out_error);
ebt_shm_status ebt_shm_reader_open_pid(const char *prefix, pid_t pid, ebt_shm_reader **out_reader,
	ebt_shm_error *out_error);
/* A shm object by name ("/embody-0-42"). */
ebt_shm_status ebt_shm_reader_open_name(const char *name, ebt_shm_reader **out_reader,
	ebt_shm_error *out_error);
/* A block image in memory that outlives the reader (tests, fuzzing); the
 * writer's process is not checked for liveness. */
ebt_shm_status ebt_shm_reader_open_memory(const void *bytes, size_t size, ebt_shm_reader **out_reader,
	ebt_shm_error *out_error);

void ebt_shm_reader_close(ebt_shm_reader *reader);

/* The newest whole frame. Never blocks longer than the retry bound. When the
 * frame has not changed since the last read it also checks the writer: one
 * that exited is "writer gone" at once, one left a zombie or whose pid now
 * names another process within 0.1 s (that check reads /proc). */
ebt_shm_status ebt_shm_reader_read(ebt_shm_reader *reader, ebt_shm_snapshot *out_snapshot);

const char *ebt_shm_reader_name(const ebt_shm_reader *reader); /* "" for memory */
int32_t ebt_shm_reader_pid(const ebt_shm_reader *reader);
int64_t ebt_shm_reader_created_realtime_ns(const ebt_shm_reader *reader);

const char *ebt_shm_status_string(ebt_shm_status status); /* "writer gone" */

#ifdef __cplusplus
}
#endif

#endif

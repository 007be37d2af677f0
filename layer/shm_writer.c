#include "shm_writer.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "shm_name.h"

struct ebl_shm_writer {
	ebl_shm_block *block;
	char name[EBL_SHM_NAME_MAX];
	struct ebl_shm_writer *next_live;
};

/* Writers alive in this process, so that a second create under the same name
 * is refused instead of taken for a stale block. Touched by create/destroy only. */
static pthread_mutex_t live_lock = PTHREAD_MUTEX_INITIALIZER;
static struct ebl_shm_writer *live_writers;

static int64_t clock_ns(clockid_t clock)
{
	struct timespec ts;
	clock_gettime(clock, &ts);
	return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

bool ebl_shm_block_init(ebl_shm_block *block, int32_t writer_pid, uint64_t writer_start_ticks,
	int64_t created_realtime_ns, const uint32_t *joint_ids, uint32_t joint_count)
{
	if (joint_count > EBL_SHM_MAX_JOINTS || (joint_count > 0 && joint_ids == NULL))
		return false;
	memset(block, 0, sizeof(*block));
	block->magic = EBL_SHM_MAGIC;
	block->version = EBL_SHM_VERSION;
	block->total_size = (uint32_t)sizeof(*block);
	block->writer_pid = writer_pid;
	block->joint_count = joint_count;
	block->created_realtime_ns = created_realtime_ns;
	block->writer_start_ticks = writer_start_ticks;
	for (uint32_t i = 0; i < joint_count; i++)
		block->joint_ids[i] = joint_ids[i];
	atomic_init(&block->sequence, 0);
	atomic_store_explicit(&block->state, EBL_SHM_STATE_LIVE, memory_order_release);
	return true;
}

void ebl_shm_block_publish(ebl_shm_block *block, const ebl_shm_update *update, int64_t monotonic_ns)
{
	uint64_t seq = atomic_load_explicit(&block->sequence, memory_order_relaxed);
	atomic_store_explicit(&block->sequence, seq + 1, memory_order_relaxed);
	atomic_thread_fence(memory_order_release);

	ebl_shm_frame *f = &block->frame;
	f->frame = f->frame + 1;
	f->time = update->time;
	f->publish_monotonic_ns = monotonic_ns;
	f->calibration_state = update->calibration_state;
	f->flags = update->active ? EBL_SHM_FRAME_ACTIVE : 0;
	f->body_height = update->body.height;
	f->arm_span = update->body.arm_span;
	f->skeleton_changed_count = update->skeleton_changed_count;
	for (uint32_t i = 0; i < block->joint_count; i++) {
		const eb_joint_state *j = &update->joints[i];
		ebl_shm_joint *out = &f->joints[i];
		memcpy(out->orientation, j->pose.orientation, sizeof(out->orientation));
		memcpy(out->position, j->pose.position, sizeof(out->position));
		out->flags = j->flags;
	}

	atomic_store_explicit(&block->sequence, seq + 2, memory_order_release);
}

/* The writer start time a block recorded; 0 when it cannot be read (then
 * only the pid is checked). */
static uint64_t recorded_start_ticks(const char *name)
{
	int fd = shm_open(name, O_RDONLY | O_CLOEXEC, 0);
	if (fd < 0)
		return 0;
	ebl_shm_block header;
	ssize_t n = pread(fd, &header, offsetof(ebl_shm_block, sequence), 0);
	close(fd);
	if (n != (ssize_t)offsetof(ebl_shm_block, sequence) || header.magic != EBL_SHM_MAGIC ||
	    header.version != EBL_SHM_VERSION)
		return 0;
	return header.writer_start_ticks;
}

/* Removes this user's blocks under `prefix` whose writer is gone (its pid
 * dead or reused by another process), and any under our own pid: no writer
 * of this process holds it (checked by the caller), so a crashed earlier
 * process with our pid left it. */
static void remove_stale_blocks(const char *prefix, uid_t uid, pid_t self)
{
	DIR *dir = opendir(EBL_SHM_DIRECTORY);
	if (dir == NULL)
		return;
	struct dirent *entry;
	while ((entry = readdir(dir)) != NULL) {
		pid_t pid;
		if (!ebl_shm_name_parse(prefix, uid, entry->d_name, &pid))
			continue;
		char name[EBL_SHM_NAME_MAX];
		if (!ebl_shm_name_format(prefix, uid, pid, name, sizeof(name)))
			continue;
		if (pid != self && ebl_shm_writer_alive(pid, recorded_start_ticks(name)))
			continue;
		shm_unlink(name);
	}
	closedir(dir);
}

static bool name_is_live(const char *name)
{
	for (struct ebl_shm_writer *w = live_writers; w != NULL; w = w->next_live)
		if (strcmp(w->name, name) == 0)
			return true;
	return false;
}

int ebl_shm_writer_create(const char *prefix, const uint32_t *joint_ids, uint32_t joint_count,
	ebl_shm_writer **out_writer)
{
	*out_writer = NULL;
	if (prefix == NULL)
		prefix = EBL_SHM_DEFAULT_PREFIX;
	if (joint_count > EBL_SHM_MAX_JOINTS || (joint_count > 0 && joint_ids == NULL))
		return EINVAL;
	uid_t uid = getuid();
	pid_t pid = getpid();
	struct ebl_shm_writer *w = calloc(1, sizeof(*w));
	if (w == NULL)
		return ENOMEM;
	if (!ebl_shm_name_format(prefix, uid, pid, w->name, sizeof(w->name))) {
		free(w);
		return EINVAL;
	}

	pthread_mutex_lock(&live_lock);
	int err = 0;
	int fd = -1;
	if (name_is_live(w->name)) {
		err = EBUSY;
		goto fail;
	}
	remove_stale_blocks(prefix, uid, pid);

	fd = shm_open(w->name, O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, S_IRUSR | S_IWUSR);
	if (fd < 0) {
		err = errno;
		goto fail;
	}
	/* shm_open applies the umask; the mode must be exactly 0600 regardless. */
	if (fchmod(fd, S_IRUSR | S_IWUSR) != 0 || ftruncate(fd, (off_t)sizeof(ebl_shm_block)) != 0) {
		err = errno;
		goto fail_unlink;
	}
	void *map = mmap(NULL, sizeof(ebl_shm_block), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
	if (map == MAP_FAILED) {
		err = errno;
		goto fail_unlink;
	}
	close(fd);
	w->block = map;
	/* Writing every byte here also faults every page in, so publish never does. */
	uint64_t start_ticks = 0;
	ebl_shm_process_start(pid, &start_ticks);
	ebl_shm_block_init(w->block, (int32_t)pid, start_ticks, clock_ns(CLOCK_REALTIME), joint_ids, joint_count);

	w->next_live = live_writers;
	live_writers = w;
	pthread_mutex_unlock(&live_lock);
	*out_writer = w;
	return 0;

fail_unlink:
	shm_unlink(w->name);
fail:
	if (fd >= 0)
		close(fd);
	pthread_mutex_unlock(&live_lock);
	free(w);
	return err;
}

void ebl_shm_writer_destroy(ebl_shm_writer *writer)
{
	if (writer == NULL)
		return;
	pthread_mutex_lock(&live_lock);
	for (struct ebl_shm_writer **p = &live_writers; *p != NULL; p = &(*p)->next_live) {
		if (*p == writer) {
			*p = writer->next_live;
			break;
		}
	}
	atomic_store_explicit(&writer->block->state, EBL_SHM_STATE_CLOSED, memory_order_release);
	shm_unlink(writer->name);
	pthread_mutex_unlock(&live_lock);
	munmap(writer->block, sizeof(ebl_shm_block));
	free(writer);
}

void ebl_shm_writer_publish(ebl_shm_writer *writer, const ebl_shm_update *update)
{
	ebl_shm_block_publish(writer->block, update, clock_ns(CLOCK_MONOTONIC));
}

const char *ebl_shm_writer_name(const ebl_shm_writer *writer)
{
	return writer->name;
}

ebl_shm_block *ebl_shm_writer_block(ebl_shm_writer *writer)
{
	return writer->block;
}

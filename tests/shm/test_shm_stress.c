/* One writer (this process) and three reader processes over 10^6 frames:
 * every snapshot a reader takes must be one whole frame (checksum of its
 * frame number), frames never go backwards, and every reader sees the last
 * frame. The writer's publish times are printed as information only. */
#include <sched.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "shm_reader.h"
#include "shm_test_frames.h"

#define FRAMES 1000000ull
#define READERS 3

typedef struct reader_result {
	uint64_t snapshots;  /* consistent snapshots taken */
	uint64_t torn;       /* snapshots whose content is not their frame's */
	uint64_t backwards;  /* snapshots older than the one before */
	uint64_t busy;       /* reads that gave up after the retry bound */
	uint64_t retries;    /* attempts that met a publish in progress */
	uint64_t last_frame;
	int open_status;
} reader_result;

static int64_t now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static void run_reader(const char *prefix, pid_t writer, int ready_fd, int result_fd)
{
	reader_result res = {0};
	ebt_shm_reader *r = NULL;
	res.open_status = ebt_shm_reader_open_pid(prefix, writer, &r, NULL);
	char c = 1;
	if (write(ready_fd, &c, 1) != 1)
		_exit(2);
	if (res.open_status == EBT_SHM_OK) {
		ebt_shm_snapshot s;
		for (;;) {
			ebt_shm_status st = ebt_shm_reader_read(r, &s);
			if (st == EBT_SHM_OK) {
				res.snapshots++;
				res.retries += s.retries;
				if (test_frame_checksum(&s.frame, s.joint_count) != test_frame_expected_checksum(s.frame.frame))
					res.torn++;
				if (s.frame.frame < res.last_frame)
					res.backwards++;
				res.last_frame = s.frame.frame;
				if (s.frame.frame == FRAMES)
					break;
			} else if (st == EBT_SHM_BUSY) {
				res.busy++;
			} else if (st != EBT_SHM_NO_FRAME) {
				break;
			}
			sched_yield();
		}
	}
	ebt_shm_reader_close(r);
	if (write(result_fd, &res, sizeof(res)) != (ssize_t)sizeof(res))
		_exit(2);
	_exit(0);
}

int main(void)
{
	char prefix[32];
	snprintf(prefix, sizeof(prefix), "ebtests%ld", (long)getpid());
	uint32_t ids[EB_JOINT_COUNT];
	test_joint_ids(ids);
	ebl_shm_writer *w = NULL;
	int err = ebl_shm_writer_create(prefix, ids, EB_JOINT_COUNT, &w);
	if (err != 0) {
		fprintf(stderr, "cannot create the block: %s\n", strerror(err));
		return 1;
	}

	int ready[2], results[READERS][2];
	if (pipe(ready) != 0)
		return 1;
	pid_t readers[READERS];
	for (int i = 0; i < READERS; i++) {
		if (pipe(results[i]) != 0)
			return 1;
		fflush(NULL);
		readers[i] = fork();
		if (readers[i] < 0)
			return 1;
		if (readers[i] == 0)
			run_reader(prefix, getppid(), ready[1], results[i][1]);
		close(results[i][1]);
	}
	for (int i = 0; i < READERS; i++) {
		char c;
		if (read(ready[0], &c, 1) != 1)
			return 1;
	}

	int64_t max_ns = 0, total_ns = 0;
	eb_joint_state joints[EB_JOINT_COUNT];
	ebl_shm_update update;
	for (uint64_t n = 1; n <= FRAMES; n++) {
		test_frame_update(n, joints, &update);
		int64_t t0 = now_ns();
		ebl_shm_writer_publish(w, &update);
		int64_t dt = now_ns() - t0;
		total_ns += dt;
		if (dt > max_ns)
			max_ns = dt;
		/* Outside publish: lets the readers run between publishes on a
		 * machine with fewer cores than processes, so reads overlap writes. */
		if (n % 8 == 0)
			sched_yield();
	}

	bool ok = true;
	reader_result sum = {0};
	for (int i = 0; i < READERS; i++) {
		reader_result res;
		if (read(results[i][0], &res, sizeof(res)) != (ssize_t)sizeof(res)) {
			fprintf(stderr, "reader %d sent no result\n", i);
			ok = false;
			continue;
		}
		int status;
		waitpid(readers[i], &status, 0);
		printf("reader %d: %llu snapshots, %llu torn, %llu backwards, %llu busy, %llu retries, last frame %llu\n",
			i, (unsigned long long)res.snapshots, (unsigned long long)res.torn,
			(unsigned long long)res.backwards, (unsigned long long)res.busy,
			(unsigned long long)res.retries, (unsigned long long)res.last_frame);
		if (res.open_status != EBT_SHM_OK) {
			fprintf(stderr, "reader %d could not open the block: %s\n", i, ebt_shm_status_string(res.open_status));
			ok = false;
		}
		if (res.torn != 0 || res.backwards != 0) {
			fprintf(stderr, "reader %d saw %llu torn and %llu out-of-order frames\n", i,
				(unsigned long long)res.torn, (unsigned long long)res.backwards);
			ok = false;
		}
		if (res.last_frame != FRAMES || res.snapshots < 100) {
			fprintf(stderr, "reader %d took only %llu snapshots and ended at frame %llu of %llu\n", i,
				(unsigned long long)res.snapshots, (unsigned long long)res.last_frame, FRAMES);
			ok = false;
		}
		sum.snapshots += res.snapshots;
		sum.retries += res.retries;
	}
	ebl_shm_writer_destroy(w);
	printf("writer: %llu frames, publish mean %.0f ns, max %lld ns (information, not a bound); "
		"publish has no retry or wait loop\n", FRAMES, (double)total_ns / (double)FRAMES, (long long)max_ns);
	printf("readers: %llu consistent snapshots in all, %llu attempts met a publish in progress and retried\n",
		(unsigned long long)sum.snapshots, (unsigned long long)sum.retries);
	return ok ? 0 : 1;
}

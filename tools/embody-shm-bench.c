/* embody-shm-bench: how long a publish into the shared-memory block takes,
 * and a reader's snapshot, alone and while a writer publishes flat out.
 * Prints percentiles; the numbers go into docs/shared-memory.md. */
#include <errno.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <embody/avatar.h>

#include "shm_reader.h"
#include "shm_writer.h"

static int64_t now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static int compare(const void *a, const void *b)
{
	int32_t x = *(const int32_t *)a, y = *(const int32_t *)b;
	return (x > y) - (x < y);
}

static void report(const char *what, int32_t *ns, long n)
{
	qsort(ns, (size_t)n, sizeof(*ns), compare);
	double sum = 0;
	for (long i = 0; i < n; i++)
		sum += ns[i];
	printf("%-34s n=%ld  mean %6.0f ns  p50 %6d  p99 %6d  p99.9 %7d  max %8d\n", what, n, sum / (double)n,
		ns[n / 2], ns[(long)(n * 0.99)], ns[(long)(n * 0.999)], ns[n - 1]);
}

static eb_joint_state joints[EB_JOINT_COUNT];
static ebl_shm_writer *writer;
static atomic_bool stop;

static void *publish_flat_out(void *arg)
{
	(void)arg;
	ebl_shm_update update = { .joints = joints, .active = true, .body = {1.75f, 1.75f} };
	while (!atomic_load_explicit(&stop, memory_order_relaxed)) {
		update.time += 11111111;
		ebl_shm_writer_publish(writer, &update);
	}
	return NULL;
}

int main(int argc, char **argv)
{
	long n = argc > 1 ? strtol(argv[1], NULL, 10) : 1000000;
	if (n < 1000) {
		fprintf(stderr, "usage: embody-shm-bench [ITERATIONS >= 1000]\n");
		return 1;
	}
	char prefix[32];
	snprintf(prefix, sizeof(prefix), "embodybench%ld", (long)getpid());
	uint32_t ids[EB_JOINT_COUNT];
	for (uint32_t i = 0; i < EB_JOINT_COUNT; i++) {
		ids[i] = i;
		joints[i].pose.orientation[3] = 1.0f;
		joints[i].pose.position[1] = 0.1f * (float)i;
		joints[i].flags = 15;
	}
	int err = ebl_shm_writer_create(prefix, ids, EB_JOINT_COUNT, &writer);
	if (err != 0) {
		fprintf(stderr, "embody-shm-bench: cannot create a block: %s\n", strerror(err));
		return 1;
	}
	int32_t *ns = malloc((size_t)n * sizeof(*ns));
	ebl_shm_update update = { .joints = joints, .active = true, .body = {1.75f, 1.75f} };
	for (long i = 0; i < n; i++) {
		update.time = i * 11111111;
		int64_t t0 = now_ns();
		ebl_shm_writer_publish(writer, &update);
		ns[i] = (int32_t)(now_ns() - t0);
	}
	report("publish (14 joints)", ns, n);

	ebt_shm_reader *reader;
	ebt_shm_error error;
	if (ebt_shm_reader_open_pid(prefix, getpid(), &reader, &error) != EBT_SHM_OK) {
		fprintf(stderr, "embody-shm-bench: %s\n", error.message);
		return 1;
	}
	ebt_shm_snapshot snapshot;
	for (long i = 0; i < n; i++) {
		int64_t t0 = now_ns();
		ebt_shm_reader_read(reader, &snapshot);
		ns[i] = (int32_t)(now_ns() - t0);
	}
	report("read, writer idle", ns, n);

	pthread_t thread;
	pthread_create(&thread, NULL, publish_flat_out, NULL);
	long ok = 0, busy = 0;
	uint64_t retries = 0;
	for (long i = 0; i < n; i++) {
		int64_t t0 = now_ns();
		ebt_shm_status s = ebt_shm_reader_read(reader, &snapshot);
		ns[i] = (int32_t)(now_ns() - t0);
		if (s == EBT_SHM_OK) {
			ok++;
			retries += snapshot.retries;
		} else if (s == EBT_SHM_BUSY) {
			busy++;
		}
	}
	atomic_store(&stop, true);
	pthread_join(thread, NULL);
	report("read, writer publishing flat out", ns, n);
	printf("  under contention: %ld snapshots, %ld busy, %.3f retried attempts per snapshot\n", ok, busy,
		ok > 0 ? (double)retries / (double)ok : 0.0);
	ebt_shm_reader_close(reader);
	ebl_shm_writer_destroy(writer);
	free(ns);
	return 0;
}

#include "profile_saver.h"

#include <errno.h>
#include <pthread.h>
#include <stdbool.h>
#include <time.h>

#include "log.h"

static pthread_mutex_t saver_mutex = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t saver_wake = PTHREAD_COND_INITIALIZER;
static pthread_cond_t saver_done = PTHREAD_COND_INITIALIZER;
static bool saver_started;
static bool saver_pending;
static bool saver_writing;
static ebl_profile saver_profile;

static void *saver_main(void *unused)
{
	(void)unused;
	pthread_mutex_lock(&saver_mutex);
	for (;;) {
		while (!saver_pending)
			pthread_cond_wait(&saver_wake, &saver_mutex);
		ebl_profile profile = saver_profile;
		saver_pending = false;
		saver_writing = true;
		pthread_mutex_unlock(&saver_mutex);

		char path[1024], err[256] = "";
		if (!ebl_profile_default_path(path, sizeof(path)))
			EBL_WARN("profile: no XDG_STATE_HOME or home folder; the calibration is not remembered");
		else if (ebl_profile_save(path, &profile, err, sizeof(err)) == EBL_PROFILE_OK)
			EBL_INFO("profile saved to %s: height %.2f m, arm span %.2f m", path, profile.body.height,
			         profile.body.arm_span);
		else
			EBL_WARN("profile: %s", err);

		pthread_mutex_lock(&saver_mutex);
		saver_writing = false;
		pthread_cond_broadcast(&saver_done);
	}
	return NULL;
}

void ebl_profile_saver_request(const ebl_profile *profile)
{
	pthread_mutex_lock(&saver_mutex);
	if (!saver_started) {
		pthread_t thread;
		pthread_attr_t attributes;
		pthread_attr_init(&attributes);
		pthread_attr_setdetachstate(&attributes, PTHREAD_CREATE_DETACHED);
		saver_started = pthread_create(&thread, &attributes, saver_main, NULL) == 0;
		pthread_attr_destroy(&attributes);
		if (!saver_started) {
			pthread_mutex_unlock(&saver_mutex);
			EBL_WARN("profile: cannot start the saving thread; the calibration is not remembered");
			return;
		}
	}
	saver_profile = *profile;
	saver_pending = true;
	pthread_cond_signal(&saver_wake);
	pthread_mutex_unlock(&saver_mutex);
}

void ebl_profile_saver_flush(void)
{
	struct timespec deadline;
	clock_gettime(CLOCK_REALTIME, &deadline);
	deadline.tv_sec += 1;
	pthread_mutex_lock(&saver_mutex);
	while (saver_started && (saver_pending || saver_writing)) {
		if (pthread_cond_timedwait(&saver_done, &saver_mutex, &deadline) == ETIMEDOUT) {
			EBL_WARN("profile: still saving after 1 s; not waiting longer");
			break;
		}
	}
	pthread_mutex_unlock(&saver_mutex);
}

#include "profile_saver.h"

#include <pthread.h>
#include <stdbool.h>

#include "log.h"

static pthread_mutex_t saver_mutex = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t saver_wake = PTHREAD_COND_INITIALIZER;
static pthread_t saver_thread;
static bool saver_running;
static bool saver_stopping;
static bool saver_pending;
static ebl_profile saver_profile;

static void save(const ebl_profile *profile)
{
	char path[1024], err[256] = "";
	if (!ebl_profile_default_path(path, sizeof(path)))
		EBL_WARN("profile: no XDG_STATE_HOME or home folder; the calibration is not remembered");
	else if (ebl_profile_save(path, profile, err, sizeof(err)) == EBL_PROFILE_OK)
		EBL_INFO("profile saved to %s: height %.2f m, arm span %.2f m", path, profile->body.height,
		         profile->body.arm_span);
	else
		EBL_WARN("profile: %s", err);
}

static void *saver_main(void *unused)
{
	(void)unused;
	pthread_mutex_lock(&saver_mutex);
	for (;;) {
		while (!saver_pending && !saver_stopping)
			pthread_cond_wait(&saver_wake, &saver_mutex);
		if (!saver_pending)
			break;
		ebl_profile profile = saver_profile;
		saver_pending = false;
		pthread_mutex_unlock(&saver_mutex);
		save(&profile);
		pthread_mutex_lock(&saver_mutex);
	}
	pthread_mutex_unlock(&saver_mutex);
	return NULL;
}

/* With saver_mutex held. */
static bool start_locked(void)
{
	if (!saver_running) {
		saver_stopping = false;
		saver_running = pthread_create(&saver_thread, NULL, saver_main, NULL) == 0;
	}
	return saver_running;
}

void ebl_profile_saver_start(void)
{
	pthread_mutex_lock(&saver_mutex);
	bool running = start_locked();
	pthread_mutex_unlock(&saver_mutex);
	if (!running)
		EBL_WARN("profile: cannot start the saving thread; calibrations will not be remembered");
}

void ebl_profile_saver_request(const ebl_profile *profile)
{
	pthread_mutex_lock(&saver_mutex);
	saver_profile = *profile;
	saver_pending = start_locked();
	pthread_cond_signal(&saver_wake);
	pthread_mutex_unlock(&saver_mutex);
}

void ebl_profile_saver_stop(void)
{
	pthread_mutex_lock(&saver_mutex);
	bool running = saver_running;
	saver_stopping = true;
	pthread_cond_signal(&saver_wake);
	pthread_mutex_unlock(&saver_mutex);
	if (!running)
		return;
	pthread_join(saver_thread, NULL);
	pthread_mutex_lock(&saver_mutex);
	saver_running = false;
	pthread_mutex_unlock(&saver_mutex);
}

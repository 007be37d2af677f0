#include "session.h"

#include <stdatomic.h>
#include <stdlib.h>

static pthread_mutex_t session_mutex = PTHREAD_MUTEX_INITIALIZER;
static _Atomic uint64_t session_keys[EBL_MAX_SESSIONS];
static ebl_session *_Atomic session_records[EBL_MAX_SESSIONS];

ebl_session *ebl_session_add(ebl_instance *instance, XrSession handle)
{
	ebl_session *session = calloc(1, sizeof(*session));
	if (!session)
		return NULL;
	session->handle = handle;
	session->instance = instance;
	session->focused = true;
	if (pthread_mutex_init(&session->lock, NULL) != 0) {
		free(session);
		return NULL;
	}
	pthread_mutex_lock(&session_mutex);
	int slot = -1;
	for (int i = 0; i < EBL_MAX_SESSIONS && slot < 0; i++) {
		if (atomic_load(&session_records[i]) == NULL)
			slot = i;
	}
	if (slot >= 0) {
		atomic_store(&session_records[slot], session);
		atomic_store(&session_keys[slot], (uint64_t)(uintptr_t)handle);
	}
	pthread_mutex_unlock(&session_mutex);
	if (slot < 0) {
		pthread_mutex_destroy(&session->lock);
		free(session);
		return NULL;
	}
	return session;
}

ebl_session *ebl_session_find(XrSession handle)
{
	if (handle == XR_NULL_HANDLE)
		return NULL;
	for (int i = 0; i < EBL_MAX_SESSIONS; i++) {
		if (atomic_load_explicit(&session_keys[i], memory_order_acquire) == (uint64_t)(uintptr_t)handle)
			return atomic_load_explicit(&session_records[i], memory_order_relaxed);
	}
	return NULL;
}

ebl_session *ebl_session_of_instance(const ebl_instance *instance, int *cursor)
{
	for (; *cursor < EBL_MAX_SESSIONS; (*cursor)++) {
		ebl_session *session = atomic_load(&session_records[*cursor]);
		if (session && session->instance == instance) {
			(*cursor)++;
			return session;
		}
	}
	return NULL;
}

void ebl_session_remove(ebl_session *session)
{
	if (!session)
		return;
	pthread_mutex_lock(&session_mutex);
	for (int i = 0; i < EBL_MAX_SESSIONS; i++) {
		if (atomic_load(&session_records[i]) == session) {
			atomic_store(&session_keys[i], 0);
			atomic_store(&session_records[i], NULL);
		}
	}
	pthread_mutex_unlock(&session_mutex);
	pthread_mutex_destroy(&session->lock);
	free(session);
}

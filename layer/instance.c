#include "instance.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>

static pthread_mutex_t instance_mutex = PTHREAD_MUTEX_INITIALIZER;
static _Atomic uint64_t instance_keys[EBL_MAX_INSTANCES];
static ebl_instance *_Atomic instance_records[EBL_MAX_INSTANCES];
static _Atomic(PFN_xrGetInstanceProcAddr) fallback_gipa;

ebl_instance *ebl_instance_add(XrInstance handle)
{
	ebl_instance *instance = calloc(1, sizeof(*instance));
	if (!instance)
		return NULL;
	instance->handle = handle;
	pthread_mutex_lock(&instance_mutex);
	int slot = -1;
	for (int i = 0; i < EBL_MAX_INSTANCES && slot < 0; i++) {
		if (atomic_load(&instance_records[i]) == NULL)
			slot = i;
	}
	if (slot >= 0) {
		atomic_store(&instance_records[slot], instance);
		atomic_store(&instance_keys[slot], (uint64_t)(uintptr_t)handle);
	}
	pthread_mutex_unlock(&instance_mutex);
	if (slot < 0) {
		free(instance);
		return NULL;
	}
	return instance;
}

ebl_instance *ebl_instance_find(XrInstance handle)
{
	if (handle == XR_NULL_HANDLE)
		return NULL;
	for (int i = 0; i < EBL_MAX_INSTANCES; i++) {
		if (atomic_load_explicit(&instance_keys[i], memory_order_acquire) == (uint64_t)(uintptr_t)handle)
			return atomic_load_explicit(&instance_records[i], memory_order_relaxed);
	}
	return NULL;
}

ebl_instance *ebl_instance_any(void)
{
	for (int i = 0; i < EBL_MAX_INSTANCES; i++) {
		ebl_instance *instance = atomic_load(&instance_records[i]);
		if (instance)
			return instance;
	}
	return NULL;
}

void ebl_instance_remove(ebl_instance *instance)
{
	if (!instance)
		return;
	pthread_mutex_lock(&instance_mutex);
	for (int i = 0; i < EBL_MAX_INSTANCES; i++) {
		if (atomic_load(&instance_records[i]) == instance) {
			atomic_store(&instance_keys[i], 0);
			atomic_store(&instance_records[i], NULL);
		}
	}
	pthread_mutex_unlock(&instance_mutex);
	free(instance);
}

void ebl_instance_set_fallback_gipa(PFN_xrGetInstanceProcAddr gipa)
{
	PFN_xrGetInstanceProcAddr expected = NULL;
	atomic_compare_exchange_strong(&fallback_gipa, &expected, gipa);
}

PFN_xrGetInstanceProcAddr ebl_instance_fallback_gipa(void)
{
	return atomic_load(&fallback_gipa);
}

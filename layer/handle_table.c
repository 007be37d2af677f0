#include "handle_table.h"

#include <stddef.h>

bool ebl_handle_table_add(ebl_handle_table *table, uint64_t key, void *record)
{
	if (key == 0)
		return false;
	bool added = false;
	pthread_mutex_lock(&table->mutex);
	for (int i = 0; i < table->capacity && !added; i++) {
		if (atomic_load(&table->keys[i]) == 0) {
			atomic_store(&table->records[i], record);
			atomic_store_explicit(&table->keys[i], key, memory_order_release);
			added = true;
		}
	}
	pthread_mutex_unlock(&table->mutex);
	return added;
}

void *ebl_handle_table_find(ebl_handle_table *table, uint64_t key)
{
	if (key == 0)
		return NULL;
	for (int i = 0; i < table->capacity; i++) {
		if (atomic_load_explicit(&table->keys[i], memory_order_acquire) == key)
			return atomic_load_explicit(&table->records[i], memory_order_relaxed);
	}
	return NULL;
}

void *ebl_handle_table_take(ebl_handle_table *table, uint64_t key)
{
	if (key == 0)
		return NULL;
	void *record = NULL;
	pthread_mutex_lock(&table->mutex);
	for (int i = 0; i < table->capacity && !record; i++) {
		if (atomic_load(&table->keys[i]) == key) {
			record = atomic_load(&table->records[i]);
			atomic_store(&table->keys[i], 0);
			atomic_store(&table->records[i], NULL);
		}
	}
	pthread_mutex_unlock(&table->mutex);
	return record;
}

void *ebl_handle_table_next(ebl_handle_table *table, int *cursor, uint64_t *out_key)
{
	for (; *cursor < table->capacity; (*cursor)++) {
		uint64_t key = atomic_load_explicit(&table->keys[*cursor], memory_order_acquire);
		if (key == 0)
			continue;
		void *record = atomic_load_explicit(&table->records[*cursor], memory_order_relaxed);
		(*cursor)++;
		if (out_key)
			*out_key = key;
		return record;
	}
	return NULL;
}

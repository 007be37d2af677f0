/* The runtime's event queue from the inside (linked from the runtime's
 * sources): a full queue ends in one XrEventDataEventsLost that counts every
 * event that did not fit, and polling empties it in order. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "runtime.h"

static void test_overflow_is_counted(void **state)
{
	(void)state;
	ebr_instance *inst = ebr_object_create(NULL, EBR_TYPE_INSTANCE, sizeof(*inst));
	assert_non_null(inst);
	for (int i = 0; i < EBR_EVENT_CAPACITY + 20; i++) {
		XrEventDataSessionStateChanged e = {.type = XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED,
		                                    .state = XR_SESSION_STATE_IDLE,
		                                    .time = i + 1};
		ebr_event_push(inst, &e, sizeof(e));
	}
	assert_int_equal(inst->event_count, EBR_EVENT_CAPACITY);
	for (int i = 0; i < EBR_EVENT_CAPACITY - 1; i++) {
		const XrEventDataBuffer *e = &inst->events[(inst->event_head + i) % EBR_EVENT_CAPACITY].data;
		assert_int_equal(e->type, XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED);
		assert_int_equal(((const XrEventDataSessionStateChanged *)e)->time, i + 1);
	}
	const XrEventDataBuffer *last =
		&inst->events[(inst->event_head + EBR_EVENT_CAPACITY - 1) % EBR_EVENT_CAPACITY].data;
	assert_int_equal(last->type, XR_TYPE_EVENT_DATA_EVENTS_LOST);
	/* 84 pushed, 63 kept: 21 lost */
	assert_int_equal(((const XrEventDataEventsLost *)last)->lostEventCount, 21);
	ebr_instance_free(inst);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_overflow_is_counted),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The packet of Monado's remote driver (src/xrt/drivers/remote/r_interface.h,
 * protocol "mndrmt3"): struct r_remote_data, 376 bytes, native byte order
 * (little-endian on every machine Monado runs on). The hub sends two of these
 * on connect (its reset state, then its latest); the client then sends one
 * whenever it likes, and the newest one is the state of the devices. Poses are
 * in Monado's STAGE space, quaternions x, y, z, w. */
#ifndef EMBODY_REMOTE_PACKET_H
#define EMBODY_REMOTE_PACKET_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "trace.h"

#define EBT_REMOTE_PACKET_SIZE 376
#define EBT_REMOTE_HEADER "mndrmt3" /* with its NUL: the 8 bytes of the u64 header */

typedef struct ebt_remote_pose {
	float orientation[4]; /* x, y, z, w */
	float position[3];
} ebt_remote_pose;

typedef struct ebt_remote_view {
	float fov[4]; /* angle left, right, up, down (radians) */
	ebt_remote_pose pose; /* relative to the head centre */
	uint32_t pad;
} ebt_remote_view;

typedef struct ebt_remote_head {
	ebt_remote_view views[2];
	ebt_remote_pose center; /* the OpenXR VIEW space */
	bool per_view_data_valid;
	bool pad[3];
} ebt_remote_head;

typedef struct ebt_remote_controller {
	ebt_remote_pose pose; /* the driver reports it for grip and aim alike */
	float linear_velocity[3];
	float angular_velocity[3];
	float hand_curl[5];
	float trigger_value;
	float squeeze_value;
	float squeeze_force;
	float thumbstick[2];
	float trackpad_force;
	float trackpad[2];
	bool hand_tracking_active;
	bool active;
	bool system_click;
	bool system_touch;
	bool a_click;
	bool a_touch;
	bool b_click;
	bool b_touch;
	bool trigger_click;
	bool trigger_touch;
	bool thumbstick_click;
	bool thumbstick_touch;
	bool trackpad_touch;
	bool pad[3];
} ebt_remote_controller;

typedef struct ebt_remote_data {
	uint64_t header;
	ebt_remote_head head;
	ebt_remote_controller left, right;
} ebt_remote_data;

/* One trace frame as the remote driver's devices. Monado binds the Index
 * controllers it creates as oculus/touch_controller (X/A <- a_click, Y/B <-
 * b_click, menu <- system_click, trigger and squeeze values) and as
 * khr/simple_controller (select <- trigger value, menu <- b_click). An invalid
 * head keeps `previous`'s head (the driver has no head validity); an invalid
 * grip makes that controller inactive. `previous` may be NULL. */
void ebt_remote_from_frame(const ebt_frame *frame, const ebt_remote_data *previous,
                           ebt_remote_data *out_data);

void ebt_remote_encode(const ebt_remote_data *data, uint8_t out_bytes[EBT_REMOTE_PACKET_SIZE]);

/* False (with a message) unless the bytes carry the mndrmt3 header. */
bool ebt_remote_decode(const uint8_t bytes[EBT_REMOTE_PACKET_SIZE], ebt_remote_data *out_data,
                       char *err, size_t err_size);

#endif

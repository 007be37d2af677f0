/* Trace frame -> Monado remote-driver packet. The layout is checked here at
 * compile time against the offsets Monado's r_interface.h documents. */
#include "remote_packet.h"

#include <assert.h>
#include <stdio.h>
#include <string.h>

static_assert(sizeof(bool) == 1, "Monado's packet has one-byte bools");
static_assert(sizeof(float) == 4, "Monado's packet has 32-bit floats");
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the packet is written in native order; "
              "Monado only runs little-endian, so a big-endian feeder would need byte swaps");

static_assert(sizeof(ebt_remote_pose) == 28, "xrt_pose");
static_assert(sizeof(ebt_remote_view) == 48, "fov(16) + pose(28) + pad(4)");
static_assert(sizeof(ebt_remote_head) == 128, "2 views + centre(28) + bool + 3 pad");
static_assert(offsetof(ebt_remote_head, center) == 96, "centre after the views");
static_assert(offsetof(ebt_remote_head, per_view_data_valid) == 124, "flag after the centre");
static_assert(sizeof(ebt_remote_controller) == 120, "r_remote_controller_data");
static_assert(offsetof(ebt_remote_controller, linear_velocity) == 28, "");
static_assert(offsetof(ebt_remote_controller, angular_velocity) == 40, "");
static_assert(offsetof(ebt_remote_controller, hand_curl) == 52, "");
static_assert(offsetof(ebt_remote_controller, trigger_value) == 72, "");
static_assert(offsetof(ebt_remote_controller, squeeze_value) == 76, "");
static_assert(offsetof(ebt_remote_controller, squeeze_force) == 80, "");
static_assert(offsetof(ebt_remote_controller, thumbstick) == 84, "");
static_assert(offsetof(ebt_remote_controller, trackpad_force) == 92, "");
static_assert(offsetof(ebt_remote_controller, trackpad) == 96, "");
static_assert(offsetof(ebt_remote_controller, hand_tracking_active) == 104, "13 bools from 104");
static_assert(offsetof(ebt_remote_controller, active) == 105, "");
static_assert(offsetof(ebt_remote_controller, a_click) == 108, "");
static_assert(offsetof(ebt_remote_controller, b_click) == 110, "");
static_assert(offsetof(ebt_remote_controller, trigger_click) == 112, "");
static_assert(offsetof(ebt_remote_controller, trackpad_touch) == 116, "");
static_assert(offsetof(ebt_remote_data, head) == 8, "u64 header first");
static_assert(offsetof(ebt_remote_data, left) == 136, "left controller at 136");
static_assert(offsetof(ebt_remote_data, right) == 256, "right controller at 256");
static_assert(sizeof(ebt_remote_data) == EBT_REMOTE_PACKET_SIZE, "376 bytes in all");
static_assert(sizeof(EBT_REMOTE_HEADER) == sizeof(uint64_t), "the header is a u64 of 8 chars");

/* What Monado's simulated HMD uses when a client gives no per-view data:
 * 63 mm between the eyes, 90 degrees of field of view. */
#define EBT_REMOTE_IPD 0.063f
#define EBT_REMOTE_HALF_FOV 0.785398f

static void pose_from(const eb_pose *pose, ebt_remote_pose *out)
{
	memcpy(out->orientation, pose->orientation, sizeof(out->orientation));
	memcpy(out->position, pose->position, sizeof(out->position));
}

static void identity(ebt_remote_pose *out)
{
	memset(out, 0, sizeof(*out));
	out->orientation[3] = 1.0f;
}

static void controller_from(const ebt_hand *hand, eb_side side, ebt_remote_controller *out)
{
	memset(out, 0, sizeof(*out));
	identity(&out->pose);
	out->active = hand->grip.valid;
	if (hand->grip.valid)
		pose_from(&hand->grip.pose, &out->pose);

	const ebt_buttons *b = &hand->buttons;
	out->a_click = out->a_touch = b->primary;
	out->b_click = out->b_touch = b->secondary;
	/* The left menu button is Touch's /input/menu/click, bound to system_click. */
	out->system_click = out->system_touch = side == EB_SIDE_LEFT && b->menu;
	out->trigger_value = b->trigger;
	out->trigger_click = b->trigger_click;
	out->trigger_touch = b->trigger_click || b->trigger > 0.0f;
	out->squeeze_value = b->squeeze;
	out->squeeze_force = b->squeeze_click ? 1.0f : 0.0f;
}

void ebt_remote_from_frame(const ebt_frame *frame, const ebt_remote_data *previous,
                           ebt_remote_data *out_data)
{
	ebt_remote_data data;
	memset(&data, 0, sizeof(data));
	memcpy(&data.header, EBT_REMOTE_HEADER, sizeof(data.header));

	for (int eye = 0; eye < 2; eye++) {
		ebt_remote_view *view = &data.head.views[eye];
		view->fov[0] = -EBT_REMOTE_HALF_FOV;
		view->fov[1] = EBT_REMOTE_HALF_FOV;
		view->fov[2] = EBT_REMOTE_HALF_FOV;
		view->fov[3] = -EBT_REMOTE_HALF_FOV;
		identity(&view->pose);
		view->pose.position[0] = (eye == 0 ? -0.5f : 0.5f) * EBT_REMOTE_IPD;
	}
	/* Monado's own per-view defaults are right for any trace; ours are only
	 * there so that the bytes are a sane state if a hub ever reads them. */
	data.head.per_view_data_valid = false;
	if (frame->head.valid)
		pose_from(&frame->head.pose, &data.head.center);
	else if (previous != NULL)
		data.head.center = previous->head.center;
	else
		identity(&data.head.center);

	controller_from(&frame->hands[EB_SIDE_LEFT], EB_SIDE_LEFT, &data.left);
	controller_from(&frame->hands[EB_SIDE_RIGHT], EB_SIDE_RIGHT, &data.right);
	*out_data = data;
}

void ebt_remote_encode(const ebt_remote_data *data, uint8_t out_bytes[EBT_REMOTE_PACKET_SIZE])
{
	memcpy(out_bytes, data, EBT_REMOTE_PACKET_SIZE);
}

bool ebt_remote_decode(const uint8_t bytes[EBT_REMOTE_PACKET_SIZE], ebt_remote_data *out_data,
                       char *err, size_t err_size)
{
	if (memcmp(bytes, EBT_REMOTE_HEADER, sizeof(uint64_t)) != 0) {
		char seen[9];
		for (int i = 0; i < 8; i++)
			seen[i] = (bytes[i] >= 0x20 && bytes[i] < 0x7f) ? (char)bytes[i] : '?';
		seen[8] = '\0';
		if (err != NULL && err_size > 0)
			snprintf(err, err_size, "the peer's packet header is \"%s\", not \"%s\": not a Monado "
			         "remote hub of this protocol version (Monado 25.x speaks %s)",
			         seen, EBT_REMOTE_HEADER, EBT_REMOTE_HEADER);
		return false;
	}
	memcpy(out_data, bytes, EBT_REMOTE_PACKET_SIZE);
	return true;
}

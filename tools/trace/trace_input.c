/* A trace frame as the solver's input: the poses, their validity and the
 * buttons the layer would read from the same controllers. */
#include <string.h>

#include "trace.h"

void ebt_frame_to_input(const ebt_frame *frame, eb_input *out_input)
{
	memset(out_input, 0, sizeof(*out_input));
	out_input->head = frame->head.pose;
	out_input->head_valid = frame->head.valid;
	for (int s = 0; s < EB_SIDE_COUNT; s++) {
		out_input->grip[s] = frame->hands[s].grip.pose;
		out_input->grip_valid[s] = frame->hands[s].grip.valid;
	}
	const ebt_buttons *l = &frame->hands[EB_SIDE_LEFT].buttons;
	const ebt_buttons *r = &frame->hands[EB_SIDE_RIGHT].buttons;
	out_input->buttons[EB_BUTTON_RIGHT_A] = r->primary;
	out_input->buttons[EB_BUTTON_RIGHT_B] = r->secondary;
	out_input->buttons[EB_BUTTON_LEFT_X] = l->primary;
	out_input->buttons[EB_BUTTON_LEFT_Y] = l->secondary;
	out_input->buttons[EB_BUTTON_LEFT_MENU] = l->menu;
	out_input->buttons[EB_BUTTON_LEFT_TRIGGER] = l->trigger_click;
	out_input->buttons[EB_BUTTON_RIGHT_TRIGGER] = r->trigger_click;
}

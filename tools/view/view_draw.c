#include "view_draw.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <cglm/cglm.h>

#include <embody/avatar.h>

#define FLOOR_MARGIN 24.0
#define ARROW_METRES 0.45
#define DOT_RADIUS 4.5

typedef struct colour { double r, g, b; } colour;

static const colour background = {0.98, 0.98, 0.97};
static const colour grid = {0.88, 0.88, 0.86};
static const colour floor_line = {0.55, 0.55, 0.52};
static const colour ink = {0.15, 0.15, 0.15};
static const colour left_side = {0.15, 0.35, 0.85};
static const colour right_side = {0.85, 0.22, 0.15};
static const colour centre = {0.30, 0.30, 0.30};
static const colour arrow = {0.10, 0.60, 0.20};

static const char *const titles[EBT_VIEW_COUNT] = {
	[EBT_VIEW_FRONT] = "front (mirror)",
	[EBT_VIEW_SIDE] = "side (from the right)",
	[EBT_VIEW_TOP] = "top (forward up)",
};

static void set_colour(cairo_t *cr, colour c)
{
	cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

static bool finite3(const vec3 p)
{
	return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]);
}

/* The point the views are centred on: the root, else the hips, else the
 * first joint, else the stage origin. */
static void view_centre(const ebt_view_frame *frame, vec3 out_centre)
{
	int j = ebt_view_frame_find(frame, eb_joint_name(EB_JOINT_ROOT));
	if (j < 0 || !finite3(frame->joints[j].position))
		j = ebt_view_frame_find(frame, eb_joint_name(EB_JOINT_HIPS));
	if (j < 0 && frame->joint_count > 0)
		j = 0;
	if (j >= 0 && finite3(frame->joints[j].position))
		glm_vec3_copy((float *)frame->joints[j].position, out_centre);
	else
		glm_vec3_zero(out_centre);
}

void ebt_view_project(ebt_view_kind kind, const ebt_view_frame *frame, const vec3 point,
	double *out_x, double *out_y)
{
	vec3 c;
	view_centre(frame, c);
	const double s = EBT_VIEW_PIXELS_PER_METRE;
	const double mid_x = EBT_VIEW_PANEL_WIDTH / 2.0;
	const double floor_y = EBT_VIEW_PANEL_HEIGHT - FLOOR_MARGIN;
	switch (kind) {
	case EBT_VIEW_FRONT:
		*out_x = mid_x + (point[0] - c[0]) * s;
		*out_y = floor_y - point[1] * s;
		break;
	case EBT_VIEW_SIDE:
		*out_x = mid_x - (point[2] - c[2]) * s;
		*out_y = floor_y - point[1] * s;
		break;
	default:
		*out_x = mid_x + (point[0] - c[0]) * s;
		*out_y = EBT_VIEW_PANEL_HEIGHT / 2.0 + (point[2] - c[2]) * s;
		break;
	}
}

void ebt_view_panel_origin(ebt_view_kind kind, double *out_x, double *out_y)
{
	*out_x = (double)kind * EBT_VIEW_PANEL_WIDTH;
	*out_y = EBT_VIEW_CAPTION_HEIGHT;
}

static colour side_colour(const char *name)
{
	if (strncmp(name, "left", 4) == 0)
		return left_side;
	if (strncmp(name, "right", 5) == 0)
		return right_side;
	return centre;
}

static bool labelled(ebt_view_kind kind, const char *name)
{
	if (kind == EBT_VIEW_FRONT)
		return true;
	return strcmp(name, eb_joint_name(EB_JOINT_HEAD)) == 0 ||
		strcmp(name, eb_joint_name(EB_JOINT_LEFT_HAND)) == 0 ||
		strcmp(name, eb_joint_name(EB_JOINT_RIGHT_HAND)) == 0;
}

static void draw_grid(cairo_t *cr, ebt_view_kind kind)
{
	const double step = 0.5 * EBT_VIEW_PIXELS_PER_METRE;
	set_colour(cr, grid);
	cairo_set_line_width(cr, 1.0);
	const double mid_x = EBT_VIEW_PANEL_WIDTH / 2.0;
	for (int i = -3; i <= 3; i++) {
		cairo_move_to(cr, mid_x + i * step + 0.5, 0);
		cairo_line_to(cr, mid_x + i * step + 0.5, EBT_VIEW_PANEL_HEIGHT);
	}
	const double base_y = kind == EBT_VIEW_TOP ? EBT_VIEW_PANEL_HEIGHT / 2.0 : EBT_VIEW_PANEL_HEIGHT - FLOOR_MARGIN;
	for (int i = -5; i <= 5; i++) {
		cairo_move_to(cr, 0, base_y + i * step + 0.5);
		cairo_line_to(cr, EBT_VIEW_PANEL_WIDTH, base_y + i * step + 0.5);
	}
	cairo_stroke(cr);
	if (kind != EBT_VIEW_TOP) {
		set_colour(cr, floor_line);
		cairo_set_line_width(cr, 2.0);
		cairo_move_to(cr, 0, base_y);
		cairo_line_to(cr, EBT_VIEW_PANEL_WIDTH, base_y);
		cairo_stroke(cr);
	}
}

static void draw_forward_arrow(cairo_t *cr, ebt_view_kind kind, const ebt_view_frame *frame)
{
	vec3 forward;
	if (!ebt_view_frame_forward(frame, forward))
		return;
	vec3 from;
	int hips = ebt_view_frame_find(frame, eb_joint_name(EB_JOINT_HIPS));
	if (kind != EBT_VIEW_TOP && hips >= 0 && finite3(frame->joints[hips].position))
		glm_vec3_copy((float *)frame->joints[hips].position, from);
	else
		view_centre(frame, from);
	vec3 to;
	glm_vec3_copy(from, to);
	glm_vec3_muladds(forward, (float)ARROW_METRES, to);
	double x0, y0, x1, y1;
	ebt_view_project(kind, frame, from, &x0, &y0);
	ebt_view_project(kind, frame, to, &x1, &y1);
	set_colour(cr, arrow);
	cairo_set_line_width(cr, 3.0);
	double dx = x1 - x0, dy = y1 - y0;
	double length = sqrt(dx * dx + dy * dy);
	if (length < 6.0) {
		/* pointing at (or away from) the viewer: a ring around the start */
		cairo_arc(cr, x0, y0, 9.0, 0, 2 * M_PI);
		cairo_stroke(cr);
		return;
	}
	cairo_move_to(cr, x0, y0);
	cairo_line_to(cr, x1, y1);
	cairo_stroke(cr);
	double ux = dx / length, uy = dy / length;
	cairo_move_to(cr, x1 + ux * 4, y1 + uy * 4);
	cairo_line_to(cr, x1 - ux * 10 - uy * 7, y1 - uy * 10 + ux * 7);
	cairo_line_to(cr, x1 - ux * 10 + uy * 7, y1 - uy * 10 - ux * 7);
	cairo_close_path(cr);
	cairo_fill(cr);
}

static void draw_panel(cairo_t *cr, ebt_view_kind kind, const ebt_view_frame *frame)
{
	set_colour(cr, background);
	cairo_rectangle(cr, 0, 0, EBT_VIEW_PANEL_WIDTH, EBT_VIEW_PANEL_HEIGHT);
	cairo_fill(cr);
	draw_grid(cr, kind);

	double px[EBT_VIEW_MAX_JOINTS], py[EBT_VIEW_MAX_JOINTS];
	bool drawable[EBT_VIEW_MAX_JOINTS];
	for (int i = 0; i < frame->joint_count; i++) {
		drawable[i] = finite3(frame->joints[i].position);
		if (drawable[i])
			ebt_view_project(kind, frame, frame->joints[i].position, &px[i], &py[i]);
	}
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	cairo_set_line_width(cr, 4.0);
	for (int i = 0; i < frame->joint_count; i++) {
		int parent = ebt_view_frame_parent(frame, i);
		if (parent < 0 || !drawable[i] || !drawable[parent])
			continue;
		set_colour(cr, side_colour(frame->joints[i].name));
		cairo_move_to(cr, px[parent], py[parent]);
		cairo_line_to(cr, px[i], py[i]);
		cairo_stroke(cr);
	}
	draw_forward_arrow(cr, kind, frame);

	cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, 9.0);
	cairo_set_line_width(cr, 1.5);
	for (int i = 0; i < frame->joint_count; i++) {
		if (!drawable[i])
			continue;
		const ebt_view_joint *j = &frame->joints[i];
		set_colour(cr, side_colour(j->name));
		cairo_arc(cr, px[i], py[i], DOT_RADIUS, 0, 2 * M_PI);
		if (j->flags & EB_JOINT_POSITION_VALID) {
			cairo_fill(cr);
		} else {
			cairo_stroke(cr); /* hollow: position not valid */
		}
		if (!labelled(kind, j->name))
			continue;
		cairo_text_extents_t extents;
		cairo_text_extents(cr, j->name, &extents);
		bool to_left = kind == EBT_VIEW_FRONT && strncmp(j->name, "left", 4) == 0;
		double tx = to_left ? px[i] - 7 - extents.x_advance : px[i] + 7;
		/* clavicles sit next to the neck: their labels go above it */
		double ty = strstr(j->name, "clavicle") != NULL ? py[i] - 8 : py[i] + 3;
		set_colour(cr, ink);
		cairo_move_to(cr, tx, ty);
		cairo_show_text(cr, j->name);
	}

	set_colour(cr, ink);
	cairo_set_font_size(cr, 12.0);
	cairo_move_to(cr, 8, 16);
	cairo_show_text(cr, titles[kind]);
	set_colour(cr, floor_line);
	cairo_set_line_width(cr, 1.0);
	cairo_rectangle(cr, 0.5, 0.5, EBT_VIEW_PANEL_WIDTH - 1, EBT_VIEW_PANEL_HEIGHT - 1);
	cairo_stroke(cr);
}

static void draw_caption(cairo_t *cr, const ebt_view_frame *frame)
{
	char text[160];
	int n = 0;
	text[0] = '\0';
	if (frame->has_frame_number)
		n += snprintf(text + n, sizeof(text) - (size_t)n, "frame %llu   ", (unsigned long long)frame->frame_number);
	if (frame->has_time && n < (int)sizeof(text))
		n += snprintf(text + n, sizeof(text) - (size_t)n, "t = %.3f s   ", frame->time_seconds);
	if (frame->calibration_state[0] != '\0' && n < (int)sizeof(text))
		n += snprintf(text + n, sizeof(text) - (size_t)n, "calibration: %s   ", frame->calibration_state);
	if (frame->has_active && n < (int)sizeof(text))
		snprintf(text + n, sizeof(text) - (size_t)n, "%s", frame->active ? "active" : "inactive");
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_rectangle(cr, 0, 0, EBT_VIEW_ROW_WIDTH, EBT_VIEW_CAPTION_HEIGHT);
	cairo_fill(cr);
	set_colour(cr, ink);
	cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
	cairo_set_font_size(cr, 13.0);
	cairo_move_to(cr, 8, 19);
	cairo_show_text(cr, text);
}

void ebt_view_draw_row(cairo_t *cr, const ebt_view_frame *frame, double x, double y)
{
	cairo_save(cr);
	cairo_translate(cr, x, y);
	draw_caption(cr, frame);
	for (int k = 0; k < EBT_VIEW_COUNT; k++) {
		double ox, oy;
		ebt_view_panel_origin((ebt_view_kind)k, &ox, &oy);
		cairo_save(cr);
		cairo_translate(cr, ox, oy);
		cairo_rectangle(cr, 0, 0, EBT_VIEW_PANEL_WIDTH, EBT_VIEW_PANEL_HEIGHT);
		cairo_clip(cr);
		draw_panel(cr, (ebt_view_kind)k, frame);
		cairo_restore(cr);
	}
	cairo_restore(cr);
}

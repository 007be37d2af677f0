/* Draws an avatar frame with cairo as three "mirror" views side by side:
 * front (as in a mirror: the avatar's left hand on the image's left), side
 * (seen from the avatar's right, forward to the image's right) and top
 * (forward up). Joints are labelled; a green arrow shows the body forward.
 * Every view is centred on the root (or the hips) on the floor. */
#ifndef EBT_VIEW_DRAW_H
#define EBT_VIEW_DRAW_H

#include <cairo.h>

#include "view_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ebt_view_kind {
	EBT_VIEW_FRONT = 0,
	EBT_VIEW_SIDE,
	EBT_VIEW_TOP,
	EBT_VIEW_COUNT
} ebt_view_kind;

#define EBT_VIEW_PANEL_WIDTH 360
#define EBT_VIEW_PANEL_HEIGHT 440
#define EBT_VIEW_CAPTION_HEIGHT 28
#define EBT_VIEW_ROW_WIDTH (EBT_VIEW_COUNT * EBT_VIEW_PANEL_WIDTH)
#define EBT_VIEW_ROW_HEIGHT (EBT_VIEW_CAPTION_HEIGHT + EBT_VIEW_PANEL_HEIGHT)
#define EBT_VIEW_PIXELS_PER_METRE 180.0

/* Where a stage-space point lands in a panel of `kind`, relative to the
 * panel's top-left corner. */
void ebt_view_project(ebt_view_kind kind, const ebt_view_frame *frame, const vec3 point,
	double *out_x, double *out_y);

/* Top-left corner of a panel within a row drawn at (0, 0). */
void ebt_view_panel_origin(ebt_view_kind kind, double *out_x, double *out_y);

/* One row (caption and the three panels) with its top-left corner at (x, y). */
void ebt_view_draw_row(cairo_t *cr, const ebt_view_frame *frame, double x, double y);

#ifdef __cplusplus
}
#endif

#endif

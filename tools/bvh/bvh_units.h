/* The length unit of a BVH file. Files do not say; the converter measures the
 * skeleton (the larger of its T-pose height and arm span, in file units) and
 * takes the unit under which that is closest to an adult's 1.7 m among those
 * that make it 0.9 to 2.6 m. "cmu" is the CMU ASF unit (1/0.45 inch) that
 * the cgspeed BVH release of the CMU database kept. */
#ifndef EMBODY_BVH_UNITS_H
#define EMBODY_BVH_UNITS_H

#include <stdbool.h>
#include <stddef.h>

typedef enum bvh_units {
	BVH_UNITS_AUTO = 0,
	BVH_UNITS_M,
	BVH_UNITS_CM,
	BVH_UNITS_MM,
	BVH_UNITS_INCH,
	BVH_UNITS_CMU,
	BVH_UNITS_COUNT
} bvh_units;

/* "auto", "m", "cm", "mm", "in", "cmu". */
bool bvh_units_from_name(const char *name, bvh_units *out_units);
const char *bvh_units_name(bvh_units units);

/* Metres per file unit (0 for AUTO). */
double bvh_units_metres(bvh_units units);

/* The unit for a skeleton measuring `size` file units, or false and why. */
bool bvh_units_detect(double size, bvh_units *out_units, char *err, size_t err_size);

#endif

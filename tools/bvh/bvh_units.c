/* Length units of BVH files and their detection from the skeleton's size. */
#include "bvh_units.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TYPICAL_SIZE 1.7
#define SMALLEST_SIZE 0.9
#define LARGEST_SIZE 2.6

static const char *const names[BVH_UNITS_COUNT] = {"auto", "m", "cm", "mm", "in", "cmu"};
static const double metres[BVH_UNITS_COUNT] = {0.0, 1.0, 0.01, 0.001, 0.0254, 0.0254 / 0.45};

bool bvh_units_from_name(const char *name, bvh_units *out_units)
{
	for (int u = 0; u < BVH_UNITS_COUNT; u++) {
		if (strcmp(name, names[u]) == 0) {
			*out_units = (bvh_units)u;
			return true;
		}
	}
	return false;
}

const char *bvh_units_name(bvh_units units)
{
	return units >= 0 && units < BVH_UNITS_COUNT ? names[units] : "?";
}

double bvh_units_metres(bvh_units units)
{
	return units >= 0 && units < BVH_UNITS_COUNT ? metres[units] : 0.0;
}

bool bvh_units_detect(double size, bvh_units *out_units, char *err, size_t err_size)
{
	int best = -1;
	double best_distance = INFINITY;
	for (int u = BVH_UNITS_M; u < BVH_UNITS_COUNT; u++) {
		double m = size * metres[u];
		if (!(m >= SMALLEST_SIZE && m <= LARGEST_SIZE))
			continue;
		double distance = fabs(log(m / TYPICAL_SIZE));
		if (distance < best_distance) {
			best_distance = distance;
			best = u;
		}
	}
	if (best < 0) {
		if (err != NULL && err_size > 0)
			snprintf(err, err_size,
			         "cannot tell the file's units: the skeleton measures %g file units, which is "
			         "no human size in m, cm, mm, in or cmu; pass --units or --scale",
			         size);
		return false;
	}
	*out_units = (bvh_units)best;
	return true;
}

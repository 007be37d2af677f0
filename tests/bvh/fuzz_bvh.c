/* Fuzz target: any bytes through the BVH reader, and whatever it accepts
 * through naming and a short conversion. Must never crash or leak. */
#include "bvh_naming.h"
#include "bvh_parse.h"
#include "bvh_to_trace.h"
#include "fuzz.h"

static const char *const tokens[] = {
	"HIERARCHY", "ROOT", "JOINT", "End Site", "End", "Site", "{", "}", "OFFSET", "CHANNELS",
	"MOTION", "Frames:", "Frame Time:", "Xposition", "Yposition", "Zposition", "Xrotation",
	"Yrotation", "Zrotation", "0", "-0", "1", "6", "7", "-1", "90", "1e38", "1e39", "-1e400",
	"nan", "inf", "0x1p3", "0.0083333", "99999999", "\n", "\r\n", "\t", " ", "\0", "\xff",
	"Hips", "Head", "Neck", "LeftArm", "LeftForeArm", "LeftHand", "LeftShoulder", "Chest",
	"mixamorig:", "_L", "_R",
};

/* Most inputs keep the structure and only swap a number for an edge value,
 * so that about a fifth of them parse and most of those convert. */
static const char *const numbers[] = {
	"0", "-0", "1", "-1", "2", "3", "6", "7", "90", "-180", "360", "1e38", "1e39", "-1e400",
	"nan", "inf", "0.0083333", "1e-9", "10", "11", "99999999", "2147483648", "0x10", "1.", ".5",
};

const fuzz_format_t fuzz_format = {FUZZ_LIST(tokens), FUZZ_LIST(numbers)};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	bvh_file file;
	char err[BVH_ERR_SIZE];
	if (!bvh_parse((const char *)data, size, &file, err, sizeof(err)))
		return 0;
	bvh_mapping mapping;
	if (bvh_naming_detect(&file, &mapping, err, sizeof(err))) {
		bvh_convert_options options;
		bvh_convert_options_init_default(&options);
		options.rate = 30.0;
		options.duration = 0.5;
		ebt_trace trace;
		if (bvh_to_trace(&file, &mapping, &options, &trace, NULL, err, sizeof(err)))
			ebt_trace_fini(&trace);
	}
	bvh_file_fini(&file);
	return 0;
}

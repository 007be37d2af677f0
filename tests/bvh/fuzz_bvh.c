/* Fuzz target: any bytes through the BVH reader, and whatever it accepts
 * through naming and a short conversion. Must never crash or leak. */
#include <stddef.h>
#include <stdint.h>

#include "bvh_naming.h"
#include "bvh_parse.h"
#include "bvh_to_trace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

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

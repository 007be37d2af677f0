/* make_trace OUT.json [FRAMES [RATE]]: writes the synthetic test trace. */
#include <stdio.h>
#include <stdlib.h>

#include "make_trace.h"

int main(int argc, char **argv)
{
	if (argc < 2 || argc > 4) {
		fprintf(stderr, "usage: make_trace OUT.json [FRAMES [RATE]]\n");
		return 2;
	}
	int frames = argc > 2 ? atoi(argv[2]) : 120;
	double rate = argc > 3 ? atof(argv[3]) : 90.0;
	ebt_trace t;
	char err[EBT_ERR_SIZE];
	if (frames <= 0 || rate <= 0.0 || !make_trace(frames, rate, &t))
		return 1;
	bool ok = ebt_trace_write_file(argv[1], &t, err, sizeof(err));
	if (!ok)
		fprintf(stderr, "make_trace: %s\n", err);
	ebt_trace_fini(&t);
	return ok ? 0 : 1;
}

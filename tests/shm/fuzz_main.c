/* A standalone driver for a libFuzzer-style target (LLVMFuzzerTestOneInput):
 * replays every file named on the command line (or found in a directory
 * named there), then runs N pseudo-random inputs, mutated from those files
 * when there are any. `fuzz_x [-n N] [-s SEED] [FILE|DIR]...`; gcc is enough. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_SEEDS 256
#define FUZZ_MAX_INPUT 65536

static uint8_t *seeds[MAX_SEEDS];
static size_t seed_sizes[MAX_SEEDS];
static int seed_count;

static uint64_t rng_state;

static uint64_t next_random(void)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return rng_state;
}

static void run(const uint8_t *data, size_t size)
{
	/* an exact-size heap copy, so that reading one byte too far is caught */
	uint8_t *copy = malloc(size > 0 ? size : 1);
	if (copy == NULL)
		abort();
	if (size > 0)
		memcpy(copy, data, size);
	LLVMFuzzerTestOneInput(copy, size);
	free(copy);
}

static void load_file(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (f == NULL) {
		fprintf(stderr, "fuzz: cannot open %s\n", path);
		exit(2);
	}
	uint8_t *buf = malloc(FUZZ_MAX_INPUT);
	size_t n = fread(buf, 1, FUZZ_MAX_INPUT, f);
	fclose(f);
	run(buf, n);
	if (seed_count < MAX_SEEDS) {
		seeds[seed_count] = buf;
		seed_sizes[seed_count++] = n;
	} else {
		free(buf);
	}
}

static void load(const char *path)
{
	struct stat st;
	if (stat(path, &st) != 0) {
		fprintf(stderr, "fuzz: no such file or directory %s\n", path);
		exit(2);
	}
	if (!S_ISDIR(st.st_mode)) {
		load_file(path);
		return;
	}
	struct dirent **entries;
	int n = scandir(path, &entries, NULL, alphasort);
	for (int i = 0; i < n; i++) {
		if (entries[i]->d_name[0] != '.') {
			char child[4096];
			snprintf(child, sizeof(child), "%s/%s", path, entries[i]->d_name);
			load_file(child);
		}
		free(entries[i]);
	}
	free(entries);
}

static size_t mutate(uint8_t *buf, size_t size)
{
	int edits = 1 + (int)(next_random() % 8);
	for (int e = 0; e < edits; e++) {
		uint64_t r = next_random();
		size_t at = size > 0 ? (size_t)(r >> 16) % size : 0;
		switch (r % 6) {
		case 0: if (size > 0) buf[at] ^= (uint8_t)(1u << ((r >> 8) % 8)); break;
		case 1: if (size > 0) buf[at] = (uint8_t)(r >> 40); break;
		case 2: size = size > 0 ? (size_t)(r >> 20) % (size + 1) : 0; break; /* truncate */
		case 3: if (size + 1 < FUZZ_MAX_INPUT) buf[size++] = (uint8_t)(r >> 32); break;
		case 4: { /* an interesting 32-bit value */
			static const uint32_t values[] = {0, 1, 0x7fffffff, 0x80000000u, 0xffffffffu, 64, 65, 2424};
			uint32_t v = values[(r >> 8) % 8];
			if (size >= 4) memcpy(buf + (at & ~(size_t)3) % (size - 3), &v, 4);
			break;
		}
		default: if (size > 1) buf[at] = buf[(size_t)(r >> 28) % size]; break;
		}
	}
	return size;
}

int main(int argc, char **argv)
{
	long iterations = 10000;
	rng_state = 0x2545f4914f6cdd1dull;
	int i = 1;
	for (; i < argc; i++) {
		if (strcmp(argv[i], "-n") == 0 && i + 1 < argc)
			iterations = strtol(argv[++i], NULL, 10);
		else if (strcmp(argv[i], "-s") == 0 && i + 1 < argc)
			rng_state = strtoull(argv[++i], NULL, 0) | 1;
		else
			load(argv[i]);
	}
	uint8_t *buf = malloc(FUZZ_MAX_INPUT);
	for (long k = 0; k < iterations; k++) {
		size_t size;
		if (seed_count > 0 && next_random() % 8 != 0) {
			int s = (int)(next_random() % (uint64_t)seed_count);
			memcpy(buf, seeds[s], seed_sizes[s]);
			size = mutate(buf, seed_sizes[s]);
		} else {
			size = (size_t)(next_random() % 4096);
			for (size_t b = 0; b < size; b++)
				buf[b] = (uint8_t)next_random();
		}
		run(buf, size);
	}
	printf("fuzz: %d files replayed, %ld generated inputs, no crash\n", seed_count, iterations);
	free(buf);
	for (int s = 0; s < seed_count; s++)
		free(seeds[s]);
	return 0;
}

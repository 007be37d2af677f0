/* Standalone driver for a libFuzzer-style target, for gcc builds and meson
 * test: replays every file of the corpus folders given, then runs N inputs
 * mutated from them with JSON-shaped edits (tokens spliced in, bytes flipped,
 * cut, duplicated). `fuzz_x [-n N] [-s SEED] DIR...`. Deterministic per seed. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FUZZ_MAX_SEEDS 128
#define FUZZ_MAX_INPUT 4096

static uint8_t seeds[FUZZ_MAX_SEEDS][FUZZ_MAX_INPUT];
static size_t seed_size[FUZZ_MAX_SEEDS];
static int seed_count;
static uint64_t rng = 0x9e3779b97f4a7c15ull;

static uint64_t next(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return rng;
}

static const char *const tokens[] = {
	"{", "}", "[", "]", ":", ",", "\"", "\\", "\\u0000", "\\ud800", "null", "true", "false",
	"0", "-0", "1", "2", "1.75", "1e400", "-1e400", "1e-400", "NaN", "Infinity", "0x10",
	"99999999999999999999", "\"format_version\"", "\"height\"", "\"arm_span\"", "\"seated\"",
	"\"saved\"", "\"2026-12-13T08:00:00Z\"", "\"2026-02-30T00:00:00Z\"", "\"9999-12-31T23:59:59Z\"",
	"\"\"", "{}", "[]", " ", "\n", "\t", "\xff", "\xc3\xa9",
};

/* An exact-size heap copy, so that reading past the end is caught by ASan. */
static void run(const uint8_t *data, size_t size)
{
	uint8_t *copy = malloc(size ? size : 1);
	if (!copy)
		abort();
	memcpy(copy, data, size);
	LLVMFuzzerTestOneInput(copy, size);
	free(copy);
}

static void load_dir(const char *path)
{
	DIR *dir = opendir(path);
	if (!dir) {
		fprintf(stderr, "fuzz: cannot open corpus %s\n", path);
		exit(2);
	}
	struct dirent *entry;
	while ((entry = readdir(dir)) && seed_count < FUZZ_MAX_SEEDS) {
		if (entry->d_name[0] == '.')
			continue;
		char file[4096];
		snprintf(file, sizeof(file), "%s/%s", path, entry->d_name);
		FILE *f = fopen(file, "rb");
		if (!f)
			continue;
		seed_size[seed_count] = fread(seeds[seed_count], 1, FUZZ_MAX_INPUT, f);
		fclose(f);
		run(seeds[seed_count], seed_size[seed_count]);
		seed_count++;
	}
	closedir(dir);
}

static size_t mutate(uint8_t *buf, size_t size)
{
	int edits = 1 + (int)(next() % 4);
	for (int e = 0; e < edits; e++) {
		size_t at = size ? next() % (size + 1) : 0;
		switch (next() % 5) {
		case 0: { /* splice a token */
			const char *t = tokens[next() % (sizeof(tokens) / sizeof(tokens[0]))];
			size_t n = strlen(t);
			if (size + n <= FUZZ_MAX_INPUT) {
				memmove(buf + at + n, buf + at, size - at);
				memcpy(buf + at, t, n);
				size += n;
			}
			break;
		}
		case 1: /* flip a byte */
			if (size)
				buf[next() % size] ^= (uint8_t)(1u << (next() % 8));
			break;
		case 2: /* cut a run */
			if (at < size) {
				size_t n = 1 + next() % (size - at);
				memmove(buf + at, buf + at + n, size - at - n);
				size -= n;
			}
			break;
		case 3: /* truncate */
			size = at;
			break;
		case 4: /* duplicate a run */
			if (at < size) {
				size_t n = 1 + next() % (size - at);
				if (size + n <= FUZZ_MAX_INPUT) {
					memmove(buf + at + n, buf + at, size - at);
					size += n;
				}
			}
			break;
		}
	}
	return size;
}

int main(int argc, char **argv)
{
	long runs = 20000;
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "-n") && i + 1 < argc)
			runs = strtol(argv[++i], NULL, 10);
		else if (!strcmp(argv[i], "-s") && i + 1 < argc)
			rng = strtoull(argv[++i], NULL, 10) | 1u;
		else
			load_dir(argv[i]);
	}
	static uint8_t buf[FUZZ_MAX_INPUT];
	for (long r = 0; r < runs; r++) {
		size_t size = 0;
		if (seed_count) {
			int s = (int)(next() % (uint64_t)seed_count);
			memcpy(buf, seeds[s], seed_size[s]);
			size = seed_size[s];
		}
		size = mutate(buf, size);
		run(buf, size);
	}
	fprintf(stderr, "fuzz: %d corpus files, %ld mutated inputs, no failure\n", seed_count, runs);
	return 0;
}

/* Standalone driver for the libFuzzer-style BVH target, for gcc and meson
 * test: replays every file of the corpus folders given, then N inputs mutated
 * from them with BVH-shaped edits (numbers swapped for edge values, keywords
 * spliced in, bytes flipped, cut, duplicated). `fuzz_bvh [-n N] [-s SEED] DIR...`; the same seed
 * gives the same inputs. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FUZZ_MAX_SEEDS 64
#define FUZZ_MAX_INPUT 8192

static uint8_t *seeds[FUZZ_MAX_SEEDS];
static size_t seed_size[FUZZ_MAX_SEEDS];
static int seed_count;
static uint64_t rng = 0x2545f4914f6cdd1dull;

static uint64_t next(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return rng;
}

static const char *const tokens[] = {
	"HIERARCHY", "ROOT", "JOINT", "End Site", "End", "Site", "{", "}", "OFFSET", "CHANNELS",
	"MOTION", "Frames:", "Frame Time:", "Xposition", "Yposition", "Zposition", "Xrotation",
	"Yrotation", "Zrotation", "0", "-0", "1", "6", "7", "-1", "90", "1e38", "1e39", "-1e400",
	"nan", "inf", "0x1p3", "0.0083333", "99999999", "\n", "\r\n", "\t", " ", "\0", "\xff",
	"Hips", "Head", "Neck", "LeftArm", "LeftForeArm", "LeftHand", "LeftShoulder", "Chest",
	"mixamorig:", "_L", "_R",
};

/* An exact-size heap copy, so that reading past the end is caught by ASan. */
static void run(const uint8_t *data, size_t size)
{
	uint8_t *copy = malloc(size ? size : 1);
	if (copy == NULL)
		abort();
	memcpy(copy, data, size);
	LLVMFuzzerTestOneInput(copy, size);
	free(copy);
}

static void load_dir(const char *path)
{
	DIR *dir = opendir(path);
	if (dir == NULL) {
		fprintf(stderr, "fuzz_bvh: cannot open corpus %s\n", path);
		exit(2);
	}
	struct dirent *entry;
	while ((entry = readdir(dir)) != NULL && seed_count < FUZZ_MAX_SEEDS) {
		if (entry->d_name[0] == '.')
			continue;
		char file[4096];
		snprintf(file, sizeof(file), "%s/%s", path, entry->d_name);
		FILE *f = fopen(file, "rb");
		if (f == NULL)
			continue;
		uint8_t *data = malloc(FUZZ_MAX_INPUT);
		if (data == NULL)
			abort();
		size_t n = fread(data, 1, FUZZ_MAX_INPUT, f);
		fclose(f);
		run(data, n);
		seeds[seed_count] = data;
		seed_size[seed_count++] = n;
	}
	closedir(dir);
}

static const char *const numbers[] = {
	"0", "-0", "1", "-1", "2", "3", "6", "7", "90", "-180", "360", "1e38", "1e39", "-1e400",
	"nan", "inf", "0.0083333", "1e-9", "10", "11", "99999999", "2147483648", "0x10", "1.", ".5",
};

/* Replaces the number at or after `at` with another one, keeping the layout. */
static size_t replace_number(uint8_t *buf, size_t size, size_t at)
{
	while (at < size && !(buf[at] >= '0' && buf[at] <= '9'))
		at++;
	if (at >= size)
		return size;
	while (at > 0 && (buf[at - 1] == '-' || buf[at - 1] == '.' || (buf[at - 1] >= '0' && buf[at - 1] <= '9')))
		at--;
	size_t end = at;
	while (end < size && (buf[end] == '-' || buf[end] == '.' || buf[end] == 'e' ||
	                      (buf[end] >= '0' && buf[end] <= '9')))
		end++;
	const char *t = numbers[next() % (sizeof(numbers) / sizeof(numbers[0]))];
	size_t n = strlen(t);
	if (size - (end - at) + n > FUZZ_MAX_INPUT)
		return size;
	memmove(buf + at + n, buf + end, size - end);
	memcpy(buf + at, t, n);
	return size - (end - at) + n;
}

static size_t mutate(uint8_t *buf, size_t size)
{
	int edits = 1 + (int)(next() % 3);
	for (int e = 0; e < edits; e++) {
		size_t at = size ? (size_t)(next() % size) : 0;
		uint64_t op = next() % 20;
		if (op < 8) { /* most edits keep the structure: a number becomes another */
			size = replace_number(buf, size, at);
			continue;
		}
		switch (op % 5) {
		case 0: { /* splice a token in */
			const char *t = tokens[next() % (sizeof(tokens) / sizeof(tokens[0]))];
			size_t n = strlen(t) ? strlen(t) : 1;
			if (size + n > FUZZ_MAX_INPUT)
				break;
			memmove(buf + at + n, buf + at, size - at);
			memcpy(buf + at, t, n);
			size += n;
			break;
		}
		case 1: /* flip a byte */
			if (size)
				buf[at] ^= (uint8_t)(1u << (next() % 8));
			break;
		case 2: /* cut */
			size = at;
			break;
		case 3: { /* delete a run */
			size_t n = (size_t)(next() % 16);
			if (at + n > size)
				n = size - at;
			memmove(buf + at, buf + at + n, size - at - n);
			size -= n;
			break;
		}
		default: { /* duplicate a run */
			size_t n = (size_t)(next() % 64);
			if (at + n > size)
				n = size - at;
			if (size + n > FUZZ_MAX_INPUT)
				break;
			memmove(buf + at + n, buf + at, size - at);
			size += n;
			break;
		}
		}
	}
	return size;
}

int main(int argc, char **argv)
{
	long iterations = 1000;
	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "-n") == 0 && i + 1 < argc)
			iterations = atol(argv[++i]);
		else if (strcmp(argv[i], "-s") == 0 && i + 1 < argc)
			rng = strtoull(argv[++i], NULL, 0) | 1u;
		else
			load_dir(argv[i]);
	}
	if (seed_count == 0) {
		fprintf(stderr, "fuzz_bvh: no corpus files\n");
		return 2;
	}
	static uint8_t buf[FUZZ_MAX_INPUT];
	for (long i = 0; i < iterations; i++) {
		int s = (int)(next() % (uint64_t)seed_count);
		memcpy(buf, seeds[s], seed_size[s]);
		size_t size = mutate(buf, seed_size[s]);
		run(buf, size);
	}
	for (int s = 0; s < seed_count; s++)
		free(seeds[s]);
	printf("fuzz_bvh: %d corpus files and %ld mutated inputs, no crash\n", seed_count, iterations);
	return 0;
}

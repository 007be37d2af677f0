/* A standalone driver for fuzz_trace.c: fuzz_trace [-n N] CORPUS_DIR...
 * replays every corpus file, then N mutants of them (byte flips, inserts,
 * deletions, splices of JSON tokens), from a fixed seed so runs repeat. */
#include <dirent.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct input {
	uint8_t *data;
	size_t size;
} input;

static uint64_t rng = 0x9e3779b97f4a7c15ull;

static uint64_t next(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return rng;
}

static bool load(const char *path, input *out)
{
	FILE *f = fopen(path, "rb");
	if (f == NULL)
		return false;
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	out->data = malloc(n > 0 ? (size_t)n : 1);
	out->size = n > 0 && fread(out->data, 1, (size_t)n, f) == (size_t)n ? (size_t)n : 0;
	fclose(f);
	return true;
}

static const char *const tokens[] = {"{", "}", "[", "]", ",", ":", "\"", "null", "true",
                                     "false", "-1", "1e999", "0.5", "\"time\"", "\"valid\"",
                                     "\"position\"", "\"frames\"", "\"truth\"", "\"hips\""};

static void mutate(const input *seed, input *out)
{
	size_t cap = seed->size + 64;
	out->data = malloc(cap);
	memcpy(out->data, seed->data, seed->size);
	out->size = seed->size;
	int edits = 1 + (int)(next() % 4);
	for (int e = 0; e < edits; e++) {
		size_t at = out->size ? next() % out->size : 0;
		switch (next() % 4) {
		case 0:
			if (out->size)
				out->data[at] ^= (uint8_t)(1u << (next() % 8));
			break;
		case 1:
			if (out->size) {
				size_t len = 1 + next() % 8;
				if (at + len > out->size)
					len = out->size - at;
				memmove(out->data + at, out->data + at + len, out->size - at - len);
				out->size -= len;
			}
			break;
		case 2: {
			const char *t = tokens[next() % (sizeof(tokens) / sizeof(tokens[0]))];
			size_t len = strlen(t);
			if (out->size + len <= cap) {
				memmove(out->data + at + len, out->data + at, out->size - at);
				memcpy(out->data + at, t, len);
				out->size += len;
			}
			break;
		}
		default:
			out->size = at; /* truncation */
			break;
		}
	}
}

int main(int argc, char **argv)
{
	long iterations = 1000;
	input corpus[256];
	int count = 0;
	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "-n") == 0 && i + 1 < argc) {
			iterations = atol(argv[++i]);
			continue;
		}
		DIR *d = opendir(argv[i]);
		if (d == NULL) {
			if (count < 256 && load(argv[i], &corpus[count]))
				count++;
			continue;
		}
		struct dirent *e;
		while ((e = readdir(d)) != NULL && count < 256) {
			if (e->d_name[0] == '.')
				continue;
			char path[4096];
			snprintf(path, sizeof(path), "%s/%s", argv[i], e->d_name);
			if (load(path, &corpus[count]))
				count++;
		}
		closedir(d);
	}
	if (count == 0) {
		fprintf(stderr, "fuzz_trace: no corpus files\n");
		return 1;
	}
	for (int i = 0; i < count; i++)
		LLVMFuzzerTestOneInput(corpus[i].data, corpus[i].size);
	for (long n = 0; n < iterations; n++) {
		input m;
		mutate(&corpus[next() % (uint64_t)count], &m);
		LLVMFuzzerTestOneInput(m.data, m.size);
		free(m.data);
	}
	printf("fuzz_trace: %d corpus files, %ld mutants, no failure\n", count, iterations);
	for (int i = 0; i < count; i++)
		free(corpus[i].data);
	return 0;
}

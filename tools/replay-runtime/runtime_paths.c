/* XrPath: interned, validated path strings per instance. */
#include "runtime.h"

#include <stdlib.h>
#include <string.h>

/* Well-formed: "/" then segments of [a-z0-9-_.], none empty, none "." or
 * "..", no trailing "/". */
static bool well_formed(const char *s)
{
	size_t n = strlen(s);
	if (n < 2 || n >= XR_MAX_PATH_LENGTH || s[0] != '/' || s[n - 1] == '/')
		return false;
	const char *segment = s + 1;
	for (const char *c = s + 1;; c++) {
		if (*c == '/' || *c == '\0') {
			size_t len = (size_t)(c - segment);
			if (len == 0 || (len == 1 && segment[0] == '.') ||
			    (len == 2 && segment[0] == '.' && segment[1] == '.'))
				return false;
			if (*c == '\0')
				return true;
			segment = c + 1;
			continue;
		}
		bool ok = (*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-' ||
		          *c == '_' || *c == '.';
		if (!ok)
			return false;
	}
}

XrResult ebr_path_intern(ebr_paths *paths, const char *string, XrPath *out_path)
{
	if (!well_formed(string))
		return XR_ERROR_PATH_FORMAT_INVALID;
	for (uint32_t i = 0; i < paths->count; i++) {
		if (strcmp(paths->strings[i], string) == 0) {
			*out_path = (XrPath)(i + 1);
			return XR_SUCCESS;
		}
	}
	if (paths->count == paths->capacity) {
		uint32_t capacity = paths->capacity ? paths->capacity * 2 : 128;
		if (capacity > 65536)
			return XR_ERROR_PATH_COUNT_EXCEEDED;
		char **grown = realloc(paths->strings, capacity * sizeof(*grown));
		if (grown == NULL)
			return XR_ERROR_PATH_COUNT_EXCEEDED;
		paths->strings = grown;
		paths->capacity = capacity;
	}
	size_t n = strlen(string) + 1;
	char *copy = malloc(n);
	if (copy == NULL)
		return XR_ERROR_PATH_COUNT_EXCEEDED;
	memcpy(copy, string, n);
	paths->strings[paths->count++] = copy;
	*out_path = (XrPath)paths->count;
	return XR_SUCCESS;
}

const char *ebr_path_string(const ebr_paths *paths, XrPath path)
{
	if (path == XR_NULL_PATH || path > paths->count)
		return NULL;
	return paths->strings[path - 1];
}

void ebr_paths_fini(ebr_paths *paths)
{
	for (uint32_t i = 0; i < paths->count; i++)
		free(paths->strings[i]);
	free(paths->strings);
	memset(paths, 0, sizeof(*paths));
}

static XrResult string_to_path(XrInstance instance, const char *string, XrPath *out_path)
{
	ebr_instance *inst = ebr_handle_get(EBR_HANDLE(instance), EBR_TYPE_INSTANCE);
	if (inst == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (string == NULL || out_path == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	return ebr_path_intern(&inst->paths, string, out_path);
}

static XrResult XRAPI_CALL ebr_xrStringToPath(XrInstance instance, const char *pathString,
                                              XrPath *path)
{
	EBR_LOCKED(string_to_path(instance, pathString, path));
}

static XrResult path_to_string(XrInstance instance, XrPath path, uint32_t capacity,
                               uint32_t *out_count, char *buffer)
{
	ebr_instance *inst = ebr_handle_get(EBR_HANDLE(instance), EBR_TYPE_INSTANCE);
	if (inst == NULL)
		return XR_ERROR_HANDLE_INVALID;
	if (out_count == NULL || (capacity > 0 && buffer == NULL))
		return XR_ERROR_VALIDATION_FAILURE;
	const char *s = ebr_path_string(&inst->paths, path);
	if (s == NULL)
		return XR_ERROR_PATH_INVALID;
	uint32_t n = (uint32_t)strlen(s) + 1;
	*out_count = n;
	if (capacity == 0)
		return XR_SUCCESS;
	if (capacity < n)
		return XR_ERROR_SIZE_INSUFFICIENT;
	memcpy(buffer, s, n);
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL ebr_xrPathToString(XrInstance instance, XrPath path,
                                              uint32_t bufferCapacityInput,
                                              uint32_t *bufferCountOutput, char *buffer)
{
	EBR_LOCKED(path_to_string(instance, path, bufferCapacityInput, bufferCountOutput, buffer));
}

const ebr_proc ebr_path_procs[] = {
	EBR_PROC(xrStringToPath),
	EBR_PROC(xrPathToString),
	EBR_PROC_END,
};

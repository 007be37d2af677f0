#include "shm_name.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool ebl_shm_prefix_valid(const char *prefix)
{
	if (prefix == NULL || prefix[0] == '\0')
		return false;
	size_t n = 0;
	for (const char *c = prefix; *c != '\0'; c++, n++) {
		bool ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
			(*c >= '0' && *c <= '9') || *c == '_' || *c == '.';
		if (!ok || n >= EBL_SHM_PREFIX_MAX)
			return false;
	}
	return true;
}

bool ebl_shm_name_format(const char *prefix, uid_t uid, pid_t pid, char *out_name, size_t size)
{
	if (!ebl_shm_prefix_valid(prefix) || pid <= 0)
		return false;
	int n = snprintf(out_name, size, "/%s-%lu-%ld", prefix, (unsigned long)uid, (long)pid);
	return n > 0 && (size_t)n < size;
}

static bool parse_decimal(const char *s, char end, unsigned long long *out_value, const char **out_rest)
{
	if (*s < '0' || *s > '9')
		return false;
	unsigned long long v = 0;
	for (; *s >= '0' && *s <= '9'; s++) {
		if (v > (~0ull - 9) / 10)
			return false;
		v = v * 10 + (unsigned long long)(*s - '0');
	}
	if (*s != end)
		return false;
	*out_value = v;
	*out_rest = s;
	return true;
}

bool ebl_shm_name_parse(const char *prefix, uid_t uid, const char *entry, pid_t *out_pid)
{
	if (!ebl_shm_prefix_valid(prefix) || entry == NULL)
		return false;
	size_t len = strlen(prefix);
	if (strncmp(entry, prefix, len) != 0 || entry[len] != '-')
		return false;
	unsigned long long entry_uid, entry_pid;
	const char *rest;
	if (!parse_decimal(entry + len + 1, '-', &entry_uid, &rest) || entry_uid != (unsigned long long)uid)
		return false;
	if (!parse_decimal(rest + 1, '\0', &entry_pid, &rest) || entry_pid == 0 || entry_pid > 0x7fffffffull)
		return false;
	*out_pid = (pid_t)entry_pid;
	return true;
}

/* The fields of /proc/<pid>/stat after "pid (comm) ": comm may hold spaces
 * and parentheses, so they start after the last ')'. */
static bool read_stat(pid_t pid, char *buf, size_t size, const char **out_fields)
{
	char path[64];
	snprintf(path, sizeof(path), "/proc/%ld/stat", (long)pid);
	FILE *f = fopen(path, "re");
	if (f == NULL)
		return false;
	size_t n = fread(buf, 1, size - 1, f);
	fclose(f);
	buf[n] = '\0';
	const char *close = strrchr(buf, ')');
	if (close == NULL || close[1] != ' ' || close[2] == '\0')
		return false;
	*out_fields = close + 2;
	return true;
}

/* A zombie still answers kill(pid, 0); /proc says whether it has exited. */
static bool is_zombie(pid_t pid)
{
	char buf[1024];
	const char *fields;
	return read_stat(pid, buf, sizeof(buf), &fields) && (fields[0] == 'Z' || fields[0] == 'X');
}

bool ebl_shm_process_start(pid_t pid, uint64_t *out_ticks)
{
	char buf[1024];
	const char *p;
	if (pid <= 0 || !read_stat(pid, buf, sizeof(buf), &p))
		return false;
	/* p is field 3 (state); starttime is field 22 */
	for (int field = 3; field < 22; field++) {
		p = strchr(p, ' ');
		if (p == NULL)
			return false;
		p++;
	}
	char *end;
	unsigned long long ticks = strtoull(p, &end, 10);
	if (end == p || (*end != ' ' && *end != '\0'))
		return false;
	*out_ticks = ticks;
	return true;
}

bool ebl_shm_writer_alive(pid_t pid, uint64_t start_ticks)
{
	if (!ebl_shm_pid_alive(pid))
		return false;
	uint64_t now;
	return start_ticks == 0 || !ebl_shm_process_start(pid, &now) || now == start_ticks;
}

bool ebl_shm_pid_alive(pid_t pid)
{
	if (pid <= 0)
		return false;
	if (kill(pid, 0) != 0 && errno != EPERM)
		return false;
	return !is_zombie(pid);
}

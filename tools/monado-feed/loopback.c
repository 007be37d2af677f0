/* Loopback-only TCP connection for the Monado feeder. */
#include "loopback.h"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

typedef struct parsed_address {
	int family;
	struct sockaddr_storage storage;
	socklen_t length;
} parsed_address;

static bool parse(const char *address, uint16_t port, parsed_address *out)
{
	memset(out, 0, sizeof(*out));
	if (strcmp(address, "localhost") == 0)
		address = "127.0.0.1";
	struct sockaddr_in *v4 = (struct sockaddr_in *)&out->storage;
	if (inet_pton(AF_INET, address, &v4->sin_addr) == 1) {
		if ((ntohl(v4->sin_addr.s_addr) >> 24) != 127)
			return false;
		v4->sin_family = AF_INET;
		v4->sin_port = htons(port);
		out->family = AF_INET;
		out->length = sizeof(*v4);
		return true;
	}
	struct sockaddr_in6 *v6 = (struct sockaddr_in6 *)&out->storage;
	if (inet_pton(AF_INET6, address, &v6->sin6_addr) == 1) {
		const uint8_t *b = v6->sin6_addr.s6_addr;
		bool mapped_v4_loopback = IN6_IS_ADDR_V4MAPPED(&v6->sin6_addr) && b[12] == 127;
		if (!IN6_IS_ADDR_LOOPBACK(&v6->sin6_addr) && !mapped_v4_loopback)
			return false;
		v6->sin6_family = AF_INET6;
		v6->sin6_port = htons(port);
		out->family = AF_INET6;
		out->length = sizeof(*v6);
		return true;
	}
	return false;
}

bool ebt_loopback_address_ok(const char *address)
{
	parsed_address parsed;
	return address != NULL && parse(address, 0, &parsed);
}

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int ebt_loopback_connect(const char *address, uint16_t port, double wait_seconds,
                         char *err, size_t err_size)
{
	parsed_address parsed;
	if (address == NULL || !parse(address, port, &parsed)) {
		snprintf(err, err_size,
		         "refusing to connect to \"%s\": only loopback addresses (127.0.0.0/8, ::1, "
		         "localhost) are allowed, because Monado's remote hub listens on all interfaces "
		         "and obeys anyone; run Monado in a private network namespace (docs/monado.md)",
		         address ? address : "(null)");
		return -1;
	}

	double deadline = now_seconds() + (wait_seconds > 0.0 ? wait_seconds : 0.0);
	for (;;) {
		int fd = socket(parsed.family, SOCK_STREAM | SOCK_CLOEXEC, 0);
		if (fd < 0) {
			snprintf(err, err_size, "socket: %s", strerror(errno));
			return -1;
		}
		if (connect(fd, (struct sockaddr *)&parsed.storage, parsed.length) == 0) {
			int one = 1;
			/* Packets are small and must arrive when sent, as Monado's own client does. */
			setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
			return fd;
		}
		int error = errno;
		close(fd);
		if (error != ECONNREFUSED || now_seconds() >= deadline) {
			snprintf(err, err_size,
			         "cannot connect to %s port %u: %s (is Monado running with "
			         "P_OVERRIDE_ACTIVE_CONFIG=remote and this port in config_v0.json?)",
			         address, (unsigned)port, strerror(error));
			return -1;
		}
		struct timespec pause = {0, 100 * 1000 * 1000};
		nanosleep(&pause, NULL);
	}
}

/* Blocking packet I/O with the remote hub; the greeting has a deadline so a
 * listener that is not Monado cannot hang the feeder. */
#include "remote_stream.h"

#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static bool read_packet(int fd, double deadline, uint8_t bytes[EBT_REMOTE_PACKET_SIZE],
                        const char *which, char *err, size_t err_size)
{
	size_t have = 0;
	while (have < EBT_REMOTE_PACKET_SIZE) {
		double left = deadline - now_seconds();
		if (left <= 0.0) {
			snprintf(err, err_size, "the hub sent %zu of the 376 bytes of its %s packet within "
			         "the time allowed: not a Monado remote hub?", have, which);
			return false;
		}
		struct pollfd p = {.fd = fd, .events = POLLIN};
		int r = poll(&p, 1, (int)(left * 1000.0) + 1);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			snprintf(err, err_size, "poll: %s", strerror(errno));
			return false;
		}
		if (r == 0)
			continue;
		ssize_t n = recv(fd, bytes + have, EBT_REMOTE_PACKET_SIZE - have, 0);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			snprintf(err, err_size, "the hub closed the connection after %zu bytes of its %s "
			         "packet%s%s", have, which, n < 0 ? ": " : "", n < 0 ? strerror(errno) : "");
			return false;
		}
		have += (size_t)n;
	}
	return true;
}

bool ebt_remote_read_greeting(int fd, double timeout_seconds, ebt_remote_data *out_reset,
                              ebt_remote_data *out_latest, char *err, size_t err_size)
{
	double deadline = now_seconds() + timeout_seconds;
	uint8_t bytes[EBT_REMOTE_PACKET_SIZE];
	char why[256];
	if (!read_packet(fd, deadline, bytes, "reset", err, err_size))
		return false;
	if (!ebt_remote_decode(bytes, out_reset, why, sizeof(why))) {
		snprintf(err, err_size, "reset packet: %s", why);
		return false;
	}
	if (!read_packet(fd, deadline, bytes, "latest", err, err_size))
		return false;
	if (!ebt_remote_decode(bytes, out_latest, why, sizeof(why))) {
		snprintf(err, err_size, "latest packet: %s", why);
		return false;
	}
	return true;
}

bool ebt_remote_send(int fd, const ebt_remote_data *data, char *err, size_t err_size)
{
	uint8_t bytes[EBT_REMOTE_PACKET_SIZE];
	ebt_remote_encode(data, bytes);
	size_t sent = 0;
	while (sent < sizeof(bytes)) {
		ssize_t n = send(fd, bytes + sent, sizeof(bytes) - sent, MSG_NOSIGNAL);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			snprintf(err, err_size, "the hub closed the connection: %s",
			         n < 0 ? strerror(errno) : "no progress");
			return false;
		}
		sent += (size_t)n;
	}
	return true;
}

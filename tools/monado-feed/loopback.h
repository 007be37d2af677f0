/* TCP to loopback only. Monado's remote hub listens on every interface and
 * takes whatever it is sent, so the feeder never talks to another host: run
 * Monado in a private network namespace and feed it there (docs/monado.md). */
#ifndef EMBODY_LOOPBACK_H
#define EMBODY_LOOPBACK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* True for numeric 127.0.0.0/8, ::1, ::ffff:127.x.y.z and the name
 * "localhost"; no name is ever looked up. */
bool ebt_loopback_address_ok(const char *address);

/* A connected TCP socket, or -1 with a message. Retries a refused connection
 * until `wait_seconds` have passed (0: one try). */
int ebt_loopback_connect(const char *address, uint16_t port, double wait_seconds,
                         char *err, size_t err_size);

#endif

/* Whole packets over a connected socket to Monado's remote hub. */
#ifndef EMBODY_REMOTE_STREAM_H
#define EMBODY_REMOTE_STREAM_H

#include "remote_packet.h"

/* The two packets the hub sends on connect (its reset state, then its latest),
 * each checked for the mndrmt3 header. Gives up after timeout_seconds. */
bool ebt_remote_read_greeting(int fd, double timeout_seconds, ebt_remote_data *out_reset,
                              ebt_remote_data *out_latest, char *err, size_t err_size);

/* Writes one packet completely; false (with a message) if the hub went away. */
bool ebt_remote_send(int fd, const ebt_remote_data *data, char *err, size_t err_size);

#endif

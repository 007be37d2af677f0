/* Config checking: every eb_config that reaches the avatar passes through here. */
#ifndef EMBODY_CONFIG_SANITIZE_H
#define EMBODY_CONFIG_SANITIZE_H

#include "embody/avatar.h"

/* Copies `config` to `out_config`, replacing each unusable field (unknown enum,
 * non-finite or out-of-range number, zero quaternion) by its default. Returns
 * the number of fields replaced. */
int eb_config_sanitize(const eb_config *config, eb_config *out_config);

#endif

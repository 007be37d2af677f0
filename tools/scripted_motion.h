/* A scripted upper-body motion as a function of time: reaching, arms crossed,
 * turning, looking down, crouching. Shared by embody-demo, embody-bench and the
 * solver tests; the same t always gives the same input. */
#ifndef EMBODY_TOOLS_SCRIPTED_MOTION_H
#define EMBODY_TOOLS_SCRIPTED_MOTION_H

#include "embody/avatar.h"

/* The motion loops with this period. */
#define EBT_MOTION_SECONDS 30.0

/* The input at time `t` seconds (looped) for a user of `body` (NULL: the default
 * body), with devices offset from the joints as `config` says (NULL: defaults). */
void ebt_scripted_motion(double t, const eb_body *body, const eb_config *config, eb_input *out_input);

/* "reaching", "arms crossed", "turning", "looking down" or "crouching". */
const char *ebt_scripted_motion_phase(double t);

#endif

/* A snapshot as one JSON object: the line format of `embody-dump`, which is
 * also the client's `--avatar` line format that `embody-view` reads:
 * {"pid", "frame", "time", "active", "calibration_state", "body":{...},
 *  "skeleton_changed", "joints":[{"name","id","position":[3],"orientation":[4],"flags"}]} */
#ifndef EBT_SHM_JSON_H
#define EBT_SHM_JSON_H

#include <cjson/cJSON.h>

#include "shm_reader.h"

#ifdef __cplusplus
extern "C" {
#endif

/* NULL when out of memory. cJSON_Delete() it. */
cJSON *ebt_shm_snapshot_to_json(const ebt_shm_snapshot *snapshot);

/* "idle_calibrated", ...; "unknown" out of range. */
const char *ebt_calibration_state_name(uint32_t state);

#ifdef __cplusplus
}
#endif

#endif

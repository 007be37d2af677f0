# Owned by area sections; edit only your own section.

# --- config and profile (cJSON, no OpenXR): shared by the layer, tools and tests
layer_config_sources = files(
)

# --- shared-memory block writer (no OpenXR)
layer_shm_sources = files(
)

# --- the API layer

# Owned by area sections; edit only your own section.

# --- config and profile (cJSON, no OpenXR): shared by the layer, tools and tests
layer_config_sources = files(
  'profile.c',
  'profile_store.c',
  'config.c',
  'log.c',
)
layer_config_inc = include_directories('.')
embody_config_lib = static_library('embody_config', layer_config_sources,
  include_directories: layer_config_inc,
  dependencies: [solver_dep, cjson_dep],
  pic: true)
embody_config_dep = declare_dependency(link_with: embody_config_lib,
  include_directories: layer_config_inc,
  dependencies: [solver_dep, cjson_dep])

# --- shared-memory block writer (no OpenXR) [shm area]
layer_shm_sources = files(
  'shm_name.c',
  'shm_writer.c',
)
layer_shm_inc = include_directories('.')
layer_shm_lib = static_library('embody_shm', layer_shm_sources,
  include_directories: [layer_shm_inc, solver_inc],
  dependencies: [cglm_dep, threads_dep, rt_dep],
  pic: true)
layer_shm_dep = declare_dependency(link_with: layer_shm_lib,
  include_directories: [layer_shm_inc, solver_inc],
  dependencies: [cglm_dep, threads_dep, rt_dep])

# --- the API layer

# Each area owns one section; edit only inside your own. Executables are built
# here (not in subdirs) so they land in build/tools/.

# --- trace format library [replay area]

# --- replay runtime [replay area]

# --- embody-client [replay area]

# --- bvh2trace [bvh area]

# --- embody-demo, embody-bench [solver area]

# --- shared-memory reader, embody-dump, embody-view [shm area]

# --- layer manifests [layer area]

#!/bin/sh
# monado_probe (the Monado suite's headless application: no frame loop, times
# from xrConvertTimespecTimeToTimeKHR) tried on embody's replay runtime, which
# offers XR_MND_headless and XR_KHR_convert_timespec_time too: with the layer
# the avatar it reads through XR_EMBODYX_avatar_pose is active and whole, its
# own actions and grips are as without the layer, and the layer logs no error.
# args: monado_probe monado_check replay-runtime-manifest layer-manifest-dir trace
set -eu
probe=$1 check=$2
export XR_RUNTIME_JSON="$3" XR_API_LAYER_PATH="$4" EMBODY_REPLAY_TRACE="$5"
fail() { echo "FAIL: $*" >&2; exit 1; }

work=$(mktemp -d /tmp/embody-monado-probe-XXXXXX)
trap 'rm -rf "$work"' EXIT
export XDG_STATE_HOME="$work/state" XDG_CONFIG_HOME="$work/config" EMBODY_LOG=info
unset EMBODY_CONFIG EMBODY_REPLAY_FAST EMBODY_REPLAY_LOOP XR_ENABLE_API_LAYERS
mkdir -p "$XDG_STATE_HOME" "$XDG_CONFIG_HOME"

"$probe" --frames 90 >"$work/plain.jsonl" 2>"$work/plain.err" || fail "probe without the layer: $(cat "$work/plain.err")"
[ "$(grep -c '"sync":"XR_SUCCESS"' "$work/plain.jsonl")" -eq 90 ] || fail "probe without the layer: not 90 synced frames"
if "$probe" --frames 1 --avatar "$work/none.jsonl" >/dev/null 2>"$work/none.err"; then
	fail "the probe asked for the avatar extension without the layer and did not fail"
fi
grep -q "XR_EMBODYX_avatar_pose is not offered" "$work/none.err" || fail "probe said: $(cat "$work/none.err")"

export XR_ENABLE_API_LAYERS=XR_APILAYER_NOVENDOR_embody
EMBODY_LOG_FILE="$work/layer.log" "$probe" --frames 270 --avatar "$work/avatar.jsonl" \
	>"$work/layer.jsonl" 2>"$work/layer.err" || fail "probe with the layer: $(tail -3 "$work/layer.err")"
[ "$(grep -c . "$work/avatar.jsonl")" -eq 270 ] || fail "not one avatar line per frame"
"$check" avatar "$work/avatar.jsonl" --head-y 1.0 1.9 || fail "the avatar of a headless application"
# the probe's two runs locate the moving trace at slightly different times
"$check" same-input "$work/plain.jsonl" "$work/layer.jsonl" 0.1 || fail "the application's input with the layer"
grep -q 'extension enabled' "$work/layer.log" || fail "the layer did not see the extension: $(cat "$work/layer.log")"
if grep '^embody error:' "$work/layer.log" >&2; then fail "the layer logged errors"; fi
echo "ok: a headless application without a frame loop gets an active avatar and keeps its input"

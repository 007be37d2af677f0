#!/bin/sh
# The `monado` suite: embody's layer on a real Monado runtime.
#
#   MONADO_RUNTIME_JSON=/path/to/openxr_monado.json meson test --suite monado
#
# Without MONADO_RUNTIME_JSON this reports SKIPPED (exit 77) and says why: it
# never passes without having run. With it, and only then, it:
#   1. enters a private network namespace with loopback alone (unshare -n, or
#      -r -n unprivileged), because Monado's remote hub listens on every
#      interface and obeys whoever connects;
#   2. takes the bundled trace (tests/data/cmu_01_01_short.trace.json: a
#      T-pose calibration with two A presses, then 3 s of CMU 01_01 walking);
#   3. reference: plays that trace on embody's own replay runtime with the
#      client and the layer, and reads the published avatar with embody-dump;
#   4. remote driver: starts monado-service with the null compositor and the
#      remote driver, starts monado_probe (a headless application without a
#      frame loop, as Monado's null compositor needs) with the layer, and once
#      its session runs, feeds the trace with monado-feed; the avatar the probe
#      reads through XR_EMBODYX_avatar_pose must become active, finish
#      calibration (the A presses travel through Monado's Index-as-Touch
#      bindings) and fit a body within 5 cm of the reference run's (Monado
#      delivers the newest packet a frame or so late; the capture averages
#      over that);
#   5. simulated devices: the probe without and with the layer on
#      SIMULATED_ENABLE=1 with simple controllers: the application's own
#      actions and grip locations are the same, the avatar is active with the
#      head near 1.6 m and the wrists near the still controllers, and the
#      layer logs no error.
#
# Honesty note: Monado is not packaged for Debian bookworm, so this script has
# only run here as far as the namespace and the reference run; parts 4-5
# follow Monado 25.x's documented behaviour (docs/monado.md) but have not been
# run against a Monado build. The checks (monado_check) and the probe are
# tried on the replay runtime in the monado-feed suite.
set -eu

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

if [ -z "${MONADO_RUNTIME_JSON:-}" ]; then
	skip "MONADO_RUNTIME_JSON is not set: it must name Monado's OpenXR runtime manifest" \
	     "(for example .../share/openxr/1/openxr_monado.json); Monado is not packaged for" \
	     "Debian bookworm, see docs/monado.md"
fi

command -v unshare >/dev/null || fail "unshare (util-linux) is needed for a private network namespace"
command -v ip >/dev/null || fail "ip (iproute2) is needed to bring loopback up in the namespace"

# 1. Re-enter in a private network namespace.
if [ -z "${EMBODY_MONADO_NETNS:-}" ]; then
	if [ "$(id -u)" = 0 ]; then
		EMBODY_MONADO_NETNS=1 exec unshare -n "$0" "$@"
	fi
	EMBODY_MONADO_NETNS=1 exec unshare -r -n "$0" "$@"
fi
ip link set lo up || fail "cannot bring loopback up inside the namespace"
if ip -o link show | grep -v ': lo:' | grep -q .; then
	fail "the namespace has interfaces besides loopback; refusing to start the remote hub"
fi

feeder='' client='' dump='' check='' probe='' manifests='' replay='' trace=''
while [ $# -gt 0 ]; do
	case "$1" in
	--feeder) feeder=$2 ;;
	--client) client=$2 ;;
	--dump) dump=$2 ;;
	--trace) trace=$2 ;;
	--check) check=$2 ;;
	--probe) probe=$2 ;;
	--layer-manifests) manifests=$2 ;;
	--replay-runtime) replay=$2 ;;
	*) fail "unknown option $1" ;;
	esac
	shift 2
done

# From here on the user asked for the Monado suite: a missing piece is a
# failure with a message, not a skip.
[ -f "$MONADO_RUNTIME_JSON" ] || fail "MONADO_RUNTIME_JSON=$MONADO_RUNTIME_JSON is not a file"
for tool in "$feeder" "$client" "$dump" "$check" "$probe"; do
	if [ -z "$tool" ] || [ ! -x "$tool" ]; then
		fail "a tool the suite needs is not built: '$tool' (monado-feed, embody-client, embody-dump, monado_check, monado_probe)"
	fi
done
[ -d "$manifests" ] || fail "layer manifest directory missing (--layer-manifests '$manifests')"
[ -f "$replay" ] || fail "replay runtime manifest missing (--replay-runtime '$replay')"
[ -r "$trace" ] || fail "the bundled trace is missing (--trace '$trace')"
work=$(mktemp -d /tmp/embody-monado-XXXXXX)
pids=
stop_all() {
	for p in $pids; do kill "$p" 2>/dev/null || true; done
	for p in $pids; do wait "$p" 2>/dev/null || true; done
	pids=
}
trap 'stop_all; rm -rf "$work"' EXIT INT TERM

export XDG_RUNTIME_DIR="$work/run"    # Monado's IPC socket, away from a running service
export XDG_CONFIG_HOME="$work/config" # Monado's config_v0.json; no embody config
# Each run gets its own XDG_STATE_HOME: a profile the layer saved after one
# calibration must not make the next run look calibrated.
export XR_API_LAYER_PATH="$manifests"
export EMBODY_LOG=info
unset EMBODY_CONFIG
mkdir -p "$XDG_RUNTIME_DIR" "$XDG_CONFIG_HOME/monado" "$work/ref-state" "$work/remote-state" \
	"$work/sim-state"
chmod 700 "$XDG_RUNTIME_DIR"
layer_on() { export XR_ENABLE_API_LAYERS=XR_APILAYER_NOVENDOR_embody; }
layer_off() { unset XR_ENABLE_API_LAYERS; }

# 3. Reference on the replay runtime (real-time pacing, 90 Hz, 7 s).
layer_on
XDG_STATE_HOME="$work/ref-state" XR_RUNTIME_JSON="$replay" EMBODY_REPLAY_TRACE="$trace" \
	EMBODY_LOG_FILE="$work/ref-layer.log" \
	"$client" --frames 630 >"$work/ref-client.jsonl" 2>"$work/ref-client.err" &
ref_pid=$!
pids="$pids $ref_pid"
"$dump" --follow --pid "$ref_pid" --wait 20 --interval 20 >"$work/ref-dump.jsonl" 2>"$work/ref-dump.err" || true
wait "$ref_pid" || fail "reference: the client failed on the replay runtime: $(tail -3 "$work/ref-client.err")"
pids=
"$check" avatar "$work/ref-dump.jsonl" --calibrated || fail "reference run on the replay runtime"

# Monado from here on.
export XR_RUNTIME_JSON="$MONADO_RUNTIME_JSON"
export XRT_COMPOSITOR_NULL=1
runtime_dir=$(dirname "$MONADO_RUNTIME_JSON")
service=${MONADO_SERVICE:-}
if [ -z "$service" ]; then
	for c in "$runtime_dir/../../../bin/monado-service" "$runtime_dir/../../bin/monado-service" \
	         "$runtime_dir/src/xrt/targets/service/monado-service" "$(command -v monado-service || true)"; do
		if [ -n "$c" ] && [ -x "$c" ]; then service=$c; break; fi
	done
fi

start_service() { # $1: name for the log
	[ -n "$service" ] || return 0 # a Monado built to run inside the application
	"$service" >"$work/$1-service.log" 2>&1 &
	pids="$pids $!"
	i=0
	while [ ! -S "$XDG_RUNTIME_DIR/monado_comp_ipc" ]; do
		i=$((i + 1))
		[ $i -le 200 ] || fail "$1: monado-service did not start: $(tail -5 "$work/$1-service.log")"
		sleep 0.1
	done
}

stop_service() {
	stop_all
	rm -f "$XDG_RUNTIME_DIR/monado_comp_ipc"
}

no_layer_errors() { # $1: layer log
	if grep '^embody error:' "$1" >&2; then fail "the layer logged errors ($1)"; fi
}

# 4. The remote driver, fed from the trace once the probe's session runs.
printf '{"remote": {"version": 0, "port": 4242, "view_count": 2}}\n' \
	>"$XDG_CONFIG_HOME/monado/config_v0.json"
export P_OVERRIDE_ACTIVE_CONFIG=remote
start_service remote
layer_on
XDG_STATE_HOME="$work/remote-state" EMBODY_LOG_FILE="$work/remote-layer.log" "$probe" --frames 900 --avatar "$work/remote-avatar.jsonl" \
	>"$work/remote-probe.jsonl" 2>"$work/remote-probe.err" &
probe_pid=$!
pids="$pids $probe_pid"
i=0
until grep -q '"frame":' "$work/remote-probe.jsonl" 2>/dev/null; do
	i=$((i + 1))
	[ $i -le 300 ] || fail "remote: the probe's session never ran on Monado: $(tail -3 "$work/remote-probe.err")"
	sleep 0.1
done
"$feeder" "$trace" --port 4242 --wait 10 >"$work/feed.out" 2>"$work/feed.err" &
feeder_pid=$!
pids="$pids $feeder_pid"
wait "$probe_pid" || fail "remote: the probe failed on Monado: $(tail -3 "$work/remote-probe.err")"
wait "$feeder_pid" || fail "remote: monado-feed: $(cat "$work/feed.err")"
"$check" avatar "$work/remote-avatar.jsonl" --calibrated --head-y 1.0 1.9 || fail "remote driver"
"$check" body "$work/ref-dump.jsonl" "$work/remote-avatar.jsonl" 0.05 || fail "remote driver"
no_layer_errors "$work/remote-layer.log"
stop_service
unset P_OVERRIDE_ACTIVE_CONFIG
echo "ok: remote driver: the avatar fed through Monado calibrated like the replay runtime's"

# 5. Simulated devices.
export SIMULATED_ENABLE=1 SIMULATED_LEFT=simple SIMULATED_RIGHT=simple
start_service simulated
layer_off
XDG_STATE_HOME="$work/sim-state" "$probe" --profile simple --frames 180 >"$work/sim-plain.jsonl" 2>"$work/sim-plain.err" ||
	fail "simulated: the probe failed without the layer: $(tail -3 "$work/sim-plain.err")"
layer_on
XDG_STATE_HOME="$work/sim-state" EMBODY_LOG_FILE="$work/sim-layer.log" "$probe" --profile simple --frames 180 --avatar "$work/sim-avatar.jsonl" \
	>"$work/sim-layer.jsonl" 2>"$work/sim-layer.err" ||
	fail "simulated: the probe failed with the layer: $(tail -3 "$work/sim-layer.err")"
"$check" same-input "$work/sim-plain.jsonl" "$work/sim-layer.jsonl" 0.001 || fail "simulated devices"
"$check" avatar "$work/sim-avatar.jsonl" --head-y 1.3 1.9 --hand left -0.2 1.3 -0.5 0.3 || fail "simulated devices"
"$check" avatar "$work/sim-avatar.jsonl" --hand right 0.2 1.3 -0.5 0.3 || fail "simulated devices"
no_layer_errors "$work/sim-layer.log"
stop_service
echo "ok: simulated devices: same application input, plausible skeleton, no layer errors"
exit 0

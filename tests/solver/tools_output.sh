#!/usr/bin/env bash
# The solver tools keep their promised output: embody-bench ends with
# `step_ns_median=<N>`, embody-demo prints every joint once per second and
# both refuse unknown options with exit status 2.
set -euo pipefail
demo=$1 bench=$2

last=$("$bench" --steps 1000 --solver fabrik --estimator slerp | tail -n 1)
[[ $last =~ ^step_ns_median=[0-9]+$ ]] || { echo "bench last line: '$last'" >&2; exit 1; }

out=$("$demo" --seconds 3 --solver ccd)
blocks=$(grep -c '^t=' <<<"$out")
[ "$blocks" -eq 4 ] || { echo "demo printed $blocks time blocks, want 4" >&2; exit 1; }
joints=$(grep -c 'right_hand' <<<"$out")
[ "$joints" -eq 4 ] || { echo "demo printed right_hand $joints times, want 4" >&2; exit 1; }
if grep -qiE 'nan|inf' <<<"$out"; then echo "demo printed a non-finite number" >&2; exit 1; fi

for tool in "$demo" "$bench"; do
	set +e
	"$tool" --solver nonsense >/dev/null 2>&1
	rc=$?
	set -e
	[ "$rc" -eq 2 ] || { echo "$tool --solver nonsense exited $rc, want 2" >&2; exit 1; }
done

#!/bin/sh
# The bvh2trace command as a person runs it: exit codes, messages on stderr,
# the output file only on success. `test_bvh2trace_cli.sh BVH2TRACE CORPUS_DIR`.
set -u
tool=$1
corpus=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
passed=0

check() { # name, expected exit code, expected stderr text, command...
	name=$1 code=$2 text=$3
	shift 3
	"$@" >"$dir/out" 2>"$dir/err"
	got=$?
	if [ "$got" -ne "$code" ] || ! grep -q -- "$text" "$dir/err"; then
		echo "FAIL $name: exit $got (wanted $code), stderr:"
		cat "$dir/err"
		failures=$((failures + 1))
	else
		passed=$((passed + 1))
	fi
	if [ -s "$dir/out" ]; then
		echo "FAIL $name: wrote to stdout"
		failures=$((failures + 1))
	fi
}

good=$corpus/synth_collar_xyz_positions.bvh
check "converts" 0 "naming collar, up +Y, units m" \
	"$tool" "$good" -o "$dir/ok.json" --rate 30
grep -q '"format":"embody-trace"' "$dir/ok.json" || { echo "FAIL converts: no trace written"; failures=$((failures + 1)); }
check "verbose mapping" 0 "left_lower_arm   LeftElbow  *0.250 m to its child" \
	"$tool" "$good" -o "$dir/v.json" --verbose
check "units override" 0 "units cm (0.01 m)" "$tool" "$good" -o "$dir/cm.json" --units cm
check "scale override" 0 "units given (0.5 m)" "$tool" "$good" -o "$dir/s.json" --scale 0.5
check "no output named" 2 "usage: bvh2trace" "$tool" "$good"
check "unknown option" 2 "unknown option --frobnicate" "$tool" "$good" -o "$dir/x.json" --frobnicate
check "bad units" 2 "--units is one of" "$tool" "$good" -o "$dir/x.json" --units furlongs
check "bad rate" 2 "--rate needs a number, not 'fast'" "$tool" "$good" -o "$dir/x.json" --rate fast
check "rate out of range" 1 "output rate must be" "$tool" "$good" -o "$dir/x.json" --rate 0
check "missing file" 1 "no-such.bvh: No such file" "$tool" "$dir/no-such.bvh" -o "$dir/x.json"
head -n 20 "$good" >"$dir/cut.bvh"
check "truncated file" 1 'cut.bvh: line [0-9]*: .*\(end of the file\|the file ends\)' "$tool" "$dir/cut.bvh" -o "$dir/cut.json"
sed 's/LeftElbow/LeftKnuckle/' "$good" >"$dir/renamed.bvh"
check "missing arm joint" 1 "has no left_lower_arm joint" "$tool" "$dir/renamed.bvh" -o "$dir/r.json"
echo '{"left_lower_arm": "LeftKnuckle"}' >"$dir/map.json"
check "map file" 0 "naming collar" "$tool" "$dir/renamed.bvh" -o "$dir/r.json" --map "$dir/map.json"
echo '{"left_lower_arm": "Nope"}' >"$dir/bad-map.json"
check "bad map file" 1 "bad-map.json: map: left_lower_arm names 'Nope'" \
	"$tool" "$dir/renamed.bvh" -o "$dir/r.json" --map "$dir/bad-map.json"
for f in cut.json r.json x.json; do
	if [ -e "$dir/$f" ] && [ "$f" != r.json ]; then
		echo "FAIL: a failed run left $f behind"
		failures=$((failures + 1))
	fi
done
echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# CLI contract tests for tsdsim (CONTRACTS.md "Every program", `tsdsim`, episode summaries).
# Usage: bash tsdsim_cli.sh PATH_TO_TSDSIM MAPS_DIR
set -u
TSDSIM=${1:?usage: tsdsim_cli.sh PATH_TO_TSDSIM MAPS_DIR}
MAPS=${2:?usage: tsdsim_cli.sh PATH_TO_TSDSIM MAPS_DIR}
source "$(dirname "$0")/cli_lib.sh"
run() { timeout $((120 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDSIM" "$@" >"$T/out" 2>"$T/err"; RC=$?; }
one_line() { [ "$(awk 'END { print NR }' "$T/err")" = 1 ] && grep -q '^tsdsim: ' "$T/err" && grep -qF -- "$1" "$T/err"; }
json_ok() { # the summary object with the contract's fields, trials N
  "$PY" - "$1" "$T/out" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[2]))
keys = ["trials", "successes", "success_rate", "mean_object_distance_m", "mean_robot_distance_m",
        "mean_time_s", "failures", "seed", "wall_s"]
ok = all(k in d for k in keys) and d["trials"] == int(sys.argv[1]) and isinstance(d["failures"], dict)
ok = ok and d["successes"] + sum(d["failures"].values()) == d["trials"]
sys.exit(0 if ok else 1)
PYEOF
}

run --sle 6 --policy scripted --episodes 20 --seed 3 --json
check "scripted in the 6 m SLE: exit 0" is_rc 0
check "scripted: the summary JSON has the contract's fields" json_ok 20
cp "$T/out" "$T/first"
run --sle 6 --policy scripted --episodes 20 --seed 3 --json
check "same seed, same summary apart from wall time" cmp -s <(sed 's/"wall_s":[^,]*,//; s/"steps_per_s":[^}]*//' "$T/first") \
  <(sed 's/"wall_s":[^,]*,//; s/"steps_per_s":[^}]*//' "$T/out")
run --sle 6 --policy scripted --trials 20 --seed 3 --threads 2 --json
check "--trials (as --episodes) and --threads 2: the same summary apart from wall time" cmp -s <(sed 's/"wall_s":[^,]*,//; s/"steps_per_s":[^}]*//' "$T/first") \
  <(sed 's/"wall_s":[^,]*,//; s/"steps_per_s":[^}]*//' "$T/out")
run --sle 6 --policy scripted --episodes 2 --threads 0
check "--threads 0: exit 64" is_rc 64
run --sle 12 --policy scripted --courses 3 --course-fraction 1 --goal-chain 2 --episodes 4 --seed 2 --json
check "courses: exit 0, the scripted pusher gets through" "$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["trials"]==4 and d["successes"]>=3 else 1)' "$T/out"
run --sle 12 --policy scripted --courses 3 --episodes 2 --svg "$T/c.svg"
check "--courses with --svg: exit 64" one_line "not with --courses"
run --map "$MAPS/corridor.wkt" --policy scripted --courses 3 --episodes 2
check "--courses with --map: exit 64" one_line "goes with --sle"
run --sle 12 --policy scripted --course-fraction 0.5 --episodes 2
check "--course-fraction without --courses: exit 64" one_line "goes with --courses"
run --sle 8 --policy random --episodes 5 --json --svg "$T/t.svg"
check "random with --svg: exit 0" is_rc 0
check "random: summary" json_ok 5
check "the trajectory SVG renders" rsvg-convert "$T/t.svg" -o "$T/t.png"
run --map "$MAPS/corridor.wkt" --policy scripted --episodes 2 --json
check "a map: exit 0" is_rc 0
check "a map: summary" json_ok 2

run --policy scripted --episodes 5
check "neither --sle nor --map: exit 64" is_rc 64
check "neither: one line" one_line "--sle"
run --sle 6 --map "$MAPS/corridor.wkt" --policy scripted --episodes 5
check "both --sle and --map: exit 64" is_rc 64
run --sle 1 --policy scripted --episodes 5
check "--sle 1 (too small): exit 64" is_rc 64
run --sle 6 --policy scripted --episodes 0
check "--episodes 0: exit 64" is_rc 64
run --sle 6 --policy /nonexistent/model --episodes 2
check "a missing model directory: exit 66" is_rc 66
check "missing model: one line" one_line "/nonexistent/model"
run --map /nonexistent.wkt --policy scripted --episodes 2
check "a missing map: exit 66" is_rc 66
echo 'POLYGON((0 0, 10 10, 10 0, 0 10, 0 0))' >"$T/bow.wkt"
run --map "$T/bow.wkt" --policy scripted --episodes 2
check "an invalid map: exit 65" is_rc 65
run --sle 6 --policy scripted --episodes 2 --svg /nonexistent/dir/x.svg
check "an unwritable --svg: exit 73" is_rc 73
run --sle 6 --policy scripted --episodes 2 --act-epsilon 0.1
check "--act-epsilon with the scripted pusher: exit 64" is_rc 64
check "--act-epsilon with the scripted pusher: one line" one_line "--act-epsilon"
# --world: the robot and the object from a JSON file (docs/world.md).
echo '{"object": {"mass_kg": 30}}' >"$T/heavy.json"
run --sle 6 --policy scripted --episodes 20 --seed 3 --world "$T/heavy.json" --json
check "--world: exit 0" is_rc 0
check "--world: summary" json_ok 20
check "--world: a heavier pallet is another run than the default one" "$PY" -c '
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
sys.exit(0 if a["control_steps"] != b["control_steps"] or a["mean_object_distance_m"] != b["mean_object_distance_m"] else 1)' "$T/first" "$T/out"
echo '{"object": {"mass": 30}}' >"$T/typo.json"
run --sle 6 --policy scripted --episodes 2 --world "$T/typo.json"
check "--world with a typo: exit 65" is_rc 65
check "--world with a typo: one line naming the field" one_line "unknown field 'object.mass'"
run --sle 6 --policy scripted --episodes 2 --world "$T/none.json"
check "--world missing: exit 66" is_rc 66
printf 'GEOMETRYCOLLECTION(MULTIPOLYGON(((0 0, 5 0, 5 5, 0 5, 0 0)), ((10 0, 22 0, 22 12, 10 12, 10 0))), POINT(13 3), POINT(19 9))' >"$T/two_parts.wkt"
run --map "$T/two_parts.wkt" --policy scripted --episodes 1 --seed 1 --json
check "--map with the start in its second part: runs there (exit 0)" is_rc 0
run --sle 12 --policy random --episodes 2 --seed 1 --json
check "no success: the means are null, not 0" "$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["successes"] == 0 and d["mean_time_s"] is None and d["mean_object_distance_m"] is None else 1)' "$T/out"
run --sle 6 --policy scripted --episodes 1 --seed -1 --json
check "--seed -1: exit 64, not wrapped to 2^64 - 1" is_rc 64
check "--seed -1: one line" one_line "--seed: a seed is a non-negative integer"
run --help
check "--help: exit 0" is_rc 0
run --version
check "--version: exit 0" is_rc 0

run --sle 6 --policy scripted --trials 3 --html "$T/p.html" --html-trials 0,2
check "--html: exit 0, the page written" test "$RC" -eq 0 -a -s "$T/p.html"
run --sle 6 --policy scripted --trials 3 --html "$T/q.html" --html-trials 3
check "--html-trials 3 of 3 episodes: exit 64, nothing written" test "$RC" -eq 64 -a ! -e "$T/q.html"

finish

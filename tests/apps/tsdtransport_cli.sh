#!/usr/bin/env bash
# CLI contract tests for tsdtransport (CONTRACTS.md): the summary JSON and table row, shards and
# merge, and every kind of bad input with its one error line and exit code. Uses the scripted
# pusher and a small random model (make_test_model), so no training runs.
# Usage: bash tsdtransport_cli.sh PATH_TO_TSDTRANSPORT PATH_TO_MAKE_TEST_MODEL MAPS_DIR
set -u
TSDT=${1:?} MAKE=${2:?} MAPS=${3:?}
source "$(dirname "$0")/cli_lib.sh"
json_is() { "$PY" -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if ($1) else 1)" "$2"; }
absent() { [ ! -e "$1" ]; }
C=$MAPS/corridor.wkt

run "$TSDT" "$C" --policy scripted --trials 4 --seed 3 --threads 1 --json "$T/a.json" --svg "$T/a.svg" --trajectories "$T/a.csv"
check "scripted run: exit 0" is_rc 0
check "stderr: the one summary line, nothing per step" one_line "successes"
check "summary JSON has the contract's members" json_is 'all(k in d for k in ["trials","successes","success_rate","mean_object_distance_m","mean_robot_distance_m","mean_time_s","failures","seed","wall_s"]) and d["trials"]==4' "$T/a.json"
check "stdout is the Table 5 row" grep -q '^| corridor | scripted | 4 m | [0-9]*/4 (' "$T/out"
check "SVG written" grep -q '</svg>' "$T/a.svg"
check "CSV has a header and poses" "$PY" -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); sys.exit(0 if r and {"trial","robot_x","object_theta"} <= set(r[0]) else 1)' "$T/a.csv"
run "$TSDT" "$C" --policy scripted --trials 4 --seed 3 --threads 2 --json "$T/b.json"
check "two threads: the same trial results" "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["trial_results"]==b["trial_results"] and a["successes"]==b["successes"] else 1)' "$T/a.json" "$T/b.json"
run "$TSDT" "$C" --policy scripted --trials 4 --seed 3 --shard 0/2 --json "$T/s0.json"
run "$TSDT" "$C" --policy scripted --trials 4 --seed 3 --shard 1/2 --json "$T/s1.json"
check "shard 1/2: exit 0" is_rc 0
run "$TSDT" merge "$T/s0.json" "$T/s1.json" --json "$T/m.json"
check "merge: exit 0" is_rc 0
check "merged shards equal the single run" "$PY" -c '
import json,sys; a,m=(json.load(open(f)) for f in sys.argv[1:])
for d in (a,m): d.pop("wall_s"); d["run"].pop("shard")
sys.exit(0 if a==m else 1)' "$T/a.json" "$T/m.json"
# --json alone means what it means in every program: the JSON on stdout (here: no table).
run "$TSDT" "$C" --policy scripted --trials 4 --seed 3 --threads 1 --json
check "--json alone: the summary JSON on stdout, the same trials" "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["trial_results"]==b["trial_results"] else 1)' "$T/a.json" "$T/out"
run "$TSDT" merge "$T/s0.json" "$T/s1.json" --json
check "merge --json alone: the merged summary on stdout" json_is 'd["trials"]==4' "$T/out"
run "$TSDT" merge "$T/s0.json"
check "merge with a shard missing: exit 65" is_rc 65
check "merge with a shard missing: one line" one_line "in none of the files"
run "$TSDT" merge "$T/s0.json" "$T/s0.json"
check "merge with a shard twice: exit 65" is_rc 65
run "$TSDT" "$C" --policy scripted --trials 4 --seed 4 --shard 1/2 --json "$T/other.json"
run "$TSDT" merge "$T/s0.json" "$T/other.json"
check "merge of two runs: exit 65" is_rc 65
# Numbers out of range in a summary: refused before the table of trials is sized from them.
for case in 'trials_total=-1' 'trials_total=1e12' 'trials_total=5e7' 'steps=1e30'; do
  key=${case%%=*} value=${case#*=}
  "$PY" -c '
import json, sys
d = json.load(open(sys.argv[1])); key, value = sys.argv[3], float(sys.argv[4])
if key == "steps": d["trial_results"][0]["steps"] = value
else: d["run"][key] = value
json.dump(d, open(sys.argv[2], "w"))' "$T/s0.json" "$T/range.json" "$key" "$value"
  run "$TSDT" merge "$T/range.json"
  check "merge, $case: exit 65" is_rc 65
  check "merge, $case: one line naming the field" one_line "must be an integer in"
done
echo '{"trials": 2' >"$T/bad.json"
run "$TSDT" merge "$T/bad.json"
check "merge of a non-summary: exit 65" is_rc 65
run "$TSDT" merge "$T/nope.json"
check "merge of a missing file: exit 66" is_rc 66
run "$TSDT" "$C" --policy scripted --trials 2 --json -
check "--json - prints the JSON on stdout" json_is 'd["trials"]==2' "$T/out"

"$MAKE" "$T/model" || { echo "cannot make the test model" >&2; exit 70; }
"$MAKE" "$T/model12" 12 3 || { echo "cannot make the test model" >&2; exit 70; }
run "$TSDT" "$C" --policy "$T/model" --trials 1
check "--policy given a model directory: exit 64" is_rc 64
check "--policy given a model directory: one line pointing to --model" one_line "a model directory goes with --model"
run "$TSDT" "$C" --model "$T/model12" --trials 1
check "a model of 12 inputs and 3 outputs: exit 65" is_rc 65
check "a model of 12 inputs and 3 outputs: one line" one_line "its layout has 12 inputs and 3 outputs"
run "$TSDT" "$C" --model "$T/model" --lmax 3 --trials 1 --leg-steps 50 --json "$T/m1.json"
check "a model runs: exit 0" is_rc 0
check "a model in its own world: no warning" bash -c '! grep -q warning "$1"' _ "$T/err"
check "the run records how the model acted (its own act_epsilon)" json_is 'd["run"]["act_epsilon"]==0' "$T/m1.json"
run "$TSDT" "$C" --model "$T/model" --lmax 3 --trials 2 --leg-steps 50 --act-epsilon 0.5 --threads 1 --json "$T/e1.json"
check "--act-epsilon 0.5: exit 0, recorded" json_is 'd["run"]["act_epsilon"]==0.5' "$T/e1.json"
run "$TSDT" "$C" --model "$T/model" --lmax 3 --trials 2 --leg-steps 50 --act-epsilon 0.5 --threads 2 --json "$T/e2.json"
check "random actions: the same trials on two threads" "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["trial_results"]==b["trial_results"] else 1)' "$T/e1.json" "$T/e2.json"
check "random actions change the trials" "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["trial_results"][0]!=b["trial_results"][0] else 1)' "$T/m1.json" "$T/e1.json"
echo '{"object": {"mass_kg": 25}, "contacts": {"wall_friction": 0.5}}' >"$T/world.json"
run "$TSDT" "$C" --model "$T/model" --lmax 3 --trials 1 --leg-steps 50 --world "$T/world.json" --json "$T/w.json"
check "--world: exit 0" is_rc 0
check "a model in another world: a warning naming each difference" grep -q "warning: trained in another world (object.mass_kg 15.0 → 25.0, contacts.wall_friction 0.3 → 0.5)" "$T/err"
check "a model in another world: another run" "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["trial_results"][0]!=b["trial_results"][0] else 1)' "$T/m1.json" "$T/w.json"
# Models recorded before the grid floor (2026-12-25) were trained on the friction joint.
for old in noworld nogrid; do
  cp -r "$T/model" "$T/$old"
  "$PY" -c 'import json,sys; p=sys.argv[1]+"/model.json"; d=json.load(open(p))
if sys.argv[2]=="noworld": del d["world"]
else: del d["world"]["object"]["friction_grid"]
json.dump(d,open(p,"w"))' "$T/$old" "$old"
  run "$TSDT" "$C" --model "$T/$old" --lmax 3 --trials 1 --leg-steps 50
  check "a model.json of before the grid ($old): exit 0, warned of the floor" grep -q "warning: trained in another world (object.friction_grid 1 → 3)" "$T/err"
done
echo '[]' >"$T/notworld.json"
run "$TSDT" "$C" --policy scripted --trials 1 --world "$T/notworld.json"
check "a world that is not an object: exit 65" is_rc 65
run "$TSDT" "$C" --policy scripted --trials 1 --act-epsilon 0.1
check "--act-epsilon without a model: exit 64" is_rc 64
run "$TSDT" "$C" --model "$T/model" --lmax 3 --trials 1 --act-epsilon 1.5
check "--act-epsilon 1.5: exit 64" is_rc 64
run "$TSDT" "$C" --model "$T/model" --lmax 4 --lookahead 0 --trials 1 --json "$T/x.json"
check "model SLE < 2 L_max: exit 64" is_rc 64
check "model SLE < 2 L_max: one line with the reason" one_line "never saw such distances"
check "model SLE < 2 L_max: no output file" absent "$T/x.json"
run "$TSDT" "$C" --model "$T/model" --trials 1 --leg-steps 50 --json "$T/x.json"
check "pursuing, the legs may be longer than the SLE allows (default --lmax 4, a 6 m model): exit 0" is_rc 0
run "$TSDT" "$C" --model "$T/model" --lookahead 3.5 --trials 1 --json "$T/y.json"
check "model SLE < 2 lookahead: exit 64" is_rc 64
check "model SLE < 2 lookahead: one line naming --lookahead" one_line "--lookahead"
check "model SLE < 2 lookahead: no output file" absent "$T/y.json"
cp -r "$T/model" "$T/trunc"; head -c 100 "$T/model/weights.safetensors" >"$T/trunc/weights.safetensors"
run "$TSDT" "$C" --model "$T/trunc" --lmax 3 --trials 1
check "a truncated model: exit 65" is_rc 65
run "$TSDT" "$C" --model "$T/none" --trials 1
check "a missing model: exit 66" is_rc 66
run "$TSDT" "$C" --policy scripted --trials 0
check "--trials 0: exit 64" is_rc 64
run "$TSDT" "$C" --policy scripted --trials 2 --pass-radius -1
check "--pass-radius -1: exit 64" is_rc 64
check "--pass-radius -1: one line naming it" one_line "--pass-radius"
run "$TSDT" "$C" --policy scripted --trials 2 --seed 3 --threads 1 --pass-radius 0.6 --json "$T/pass.json"
check "--pass-radius 0.6: recorded in the run" json_is 'd["run"]["pass_radius_m"] == 0.6' "$T/pass.json"
check "pursuit on by default: recorded in the run" json_is 'd["run"]["lookahead_m"] == 1.5 and d["run"]["lookahead_gain"] == 1' "$T/a.json"
run "$TSDT" "$C" --policy scripted --trials 2 --lookahead -1
check "--lookahead -1: exit 64" is_rc 64
check "--lookahead -1: one line naming it" one_line "--lookahead"
run "$TSDT" "$C" --policy scripted --trials 2 --lookahead-gain nan
check "--lookahead-gain nan: exit 64" is_rc 64
check "--lookahead-gain nan: one line naming it" one_line "--lookahead-gain"
run "$TSDT" "$C" --policy scripted --trials 2 --seed 3 --threads 1 --lookahead 0 --json "$T/nopursuit.json"
check "--lookahead 0 (the paper): recorded, no gain" json_is 'd["run"]["lookahead_m"] == 0 and d["run"]["lookahead_gain"] == 0' "$T/nopursuit.json"
check "--lookahead 0: the trials differ from pursuit's" "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["trial_results"][:2]!=b["trial_results"] else 1)' "$T/a.json" "$T/nopursuit.json"
check "the default turn room widens the corridor's route: its clearance recorded" json_is 'abs(d["run"]["clearance_m"] - 1.32111) < 1e-6' "$T/a.json"
check "--lookahead 0 keeps the widened route (the turn room is on)" json_is 'abs(d["run"]["clearance_m"] - 1.32111) < 1e-6' "$T/nopursuit.json"
run "$TSDT" "$C" --policy scripted --trials 1 --seed 3 --threads 1 --turn-room 0 --json "$T/noroom.json"
check "--turn-room 0 (the paper): the asked clearance" json_is 'abs(d["run"]["clearance_m"] - 0.82111) < 1e-6' "$T/noroom.json"
run "$TSDT" "$MAPS/maze.wkt" --plan-only "$T/maze.geojson"
check "the maze, widened: auto's route, one note saying so" one_line "whose route keeps the turn room from the walls"
run "$TSDT" "$MAPS/maze.wkt" --turn-room 0 --plan-only "$T/maze0.geojson"
check "the maze, no turn room: the paper's route, no note" is_rc 0
check "the maze, no turn room: nothing on stderr" "$PY" -c 'import os,sys; sys.exit(0 if os.path.getsize(sys.argv[1]) == 0 else 1)' "$T/err"
check "the robot starts near the pallet by default: recorded in the run" json_is 'd["run"]["robot_start"] == "near"' "$T/a.json"
run "$TSDT" "$C" --policy scripted --trials 2 --robot-start beside
check "--robot-start beside: exit 64" is_rc 64
check "--robot-start beside: one line naming it" one_line "--robot-start"
run "$TSDT" "$C" --policy scripted --trials 2 --seed 3 --threads 1 --robot-start behind --json "$T/behind.json"
check "--robot-start behind: recorded in the run" json_is 'd["run"]["robot_start"] == "behind"' "$T/behind.json"
run "$TSDT" "$C" --policy scripted --trials 2 --seed 3 --threads 1 --json "$T/near.json"
check "--robot-start behind: other trials than near's of the same seed" "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["trial_results"]!=b["trial_results"] else 1)' "$T/near.json" "$T/behind.json"
run "$TSDT" "$C" --policy scripted --trials 2 --seed 3 --threads 1 --shard 0/2 --json "$T/near0.json"
run "$TSDT" "$C" --policy scripted --trials 2 --seed 3 --threads 1 --shard 1/2 --robot-start behind --json "$T/behind1.json"
run "$TSDT" merge "$T/near0.json" "$T/behind1.json"
check "merge: shards of two robot starts are not one run (exit 65)" is_rc 65
check "merge: shards of two robot starts: one line saying what must agree" one_line "robot start"
for bad in 2/2 x 1/0 -1/2; do
  run "$TSDT" "$C" --policy scripted --trials 2 --shard "$bad"
  check "--shard $bad: exit 64" is_rc 64
done
run "$TSDT" "$C"
check "no policy: exit 64" is_rc 64
run "$TSDT" "$C" --policy scripted --model "$T/model"
check "both --policy and --model: exit 64" is_rc 64
run "$TSDT" "$C" --policy random
check "--policy random: exit 64" is_rc 64
printf 'POLYGON((0 0, 10 0, 0 10, 10 10, 0 0))' >"$T/bowtie.wkt"
run "$TSDT" "$T/bowtie.wkt" --policy scripted --trials 1 --start 1,1 --goal 2,2 --json "$T/y.json"
check "an invalid map: exit 65" is_rc 65
check "an invalid map: one line" one_line "invalid map"
check "an invalid map: no output file" absent "$T/y.json"
printf 'GEOMETRYCOLLECTION(POLYGON((0 0, 20 0, 20 3, 10 3, 10 0.9, 9.5 0.9, 9.5 3, 0 3, 0 0)), POINT(2 1.5), POINT(18 1.5))' >"$T/narrow.wkt"
run "$TSDT" "$T/narrow.wkt" --policy scripted --trials 1
check "no feasible route: exit 1" is_rc 1
check "no feasible route: one line" one_line "no feasible route"
check "no feasible route: said once" test "$(grep -o 'no feasible route' "$T/err" | wc -l)" = 1
run "$TSDT" "$T/missing.wkt" --policy scripted
check "a missing map: exit 66" is_rc 66
run "$TSDT" "$C" --policy scripted --trials 1 --json /nonexistent/dir/x.json
check "an unwritable output: exit 73" is_rc 73
run "$TSDT" --help
check "--help: exit 0" is_rc 0
run "$TSDT" --version
check "--version: exit 0" is_rc 0

# --html: the page, and its trial list checked before anything runs
run "$TSDT" "$C" --policy scripted --trials 4 --seed 3 --threads 1 --html "$T/p.html" --html-trials 1,3
check "--html: exit 0, a page holding trials 1 and 3" "$PY" -c 'import json,re,sys; h=open(sys.argv[1]).read(); d=json.loads(re.search(r"id=\"tsd-data\">(.*?)</script>", h, re.S).group(1)); sys.exit(0 if [t["index"] for t in d["trials"]]==[1,3] else 1)' "$T/p.html"
run "$TSDT" "$C" --policy scripted --trials 4 --html "$T/q.html" --html-trials 4
check "--html-trials 4 of 4 trials: exit 64" is_rc 64
check "--html-trials 4 of 4 trials: one line naming the trials run" one_line "trial 4 is not run: the trials are 0 to 3"
check "--html-trials 4 of 4 trials: no page" absent "$T/q.html"
run "$TSDT" "$C" --policy scripted --trials 4 --shard 0/2 --html "$T/q.html" --html-trials 1
check "--html-trials 1 in shard 0/2: exit 64" is_rc 64
run "$TSDT" "$C" --policy scripted --trials 4 --html "$T/q.html" --html-trials 1,x
check "--html-trials 1,x: exit 64, one line" one_line "is not auto, all, or trial indices"
run "$TSDT" "$C" --plan-only "$T/r.geojson" --html "$T/q.html"
check "--plan-only with --html: exit 64" is_rc 64

finish

#!/usr/bin/env bash
# CLI contract tests for tsdtrain (CONTRACTS.md "Models", `tsdtrain`): evaluating model
# directories, refusing bad ones, bad usage. A model is made here by the test binary
# `make_test_model` (a small random network), so no training runs.
# Usage: bash tsdtrain_cli.sh PATH_TO_TSDTRAIN PATH_TO_TSDSIM PATH_TO_MAKE_TEST_MODEL
set -u
TSDTRAIN=${1:?} TSDSIM=${2:?} MAKE=${3:?}
source "$(dirname "$0")/cli_lib.sh"

"$MAKE" "$T/model" || { echo "cannot make the test model" >&2; exit 70; }
run "$TSDTRAIN" --eval "$T/model" --sle 6 --trials 3 --seed 2 --json
check "--eval: exit 0" is_rc 0
check "--eval: summary JSON with 3 trials" "$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["trials"]==3 and "success_rate" in d else 1)' "$T/out"
run "$TSDSIM" --sle 6 --policy "$T/model" --episodes 2 --json
check "tsdsim runs a model directory" is_rc 0
check "weights.safetensors reads in Python" "$PY" -c '
import json, struct, sys
b = open(sys.argv[1], "rb").read(); n = struct.unpack("<Q", b[:8])[0]; h = json.loads(b[8:8 + n])
t = h["layers.0.weight"]; sys.exit(0 if t["dtype"] == "F32" and len(t["shape"]) == 2 else 1)' "$T/model/weights.safetensors"

cp -r "$T/model" "$T/trunc"
head -c 100 "$T/model/weights.safetensors" >"$T/trunc/weights.safetensors"
run "$TSDTRAIN" --eval "$T/trunc" --sle 6 --trials 2
check "a truncated model: exit 65" is_rc 65
check "a truncated model: one line naming the file" one_line "weights.safetensors"
cp -r "$T/model" "$T/corrupt"
echo '{"format": "tsd-model"' >"$T/corrupt/model.json"
run "$TSDTRAIN" --eval "$T/corrupt" --sle 6 --trials 2
check "a corrupt model.json: exit 65" is_rc 65
run "$TSDTRAIN" --eval "$T/none" --sle 6 --trials 2
check "a missing model: exit 66" is_rc 66
run "$TSDTRAIN" --eval "$T/model" --trials 2 --json
check "--eval without --sle: the model's own 6 m SLE (exit 0)" is_rc 0
run "$TSDTRAIN" --eval "$T/model" --sle 12 --trials 2
check "--eval --sle 12 of a 6 m model: exit 64" is_rc 64
check "--eval --sle 12 of a 6 m model: one line" one_line "12 m is larger than the 6 m SLE"
run "$TSDTRAIN" --eval "$T/model" --sle 6 --trials 7 --seed 2 --json
cp "$T/out" "$T/eval1.json"
run "$TSDTRAIN" --eval "$T/model" --sle 6 --trials 7 --seed 2 --threads 3 --json
check "--eval --threads 3: the same summary as one thread" "$PY" -c '
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
for d in (a, b): d.pop("wall_s"); d.pop("steps_per_s", None)
sys.exit(0 if a == b else 1)' "$T/eval1.json" "$T/out"
run "$TSDTRAIN" --eval "$T/model" --sle 6 --trials 3 --seed 2 --act-epsilon 1 --json
check "--eval --act-epsilon 1 (every action random): exit 0, no success" "$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["trials"]==3 and d["successes"]==0 else 1)' "$T/out"
run "$TSDTRAIN" --sle 6 --out "$T/x" --act-epsilon 0.1
check "--act-epsilon without --eval: exit 64" is_rc 64
run "$TSDTRAIN" --sle 6
check "training without --out: exit 64" is_rc 64
run "$TSDTRAIN" --sle 6 --out "$T/x" --preset bogus
check "--preset bogus: exit 64" is_rc 64
run "$TSDTRAIN" --sle 6 --out "$T/x" --set no_such=1
check "--set with an unknown field: exit 64" is_rc 64
check "--set with an unknown field: one line naming it" one_line "no training field 'no_such'"
run "$TSDTRAIN" --sle 6 --out "$T/x" --set batch=0
check "--set batch=0: exit 64 naming the rule" one_line "batch: must be ≥ 1, got 0"
check "--set batch=0: nothing written" test ! -e "$T/x"
run "$TSDTRAIN" --eval "$T/model" --sle 6 --trials 2 --set her_goals=1
check "--eval with --set: exit 64" one_line "evaluates a model as it is"
# An SLE-only flag: out of range, with --end-to-end and with --resume are each refused.
sle_only_flag() { # sle_only_flag FLAG BAD GOOD
  run "$TSDTRAIN" --sle 6 --out "$T/x" "$1" "$2"
  check "$1 $2: exit 64" is_rc 64
  run "$TSDTRAIN" --map "$T/never_read.wkt" --end-to-end --out "$T/x" "$1" "$3"
  check "$1 with --end-to-end: one line" one_line "is for the SLE"
  run "$TSDTRAIN" --resume "$T/model" "$1" "$3"
  check "--resume with $1: exit 64" is_rc 64
}
sle_only_flag --goal-chain 0 2
sle_only_flag --start-gap 0.01 0.2
run "$TSDTRAIN" --sle 6 --out "$T/x" --course-fraction 0.3
check "--course-fraction without --courses: exit 64" one_line "goes with --courses"
run "$TSDTRAIN" --map "$T/never_read.wkt" --end-to-end --out "$T/x" --courses 3
check "--courses with --end-to-end: exit 64" one_line "trains beside the SLE"
run "$TSDTRAIN" --resume "$T/model" --courses 3
check "--resume with --courses: exit 64" is_rc 64
run "$TSDTRAIN" --resume "$T/model" --init "$T/model"
check "--resume with --init: exit 64" one_line "give no"
run "$TSDTRAIN" --resume "$T/model" --preset rl
check "--resume with --preset: exit 64" one_line "give no"
run "$TSDTRAIN" --eval "$T/model" --sle 6 --courses 3 --course-fraction 1 --goal-chain 2 --trials 3 --json
check "--eval on courses: exit 0, 3 trials" "$PY" -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["trials"]==3 else 1)' "$T/out"
run "$TSDTRAIN" --eval "$T/model" --sle 6 --trials 2 --init "$T/model"
check "--eval with --init: exit 64" one_line "evaluates a model as it is"
run "$TSDTRAIN" --sle 6 --out "$T/x" --init "$T/model" --quiet
check "--init with other layers than the preset's: exit 64" one_line "layers differ"
check "--init refused: nothing written" test ! -e "$T/x"
run "$TSDTRAIN" --sle 6 --out "$T/x" --resume "$T/model"
check "--resume with --sle/--out: exit 64" is_rc 64
run "$TSDTRAIN" --resume "$T/model"
check "--resume without a checkpoint: exit 66" is_rc 66
check "--resume without a checkpoint: one line" one_line "no checkpoint"

# Interrupted after a unit and resumed: the same model as a run never interrupted. The straight
# run uses two threads, the interrupted one one, so equal weights also show --threads changes
# nothing (CONTRACTS.md). Both train with a heavier pallet (--world), which the resumed run must
# take from its checkpoint.
echo '{"object": {"mass_kg": 20}}' >"$T/world.json"
timeout $((600 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDTRAIN" --sle 4 --out "$T/straight" --seed 3 --max-units 2 --threads 2 --world "$T/world.json" --set target_period_episodes=5 2>"$T/straight.err"
check "model.json records the world" "$PY" -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["world"]["object"]["mass_kg"] == 20 else 1)' "$T/straight/model.json"
check "the preset and what was changed in it are logged at the start, on one short line" grep -qx 'tsdtrain: preset fast, changed: target_period_episodes=5, max_units=2; every field in model.json.s "config"' "$T/straight.err"
check "model.json records a --set field in its config" "$PY" -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["config"]["target_period_episodes"] == 5 else 1)' "$T/straight/model.json"
check "each unit is logged" grep -q '^unit 1: 100 episodes, success ' "$T/straight.err"
"$TSDTRAIN" --sle 4 --out "$T/cut" --seed 3 --max-units 2 --world "$T/world.json" --set target_period_episodes=5 --quiet & P=$!
for _ in $(seq $((1500 * ${TSD_TIMEOUT_SCALE:-1}))); do [ -f "$T/cut/checkpoint.tsd" ] && break; sleep 0.2; done
kill "$P"; wait "$P" 2>/dev/null
check "a checkpoint is written after a unit" test -f "$T/cut/checkpoint.tsd"
cp -r "$T/cut" "$T/cut_corrupt"; head -c 1000 "$T/cut/checkpoint.tsd" >"$T/cut_corrupt/checkpoint.tsd"
run "$TSDTRAIN" --resume "$T/cut_corrupt" --quiet
check "a truncated checkpoint: exit 65" is_rc 65
run "$TSDTRAIN" --resume "$T/cut" --quiet
check "--resume: exit 0" is_rc 0
check "--resume: the same weights as the uninterrupted run on 2 threads" cmp -s "$T/straight/weights.safetensors" "$T/cut/weights.safetensors"
check "--resume: the checkpoint is removed at the end" test ! -e "$T/cut/checkpoint.tsd"
run "$TSDTRAIN" --resume "$T/cut" --world "$T/world.json"
check "--resume with --world: exit 64" is_rc 64
run "$TSDTRAIN" --eval "$T/straight" --sle 4 --trials 2 --world "$T/world.json" --json
check "--eval in the model's own world: no warning" test ! -s "$T/err"
run "$TSDTRAIN" --eval "$T/straight" --sle 4 --trials 2 --json
check "--eval in another world: a warning naming the difference" grep -q "warning: trained in another world (object.mass_kg 20.0 → 15.0)" "$T/err"
# A warm start on courses: a unit of the rl preset from the model just trained, on three
# corridors; model.json says where it started and what it trained on.
timeout $((600 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDTRAIN" --sle 4 --out "$T/warm" --preset rl --init "$T/straight" --courses 3 --course-fraction 0.5 --start-gap 0.2 --max-units 1 --world "$T/world.json" --set unit_episodes=10 --set test_episodes=10 --set confirm_episodes=10 --quiet 2>"$T/warm.err"
check "--init --courses: exit 0" test -f "$T/warm/model.json"
check "model.json records the start and the courses" "$PY" -c '
import json, sys
j = json.load(open(sys.argv[1]))
ok = j["init"]["model"].endswith("straight") and j["init"]["training"]["units"] == 2 and j["courses"]["count"] == 3 and j["courses"]["fraction"] == 0.5
sys.exit(0 if ok else 1)' "$T/warm/model.json"
check "model.json records --start-gap, and only when given" "$PY" -c '
import json, sys
w, s = (json.load(open(f)) for f in sys.argv[1:])
sys.exit(0 if w["start_gap_m"] == 0.2 and "start_gap_m" not in s else 1)' "$T/warm/model.json" "$T/straight/model.json"
# Imitation (DAgger of the scripted pusher): one small round with headed goals and the axis
# always shown; model.json says how it was made, and --eval runs it with that observation.
timeout $((600 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDTRAIN" --sle 4 --out "$T/imit" --preset imitate --goal-heading 0.5 --heading-spread 0 --axis-always --max-units 1 --set unit_episodes=5 --set iterations_per_episode=4 --set test_episodes=5 --set confirm_episodes=5 2>"$T/imit.err"
check "--preset imitate: a model" test -f "$T/imit/model.json"
check "--preset imitate: each round logged with its β (the chance the expert drove)" grep -q '^unit 1: 5 episodes, success .*, β 1.00, loss ' "$T/imit.err"
check "model.json records the preset, the labels, the expert's success and the axis always shown" "$PY" -c '
import json, sys
j = json.load(open(sys.argv[1])); t = j["training"]
ok = (j["preset"] == "imitate" and j["config"]["dagger"] is True and t["demo_transitions"] > 0
      and 0 <= t["expert_success"] <= 1 and j["observe_axis_always"] is True
      and j["layout"]["inputs"] == 33)
sys.exit(0 if ok else 1)' "$T/imit/model.json"
run "$TSDTRAIN" --eval "$T/imit" --sle 4 --trials 2 --json
check "--eval of an imitation model: exit 0" is_rc 0
run "$TSDTRAIN" --sle 4 --out "$T/imit2" --preset imitate --goal-heading 0.5 --axis-always --init "$T/imit"
check "--preset imitate --init: exit 64" is_rc 64
check "--preset imitate --init: one line" one_line "in one go"
run "$TSDTRAIN" --sle 4 --out "$T/imit5" --preset imitate
check "--preset imitate without the axis: exit 64" is_rc 64
check "--preset imitate without the axis: one line saying what it needs" one_line "needs --goal-heading F --axis-always"
run "$TSDTRAIN" --sle 4 --out "$T/imit3" --axis-always
check "--axis-always without --goal-heading: exit 64" is_rc 64
run "$TSDTRAIN" --sle 4 --out "$T/imit4" --preset imitate --goal-heading 0.5 --axis-always --set dagger_beta=2
check "dagger_beta 2: exit 64" is_rc 64
check "dagger_beta 2: one line naming it" one_line "dagger_beta"
# The route and the walls observed; courses for the pallet's rectangle; runs through them.
run "$TSDTRAIN" --sle 4 --out "$T/route1" --preset rl --goal-heading 0.5 --axis-always --observe-route
check "--observe-route without --preset imitate: exit 64" is_rc 64
check "--observe-route without --preset imitate: one line" one_line "goes with --preset imitate"
run "$TSDTRAIN" --sle 4 --out "$T/route2" --preset imitate --goal-heading 0.5 --axis-always --course-rooms 0.5
check "--course-rooms without --courses: exit 64" is_rc 64
check "--course-rooms without --courses: one line naming it" one_line "--course-rooms"
run "$TSDTRAIN" --sle 4 --out "$T/route3" --preset imitate --goal-heading 0.5 --axis-always --courses 2 --in-transport
check "--in-transport without --course-method footprint: exit 64" is_rc 64
check "--in-transport without --course-method footprint: one line" one_line "--course-method footprint"
run "$TSDTRAIN" --sle 4 --out "$T/route5" --preset imitate --goal-heading 0.5 --axis-always --courses 2 --course-method footprint --in-transport --goal-chain 3
check "--in-transport with --goal-chain: exit 64" is_rc 64
check "--in-transport with --goal-chain: one line" one_line "runs whole routes"
run "$TSDTRAIN" --sle 4 --out "$T/route6" --preset imitate --goal-heading 0.5 --axis-always --courses 2 --course-right-angles --course-turn 45
check "--course-turn with --course-right-angles: exit 64" is_rc 64
run "$TSDTRAIN" --sle 4 --out "$T/route4" --preset imitate --goal-heading 0.5 --axis-always --courses 2 --course-width 1.5
check "--course-width not MIN,MAX: exit 64" is_rc 64
timeout $((600 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDTRAIN" --sle 6 --out "$T/route" --preset imitate --goal-heading 0.5 --heading-spread 0 --axis-always --observe-route --courses 3 --course-method footprint --course-width 1.3,1.5 --course-right-angles --course-rooms 0.5 --in-transport --max-units 1 --set unit_episodes=3 --set iterations_per_episode=4 --set test_episodes=3 --set confirm_episodes=3 --set batch=32 --quiet 2>"$T/route.err"
check "--in-transport: a model" test -f "$T/route/model.json"
check "--in-transport: its record says how it was trained and what it observes" "$PY" - "$T/route/model.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
c = j["courses"]
ok = (j["observe_route"] is True and j["wall_rays"] == 8 and j["layout"]["inputs"] == 93
      and c["method"] == "footprint" and c["in_transport"] is True and c["right_angles"] is True
      and c["rooms_fraction"] == 0.5 and c["min_width_m"] == 1.3 and c["lmax_m"] == 4.0
      and j["training"]["demo_transitions"] > 0 and "wall ranges" in j["observation"])
sys.exit(0 if ok else 1)
PY
run "$TSDTRAIN" --help
check "--help: exit 0" is_rc 0
run "$TSDTRAIN" --version
check "--version: exit 0" is_rc 0

finish

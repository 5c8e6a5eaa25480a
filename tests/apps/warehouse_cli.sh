# maps/warehouse.yaml end to end: the shipped files are make_warehouse's output, tsdplan reads
# and exports it, and tsdtransport pushes the pallet through it with the shipped 12 m model.
# Usage: warehouse_cli.sh MAKE_WAREHOUSE TSDPLAN TSDTRANSPORT MAPS_DIR MODELS_DIR
MAKE=$1 PLAN=$2 TRANSPORT=$3 MAPS=$4 MODELS=$5
. "$(dirname "$0")/cli_lib.sh"

run "$MAKE" "$T/warehouse.yaml"
check "make_warehouse: exit 0" is_rc 0
check "maps/warehouse.yaml is make_warehouse's output" cmp -s "$T/warehouse.yaml" "$MAPS/warehouse.yaml"
check "maps/warehouse.pgm is make_warehouse's output" cmp -s "$T/warehouse.pgm" "$MAPS/warehouse.pgm"

run "$PLAN" "$MAPS/warehouse.yaml" --json --export-wkt "$T/seen.wkt"
check "tsdplan warehouse: exit 0" is_rc 0
check "tsdplan warehouse: 19 sub-goals at most" $PY -c "import json,sys; d=json.load(open('$T/out')); sys.exit(d['subgoals'] > 19)"
check "--export-wkt: a GEOMETRYCOLLECTION with start and goal" grep -q '^GEOMETRYCOLLECTION (POLYGON' "$T/seen.wkt"
run "$PLAN" "$T/seen.wkt" --json
check "the exported WKT plans too" is_rc 0
run "$PLAN" "$MAPS/warehouse.yaml" --goal 27,45
check "goal in the office (its door is too narrow for the pallet): exit 1" is_rc 1
check "goal in the office: one line naming the passage" one_line "no feasible route: passage of"
run "$PLAN" "$MAPS/warehouse.yaml" --goal 4.7,15
check "goal inside a rack (unknown cells): exit 64" is_rc 64
check "goal inside a rack: one line" one_line "--goal: goal (4.70 15.00) is on an unknown cell"

sed 's/^free_thresh: 0.196/free_thresh: 0.25/' "$MAPS/warehouse.yaml" >"$T/saver.yaml"
cp "$MAPS/warehouse.pgm" "$T/warehouse.pgm"
run "$PLAN" "$T/saver.yaml" --json
check "free_thresh 0.25 (nav2 map_saver's): planned, exit 0" is_rc 0
check "free_thresh 0.25: one warning line that unknown grey reads as free" one_line "warning: free_thresh 0.25 reads grey 205"
run "$PLAN" "$MAPS/warehouse.yaml" --json
check "free_thresh 0.196: no warning" test ! -s "$T/err"

run "$TRANSPORT" "$MAPS/warehouse.yaml" --model "$MODELS/sle12" --trials 100 --seed 1 --json "$T/t.json" --quiet
check "tsdtransport warehouse: exit 0" is_rc 0
check "tsdtransport warehouse: ≥ 95 of 100 trials succeed" $PY -c "import json,sys; d=json.load(open('$T/t.json')); print(d['successes'], 'of', d['trials'], 'pallet', d['mean_object_distance_m'], 'robot', d['mean_robot_distance_m'], 'time', d['mean_time_s']); sys.exit(d['successes'] < 95)"
run "$TRANSPORT" "$MAPS/warehouse.yaml" --plan-only "$T/pushed.geojson" --quiet
check "tsdtransport --plan-only: exit 0 without a model" is_rc 0
check "--plan-only: the route the run pushed (same sub-goals, same length)" $PY -c "
import json, sys
run = json.load(open('$T/t.json'))['run']
route = json.load(open('$T/pushed.geojson'))
n = sum(1 for f in route['features'] if f['properties']['kind'] == 'subgoal')
length = [f['properties']['length_m'] for f in route['features'] if f['properties']['kind'] == 'route'][0]
sys.exit(not (n == run['subgoals'] and abs(length - run['route_length_m']) < 1e-3))"

finish

# maps/warehouse.yaml end to end: the shipped files are make_warehouse's output, tsdplan reads
# and exports it, and tsdtransport pushes the pallet through it with the shipped 12 m model.
# Usage: warehouse_cli.sh MAKE_WAREHOUSE TSDPLAN TSDTRANSPORT TSDSIM MAPS_DIR MODELS_DIR
MAKE=$1 PLAN=$2 TRANSPORT=$3 SIM=$4 MAPS=$5 MODELS=$6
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
check "goal in the office (its doors are too narrow for the disc): exit 1" is_rc 1
check "goal in the office: one line naming the passage" one_line "no feasible route: passage of"
run "$PLAN" "$MAPS/warehouse.yaml" --goal 27,45 --method footprint --json
check "goal in the office, --method footprint: through its 1.1 m door lengthwise, exit 0" is_rc 0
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

# An ASCII PGM (P2) with comment lines, 24 x 24 cells of 0.5 m: an 11 m room inside walls.
{
  echo P2; echo '# written by hand'; echo 24 24; echo '# maxval next'; echo 255
  for r in $(seq 0 23); do
    row=""
    for c in $(seq 0 23); do
      if [ "$r" = 0 ] || [ "$r" = 23 ] || [ "$c" = 0 ] || [ "$c" = 23 ]; then row="$row 0"; else row="$row 254"; fi
    done
    echo "$row"
  done
} >"$T/room.pgm"
printf 'image: room.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nstart: [3, 3]\ngoal: [9, 9]\n' >"$T/room.yaml"
run "$PLAN" "$T/room.yaml" --export-wkt "$T/room.wkt" --json
check "P2 PGM with comments: planned, exit 0" is_rc 0
check "P2 PGM: the traced room is the 11 x 11 m inside the walls" grep -qF 'POLYGON ((0.5 0.5, 11.5 0.5, 11.5 11.5, 0.5 11.5, 0.5 0.5))' "$T/room.wkt"
run "$SIM" --map "$T/room.yaml" --policy scripted --episodes 1 --seed 1 --json
check "tsdsim --map room.yaml: exit 0" is_rc 0

# Two rooms whose only door (one cell, 0.5 m) is narrower than the robot can pass at --min-gap
# 0.6: start and goal lie in different regions, a "no route" answer naming both.
awk 'NR == 1, NR == 5' "$T/room.pgm" >"$T/split.pgm"
awk 'NR > 5 { n = split($0, v, " "); row = ""; for (c = 1; c <= n; c++) {
  x = v[c]; if (c == 13 && !(NR == 17)) x = 0; row = row " " x } print row }' "$T/room.pgm" >>"$T/split.pgm"
sed 's/^image: room.pgm/image: split.pgm/' "$T/room.yaml" >"$T/split.yaml"
run "$PLAN" "$T/split.yaml" --min-gap 0.6 --geojson "$T/bad.geojson"
check "start and goal in different regions: exit 1" is_rc 1
check "different regions: one line naming both points" one_line "start (3.00 3.00) and goal (9.00 9.00) lie in different parts of the map"

# Bad map.yaml files: one line naming the file and the rule, the documented exit code, nothing written.
sed 's/^image: room.pgm/image: gone.pgm/' "$T/room.yaml" >"$T/gone.yaml"
run "$PLAN" "$T/gone.yaml" --geojson "$T/bad.geojson"
check "image missing: exit 66" is_rc 66
check "image missing: one line naming the image" one_line "gone.pgm: cannot read the image"
check "image missing: no output file" test ! -e "$T/bad.geojson"
printf 'image: [room.pgm\n' >"$T/broken.yaml"
run "$PLAN" "$T/broken.yaml" --geojson "$T/bad.geojson"
check "not YAML: exit 65" is_rc 65
check "not YAML: one line" one_line "broken.yaml: invalid map.yaml: not YAML"
sed 's/^free_thresh: 0.196/free_thresh: 0.9/' "$T/room.yaml" >"$T/thresh.yaml"
run "$PLAN" "$T/thresh.yaml" --geojson "$T/bad.geojson"
check "free_thresh above occupied_thresh: exit 65" is_rc 65
check "free_thresh above occupied_thresh: one line" one_line "'free_thresh' 0.9 is not below 'occupied_thresh' 0.65"
# A PNG cut short: libpng's own complaint must not reach stderr.
$PY -c "
import struct, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
raw = b''.join(b'\\x00' + bytes([254] * 40) for _ in range(40))
png = b'\\x89PNG\\r\\n\\x1a\\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 40, 40, 8, 0, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw))
open('$T/cut.png', 'wb').write(png[:60])"
sed 's/^image: room.pgm/image: cut.png/' "$T/room.yaml" >"$T/cut.yaml"
run "$PLAN" "$T/cut.yaml" --geojson "$T/bad.geojson"
check "a PNG cut short: exit 65" is_rc 65
check "a PNG cut short: one line" one_line "cut.png: invalid map image: a broken image"
run "$PLAN" "$T/room.yaml" --start 19,9 --geojson "$T/bad.geojson"
check "--start outside the image: exit 64" is_rc 64
check "--start outside the image: one line" one_line "--start: start (19.00 9.00) is outside the grid"
check "bad inputs: no output file written" test ! -e "$T/bad.geojson"

finish

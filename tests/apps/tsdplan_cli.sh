#!/usr/bin/env bash
# CLI contract tests for tsdplan (/work/shared/CONTRACTS.md: "Every program", "Maps", `tsdplan`).
# Usage: bash tsdplan_cli.sh PATH_TO_TSDPLAN MAPS_DIR
# Every failing run must: exit with the contract's code, print exactly one stderr line
# "tsdplan: ..." naming the reason (and, for map errors, "tsdplan: MAP: ..."), print nothing on
# stdout, and leave no file (output or temp) in the output folder.
set -u
TSDPLAN=${1:?usage: tsdplan_cli.sh PATH_TO_TSDPLAN MAPS_DIR}
MAPS=${2:?usage: tsdplan_cli.sh PATH_TO_TSDPLAN MAPS_DIR}
case $TSDPLAN in /*) ;; *) TSDPLAN=$PWD/$TSDPLAN ;; esac
case $MAPS in /*) ;; *) MAPS=$PWD/$MAPS ;; esac
PY=/usr/bin/python3
T=$(mktemp -d) || { echo "cannot make a temp dir" >&2; exit 70; }
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 70
OUT=$T/out
OUTS=(--geojson "$OUT/r.geojson" --svg "$OUT/r.svg" --nav2-graph "$OUT/r.nav2.json")

pass=0 fail=0 RC=0 LAST=
check() { # check DESCRIPTION COMMAND... : records the result and continues
  local what=$1; shift
  if "$@"; then pass=$((pass + 1)); return 0; fi
  fail=$((fail + 1))
  echo "FAIL: $what" >&2
  echo "  command: $LAST" >&2
  echo "  exit $RC; stderr: $(head -c 400 "$T/stderr" 2>/dev/null)" >&2
  return 1
}
run() { # run ARGS... : fresh empty output folder, tsdplan under a timeout
  rm -rf "$OUT" && mkdir "$OUT"
  LAST="tsdplan $*"
  timeout $((60 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDPLAN" "$@" >"$T/stdout" 2>"$T/stderr"
  RC=$?
}
is_rc() { [ "$RC" -eq "$1" ]; }
lines() { awk 'END { print NR }' "$1"; }
one_err_line() { # exactly one line, "tsdplan: " prefix, containing the fixed phrase
  [ "$(lines "$T/stderr")" = 1 ] && grep -q '^tsdplan: ' "$T/stderr" && grep -qF -- "$1" "$T/stderr"
}
err_matches() { grep -qE -- "$1" "$T/stderr"; }
out_empty() { [ -z "$(ls -A "$OUT")" ]; }
no_stdout() { [ ! -s "$T/stdout" ]; }
assert_fail() { # assert_fail NAME CODE PHRASE [MAP] : checks on the last run
  local name=$1 code=$2 phrase=$3
  check "$name: exit $code" is_rc "$code"
  check "$name: one stderr line 'tsdplan: ...$phrase...'" one_err_line "$phrase"
  [ $# -ge 4 ] && check "$name: the error names the map ('tsdplan: $4: ')" one_err_line "tsdplan: $4: "
  check "$name: nothing on stdout" no_stdout
  check "$name: no file left in the output folder" out_empty
}
fail_case() { # fail_case NAME CODE PHRASE ARGS... (the map is ARGS[0]; outputs go to $OUT)
  local name=$1 code=$2 phrase=$3; shift 3
  run "$@" "${OUTS[@]}"
  case $code in 1 | 65 | 66) assert_fail "$name" "$code" "$phrase" "$1" ;; *) assert_fail "$name" "$code" "$phrase" ;; esac
}

# ---- inputs -------------------------------------------------------------------------------
SQ='POLYGON((0 0, 20 0, 20 20, 0 20, 0 0),(8 8, 12 8, 12 12, 8 12, 8 8))' # 20x20 room, one hole
: >empty.wkt
echo 'this is not WKT' >text.wkt
echo 'POLYGON((0 0, 10 0, 10' >trunc.wkt
echo 'GEOMETRYCOLLECTION(POLYGON((0 0, 10 0, 10 10, 0 10)), POINT(2 2), POINT(8 8))' >unclosed.wkt
echo 'GEOMETRYCOLLECTION(POLYGON((0 0, 10 10, 10 0, 0 10, 0 0)), POINT(2 1), POINT(8 1))' >bowtie.wkt
echo 'GEOMETRYCOLLECTION(POLYGON((0 0, 10 0, 10 nan, 0 10, 0 0)), POINT(2 2), POINT(8 8))' >nan.wkt
echo 'GEOMETRYCOLLECTION(POLYGON((0 0, 10 0, inf 10, 0 10, 0 0)), POINT(2 2), POINT(8 8))' >inf.wkt
echo 'LINESTRING(0 0, 10 10)' >line.wkt
echo 'POINT(5 5)' >point.wkt
echo 'MULTIPOLYGON(((0 0, 10 0, 10 10, 0 10, 0 0)), ((20 0, 30 0, 30 10, 20 10, 20 0)))' >multi.wkt
echo "GEOMETRYCOLLECTION(${SQ}, POINT(30 30), POINT(3 3))" >start_out.wkt
echo "GEOMETRYCOLLECTION(${SQ}, POINT(10 10), POINT(3 3))" >start_hole.wkt
echo "$SQ" >room.wkt
# two 6x6 rooms joined by a 1 m wide, 4 m long corridor
echo 'GEOMETRYCOLLECTION(POLYGON((0 0, 6 0, 6 2.5, 10 2.5, 10 0, 16 0, 16 6, 10 6, 10 3.5, 6 3.5, 6 6, 0 6, 0 0)), POINT(3 3), POINT(13 3))' >narrow.wkt
mkdir adir
# 200,000 vertices on one line: zero area, invalid
awk 'BEGIN { n = 200000; printf "POLYGON(("; for (i = 0; i < n; i++) printf "%d 0, ", i; print "0 0))" }' >degenerate.wkt
# 200,000-vertex valid rings: a convex circle, and a comb whose floor is a fine zig-zag
awk 'BEGIN { n = 200000; pi = atan2(0, -1); printf "POLYGON((";
  for (i = 0; i < n; i++) printf "%.12f %.12f, ", 10 * cos(2 * pi * i / n), 10 * sin(2 * pi * i / n); print "10 0))" }' >circle.wkt
# the same circle rounded to 6 decimals (rounding makes many tiny reflex vertices), a 20,000-vertex
# comb whose floor zig-zags by 1 mm, and 30,000 nested collections (GEOS's reader recurses)
awk 'BEGIN { n = 200000; pi = atan2(0, -1); printf "POLYGON((";
  for (i = 0; i < n; i++) printf "%.6f %.6f, ", 10 * cos(2 * pi * i / n), 10 * sin(2 * pi * i / n); print "10 0))" }' >rounded.wkt
awk 'BEGIN { m = 19998; printf "POLYGON((";
  for (i = 0; i < m; i++) printf "%.3f %.3f, ", i * 0.001, (i % 2) * 0.001; printf "%.3f 10, 0 10, 0 0))\n", (m - 1) * 0.001 }' >comb20k.wkt
awk 'BEGIN { for (i = 0; i < 30000; i++) printf "GEOMETRYCOLLECTION("; printf "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0))";
  for (i = 0; i < 30000; i++) printf ")"; print "" }' >nested.wkt
echo "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0)) garbage" >trailing.wkt
awk 'BEGIN { m = 199998; printf "POLYGON((";
  for (i = 0; i < m; i++) printf "%.3f %.3f, ", i * 0.001, (i % 2) * 0.001; printf "%.3f 10, 0 10, 0 0))\n", (m - 1) * 0.001 }' >comb.wkt
# a 60 x 40 m room whose walls zig-zag by up to 3 cm, 20,000 vertices (a scan vectorised cell by
# cell), and a ring of 1,000,001 vertices (over the limit)
awk 'BEGIN { srand(1); per = 5000; printf "GEOMETRYCOLLECTION(POLYGON((";
  for (s = 0; s < 4; s++) { L = s % 2 ? 40 : 60; for (i = 0; i < per; i++) { t = i / per;
    j = (t * L > 0.1 && t * L < L - 0.1) ? 0.03 * rand() : 0;
    if (s == 0) printf "%.5f %.5f, ", 60 * t, j; else if (s == 1) printf "%.5f %.5f, ", 60 - j, 40 * t;
    else if (s == 2) printf "%.5f %.5f, ", 60 - 60 * t, 40 - j; else printf "%.5f %.5f, ", j, 40 - 40 * t } }
  print "0 0)), POINT(3 3), POINT(57 37))" }' >zigzag_room.wkt
awk 'BEGIN { n = 1000001; pi = atan2(0, -1); printf "POLYGON((";
  for (i = 0; i < n; i++) printf "%.9f %.9f, ", 100 * cos(2 * pi * i / n), 100 * sin(2 * pi * i / n); print "100 0))" }' >million.wkt

# ---- bad input data, bad usage, bad files -------------------------------------------------
fail_case "empty file" 65 "empty" empty.wkt --start 1,1 --goal 8,8
fail_case "not WKT" 65 "invalid map" text.wkt --start 1,1 --goal 8,8
fail_case "truncated WKT" 65 "invalid map" trunc.wkt --start 1,1 --goal 8,8
fail_case "unclosed ring" 65 "closed" unclosed.wkt
fail_case "bow tie" 65 "Self-intersection" bowtie.wkt
check "bow tie: the message gives the location 'at ('" one_err_line "at ("
fail_case "NaN coordinate" 65 "non-finite" nan.wkt
fail_case "infinite coordinate" 65 "non-finite" inf.wkt
fail_case "LINESTRING map" 65 "not a polygon" line.wkt --start 1,1 --goal 8,8
fail_case "POINT map" 65 "not a polygon" point.wkt --start 1,1 --goal 8,8
fail_case "start and goal in different MULTIPOLYGON parts" 1 "different parts" multi.wkt --start 5,5 --goal 25,5
fail_case "map start outside the free space" 65 "outside the free space" start_out.wkt
fail_case "map start inside a hole" 65 "hole" start_hole.wkt
fail_case "--start outside the free space" 64 "outside the free space" room.wkt --start 30,30 --goal 3,3
fail_case "--start inside a hole" 64 "hole" room.wkt --start 10,10 --goal 3,3
run "$MAPS/doors.wkt" --method footprint --geojson "$OUT/d.geojson" --svg "$OUT/d.svg"
check "--method footprint through the doors: exit 0" is_rc 0
check "--method footprint: heading_rad at the doors' sub-goals only, a footprint_path start to goal at most 0.1 m a step" "$PY" -c '
import json, math, sys
g = json.load(open(sys.argv[1])); f = g["features"]
sub = [x for x in f if x["properties"]["kind"] == "subgoal"]
path = [x for x in f if x["properties"]["kind"] == "footprint_path"][0]
c, h = path["geometry"]["coordinates"], path["properties"]["headings_rad"]
headed = [s for s in sub if "heading_rad" in s["properties"]]
door = lambda s: min(abs(s["geometry"]["coordinates"][0] - x) for x in (8.1, 16.3)) < 1.0
ok = all("heading_rad" in s["properties"] for s in sub if door(s)) and 2 <= len(headed) < len(sub)
ok = ok and len(c) == len(h) and g["tsd"]["method"] == "footprint"
ok = ok and c[0] == [2.0, 4.0] and c[-1] == [22.4, 4.0]
ok = ok and all(math.dist(c[i - 1], c[i]) <= 0.1 + 1e-6 for i in range(1, len(c)))
sys.exit(0 if ok else 1)' "$OUT/d.geojson"
check "--method footprint: the SVG draws the pallet at the sub-goals" grep -q '<g id="footprints"' "$OUT/d.svg"
sed 's/16.2 3.5, 16.4 3.5/16.2 3.575, 16.4 3.575/; s/16.4 4.5, 16.2 4.5/16.4 4.425, 16.2 4.425/' "$MAPS/doors.wkt" >door85.wkt
fail_case "--method footprint, a 0.85 m door: refused naming it" 1 "passage of 0.85 m near (16.30 4.00) is narrower than the 0.92 m the pallet needs" door85.wkt --method footprint
fail_case "doors map: the disc route is refused, naming the 1.0 m door" 1 "passage of 1.00 m near (16.30 4.00)" "$MAPS/doors.wkt"
fail_case "corridor narrower than the pallet" 1 "is narrower than the 1.64 m the pallet needs" narrow.wkt
check "narrow: 'passage of X m near (x y) is narrower than the 1.64 m the pallet needs'" \
  err_matches 'passage of [0-9]+(\.[0-9]+)? m near \(-?[0-9.]+ -?[0-9.]+\) is narrower than the 1\.64 m the pallet needs'
for v in 0 -1 abc nan; do
  fail_case "--lmax $v" 64 "--lmax" room.wkt --start 3,3 --goal 17,17 --lmax "$v"
done
fail_case "unknown flag" 64 "--bogus" room.wkt --start 3,3 --goal 17,17 --bogus
fail_case "--method bogus" 64 "--method" room.wkt --start 3,3 --goal 17,17 --method bogus
fail_case "--start 1 (malformed)" 64 "--start" room.wkt --start 1 --goal 17,17
fail_case "missing map file" 66 "cannot read" missing.wkt --start 3,3 --goal 17,17
fail_case "directory as map" 66 "directory" adir --start 3,3 --goal 17,17
fail_case "no start/goal in map nor flags" 64 "--start" room.wkt
run room.wkt --start 3,3 --goal 17,17 --svg /nonexistent/dir/x.svg
assert_fail "unwritable --svg" 73 "/nonexistent/dir/x.svg"
# a writable output next to an unwritable one must not be left behind either
run room.wkt --start 3,3 --goal 17,17 --geojson "$OUT/r.geojson" --svg /nonexistent/dir/x.svg
assert_fail "unwritable --svg after a writable --geojson" 73 "/nonexistent/dir/x.svg"
run room.wkt --start 3,3 --goal 17,17 --svg "$OUT/r.svg" --nav2-graph /nonexistent/dir/x.json
assert_fail "unwritable --nav2-graph after a writable --svg" 73 "/nonexistent/dir/x.json"
fail_case "200,000-vertex degenerate ring" 65 "invalid map" degenerate.wkt --start 1,0 --goal 5,0
for spec in "circle -5,0 5,0" "comb 5,5 190,5"; do
  set -- $spec
  run $1.wkt --start "$2" --goal "$3" --json
  check "200,000-vertex valid $1: exit 0 or 1 within 60 s (got $RC)" test "$RC" -eq 0 -o "$RC" -eq 1
done
fail_case "30,000 nested collections" 65 "nested deeper" nested.wkt --start 1,1 --goal 8,8
fail_case "text after the geometry" 65 "unexpected text after the geometry" trailing.wkt --start 2,2 --goal 8,8
fail_case "--lmax 1e-9 (far below the sub-goal tolerance)" 64 "--lmax" room.wkt --start 3,3 --goal 17,17 --lmax 1e-9
fail_case "--start 1e308,1 (beyond any floor plan)" 64 "--start" room.wkt --start 1e308,1 --goal 17,17
check "--start 1e308: the error line stays short" test "$(wc -c <"$T/stderr")" -lt 200
fail_case "--method 0 (not a method name)" 64 "--method" room.wkt --start 3,3 --goal 17,17 --method 0
echo '{"type": "FeatureCollection", "features": []}' >geo.geojson
fail_case "GeoJSON given as the map" 65 "this looks like JSON (GeoJSON?)" geo.geojson --start 1,1 --goal 8,8
echo 'GEOMETRYCOLLECTION(POLYGON((0 0, 23000 0, 23000 4000, 0 4000, 0 0)), POINT(1500 1500), POINT(21500 2500))' >millimetres.wkt
run millimetres.wkt --json
check "a map in millimetres: planned (exit 0)" is_rc 0
check "a map in millimetres: one warning line" one_err_line "warning: the map spans 23.0 km"
run "$MAPS/maze.wkt" --lmax 4 --html "$OUT/maze.html" --geojson "$OUT/maze.geojson"
check "--html: a page whose route has the GeoJSON's sub-goals" "$PY" -c '
import json, re, sys
h = open(sys.argv[1]).read(); g = json.load(open(sys.argv[2]))
d = json.loads(re.search(r"id=\"tsd-data\">(.*?)</script>", h, re.S).group(1))
n = sum(1 for f in g["features"] if f["properties"].get("kind") == "subgoal")
sys.exit(0 if d["kind"] == "plan" and len(d["route"]) == n + 1 and "<script src" not in h else 1)' "$OUT/maze.html" "$OUT/maze.geojson"
# the two 6 m rooms and their 3.6 m opening of the geometry tests, in decimetres
echo 'GEOMETRYCOLLECTION(POLYGON((0 0, 130 0, 130 60, 70 60, 70 36, 60 36, 60 60, 0 60, 0 0)), POINT(30 30), POINT(100 30))' >decimetres.wkt
run decimetres.wkt --json
check "a map in decimetres: planned (exit 0)" is_rc 0
check "a map in decimetres: one warning line naming its passage of about 36 m" \
  one_err_line "warning: the map's narrowest passage is 3"
check "a map in decimetres: the warning says how to scale it" one_err_line "decimetres needs scaling by 0.1"
for m in corridor simple_polygon complex_polygon maze maze_grid sle12 warehouse.yaml; do
  case $m in *.yaml) f=$MAPS/$m ;; *) f=$MAPS/$m.wkt ;; esac
  run "$f" --json
  check "shipped map $m: planned without a warning (exit $RC)" test "$RC" -eq 0 -a ! -s "$T/stderr"
done
fail_case "--clearance 0 (the pallet would touch the walls)" 64 "--clearance: must be a positive number" room.wkt --start 3,3 --goal 17,17 --clearance 0
run room.wkt --start 3,3 --goal 17,17 --clearance 0.1 --json
check "--clearance 0.1: planned (exit 0)" is_rc 0
check "--clearance 0.1: one warning line that the pallet cannot turn" one_err_line "warning: --clearance 0.1 m is less than the 1.2 × 0.8 m object's half-diagonal"
run rounded.wkt --start -5,0 --goal 5,0 --json
check "200,000-vertex rounded circle: exit 0 within 60 s (got $RC)" is_rc 0
run comb20k.wkt --start 10,5 --goal 15,5 --json
check "20,000-vertex comb: start 5 m from the walls is routed (got $RC)" is_rc 0
run zigzag_room.wkt --json
check "20,000-vertex zig-zag room: routed (got $RC)" is_rc 0
fail_case "1,000,001 vertices" 65 "map too large: 1000002 coordinates, more than the 1000000 tsd plans in" million.wkt

# ---- success ------------------------------------------------------------------------------
JSON_RE='^\{"subgoals":[0-9]+,"length_m":[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?,"plan_ms":[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?,"method":"auto"\}$'
json_line() { [ "$(lines "$T/stdout")" = 1 ] && grep -qE "$JSON_RE" "$T/stdout"; }
for m in corridor simple_polygon complex_polygon maze maze_grid sle6 sle8 sle12; do
  run "$MAPS/$m.wkt" --json
  check "$m: exit 0" is_rc 0
  check "$m --json: one line {\"subgoals\":N,\"length_m\":L,\"plan_ms\":T,\"method\":\"auto\"}" json_line
done
for m in corridor simple_polygon complex_polygon maze; do
  run "$MAPS/$m.wkt" --method paper --json
  check "$m --method paper: exit 0" is_rc 0
  check "$m --method paper: summary says paper" grep -q '"method":"paper"' "$T/stdout"
done

parses() { "$PY" -c 'import json,sys; json.load(open(sys.argv[1]))' "$1" 2>/dev/null; }
ogr_3857() { ogrinfo -ro -al -so "$1" 2>&1 | grep -q 'ID\["EPSG",3857\]'; }
ogr_lists() { ogrinfo -ro -al -so "$1" >"$T/ogr" 2>&1 && grep -qE 'Feature Count: [1-9]' "$T/ogr"; }
renders() { rsvg-convert "$1" -o "$T/x.png" 2>/dev/null && [ -s "$T/x.png" ]; }
only_outputs() { [ "$(ls -A "$OUT" | tr '\n' ' ')" = "r.geojson r.nav2.json r.svg " ]; }
subgoals_end_at_goal() { # FILE GX GY N: N subgoals indexed 0..N-1, the last one and the goal at (GX GY)
  "$PY" - "$@" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1])); g = [float(sys.argv[2]), float(sys.argv[3])]
kind = lambda k: [f for f in d["features"] if f["properties"]["kind"] == k]
sg = sorted(kind("subgoal"), key=lambda f: f["properties"]["index"])
ok = (d["type"] == "FeatureCollection" and len(sg) == int(sys.argv[4])
      and [f["properties"]["index"] for f in sg] == list(range(len(sg)))
      and sg[-1]["geometry"]["coordinates"] == g
      and [f["geometry"]["coordinates"] for f in kind("goal")] == [g])
sys.exit(0 if ok else 1)
EOF
}
for spec in "corridor 21.5 2.5" "complex_polygon 28 15.5"; do
  set -- $spec
  run "$MAPS/$1.wkt" --json
  n=$(sed -E 's/^\{"subgoals":([0-9]+),.*/\1/' "$T/stdout")
  run "$MAPS/$1.wkt" "${OUTS[@]}"
  check "$1 outputs: exit 0" is_rc 0
  check "$1 outputs: exactly the three named files" only_outputs
  check "$1 GeoJSON: python json parses" parses "$OUT/r.geojson"
  check "$1 nav2 graph: python json parses" parses "$OUT/r.nav2.json"
  check "$1 GeoJSON: ogrinfo lists features" ogr_lists "$OUT/r.geojson"
  check "$1 nav2 graph: ogrinfo lists features" ogr_lists "$OUT/r.nav2.json"
  check "$1 GeoJSON: GDAL reads its CRS as EPSG:3857 (metres)" ogr_3857 "$OUT/r.geojson"
  check "$1 nav2 graph: the same CRS" ogr_3857 "$OUT/r.nav2.json"
  check "$1 SVG: rsvg-convert renders a non-empty PNG" renders "$OUT/r.svg"
  check "$1 GeoJSON: $n subgoals, the last one is the goal ($2 $3)" subgoals_end_at_goal "$OUT/r.geojson" "$2" "$3" "$n"
  mkdir -p first && cp "$OUT"/* first/
  run "$MAPS/$1.wkt" "${OUTS[@]}"
  for f in r.geojson r.svg r.nav2.json; do
    check "$1 determinism: $f byte-identical over two runs" cmp -s first/$f "$OUT/$f"
  done
  rm -rf first
done
run "$MAPS/corridor.wkt"
check "no output flags: exit 0" is_rc 0
check "no output flags: the GeoJSON on stdout parses" parses "$T/stdout"
# ---- outputs that are not plain files --------------------------------------------------------
timeout $((60 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDPLAN" "$MAPS/corridor.wkt" --json >/dev/full 2>"$T/stderr"; RC=$?
check "a full stdout: exit 73" is_rc 73
check "a full stdout: one line" one_err_line "stdout: cannot write: No space left on device"
timeout $((60 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDPLAN" "$MAPS/corridor.wkt" --json --svg "$T/beside.svg" >/dev/full 2>"$T/stderr"; RC=$?
check "a full stdout: the --svg beside it is not written either" test ! -e "$T/beside.svg"
check "a full stdout: no temporary file left" sh -c "! ls -A '$T' | grep -q '^\.beside'"
timeout $((60 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDPLAN" "$MAPS/corridor.wkt" --geojson /dev/full 2>"$T/stderr"; RC=$?
check "--geojson /dev/full: exit 73" is_rc 73
check "--geojson /dev/full: one line with the real reason" one_err_line "/dev/full: cannot write: No space left on device"
timeout $((60 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDPLAN" "$MAPS/corridor.wkt" --svg /dev/null 2>"$T/stderr"; RC=$?
check "--svg /dev/null: exit 0" is_rc 0
check "--svg /dev/null: /dev/null is still the device" test -c /dev/null
timeout $((60 * ${TSD_TIMEOUT_SCALE:-1})) "$TSDPLAN" "$MAPS/corridor.wkt" --geojson /dev/stdout >"$T/piped" 2>"$T/stderr"; RC=$?
check "--geojson /dev/stdout: the GeoJSON reaches stdout" parses "$T/piped"
check "--geojson /dev/stdout: /dev/stdout is still a link" test -L /dev/stdout
run /dev/zero
check "/dev/zero as the map: exit 65" is_rc 65
check "/dev/zero as the map: one line naming the limit" one_err_line "/dev/zero: too large: more than the 100000000 bytes"
echo old >"$T/target.geojson"
ln -s "$T/target.geojson" "$T/link.geojson"
run "$MAPS/corridor.wkt" --geojson "$T/link.geojson"
check "--geojson through a symbolic link: the link stays, its target is written" sh -c "test -L '$T/link.geojson' && grep -q FeatureCollection '$T/target.geojson'"

run --help
check "--help: exit 0" is_rc 0
check "--help: prints usage" grep -q 'Usage' "$T/stdout"
run --version
check "--version: exit 0" is_rc 0
check "--version: prints the version" grep -q '^tsdplan ' "$T/stdout"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

#!/usr/bin/env bash
# The HTML pages (--html of tsdplan, tsdtransport, tsdsim) opened in a real browser: Debian's
# Chromium, headless, driven by its own flags (--dump-dom, --screenshot). Checks that a page
# runs without an error, shows the trials it should, draws the pallet at the recorded pose at
# two chosen times (?trial=K&t=T), that screenshots of two times differ and of one time twice
# are the same, and that a plan page's sub-goal tooltip tells the GeoJSON's coordinates.
# Exit 77 (ctest: skipped, never passed) when there is no Chromium.
#   html_pages.sh TSDPLAN TSDTRANSPORT TSDSIM MAPS_DIR MODELS_DIR
set -u
TSDPLAN=${1:?usage: html_pages.sh TSDPLAN TSDTRANSPORT TSDSIM MAPS_DIR MODELS_DIR}
TSDTRANSPORT=${2:?} TSDSIM=${3:?} MAPS=${4:?} MODELS=${5:?}
abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
TSDPLAN=$(abs "$TSDPLAN") TSDTRANSPORT=$(abs "$TSDTRANSPORT") TSDSIM=$(abs "$TSDSIM")
MAPS=$(abs "$MAPS") MODELS=$(abs "$MODELS")
CHROMIUM=${TSD_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
if [ -z "$CHROMIUM" ]; then
  echo "SKIPPED: no Chromium on this machine, so the pages were not opened (scripts/install-deps installs Debian's chromium)"
  exit 77
fi
PY=/usr/bin/python3
T=$(mktemp -d) || exit 70
trap 'rm -rf "$T"' EXIT
pass=0 fail=0
check() { # check DESCRIPTION COMMAND...
  local what=$1; shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $what" >&2; fi
}
# browse URL OUT [--screenshot=F]: the DOM after the page's script ran, in OUT; stderr in OUT.err
browse() {
  local url=$1 out=$2; shift 2
  timeout $((120 * ${TSD_TIMEOUT_SCALE:-1})) "$CHROMIUM" --headless --no-sandbox --disable-gpu \
    --hide-scrollbars --window-size=1300,900 --virtual-time-budget=4000 --no-first-run \
    --disable-dev-shm-usage \
    --user-data-dir="$T/profile" --enable-logging=stderr --v=0 "$@" --dump-dom "$url" \
    >"$out" 2>"$out.err"
}
# attribute FILE SELECTOR-ID-OR-TAG ATTR: an attribute of the first element with that id (or of <body>)
attribute() {
  "$PY" - "$@" <<'EOF'
import re, sys
html, key, attr = open(sys.argv[1]).read(), sys.argv[2], sys.argv[3]
tag = re.search(r'<body[^>]*>', html) if key == 'body' else re.search(r'<[^>]*\bid="%s"[^>]*>' % key, html)
m = tag and re.search(r'\b%s="([^"]*)"' % re.escape(attr), tag.group(0))
print(m.group(1) if m else '')
EOF
}
clean() { # the page ran to the end with no error, none in the browser's console
  [ "$(attribute "$1" body data-ready)" = 1 ] && [ -z "$(attribute "$1" body data-errors)" ] &&
    ! grep -qE 'Uncaught|CONSOLE.*(Error|error)' "$1.err"
}
cd "$T" || exit 70

# ---- a plan page -------------------------------------------------------------------------
"$TSDPLAN" "$MAPS/maze.wkt" --lmax 4 --html plan.html --geojson plan.geojson 2>plan.stderr
check "tsdplan --html: exit 0 and the page written" test -s plan.html
browse "file://$T/plan.html?hover=5" plan.dom
check "plan page: runs without an error" clean plan.dom
check "plan page: a plan page" test "$(attribute plan.dom body data-kind)" = plan
"$PY" - plan.geojson plan.dom >plan.check <<'EOF'
import json, re, sys
g = json.load(open(sys.argv[1]))
subgoals = [f["geometry"]["coordinates"] for f in sorted(
    (f for f in g["features"] if f["properties"].get("kind") == "subgoal"),
    key=lambda f: f["properties"]["index"])]
dom = open(sys.argv[2]).read()
drawn = len(re.findall(r'<circle class="subgoal', dom))
tip = re.search(r'<div id="tooltip"[^>]*>([^<]*)<', dom)
x, y = subgoals[4]
want = "sub-goal 5 of %d (GeoJSON index 4): (%.2f, %.2f) m" % (len(subgoals), x, y)
print("drawn %d of %d sub-goals; tooltip %r, want %r" % (drawn, len(subgoals), tip and tip.group(1), want))
sys.exit(0 if drawn == len(subgoals) and tip and tip.group(1).startswith(want) else 1)
EOF
rc=$?
check "plan page: every sub-goal drawn and ?hover=5 tells sub-goal 5 as the GeoJSON ($(cat plan.check))" test $rc -eq 0
check "plan page: self-contained (no src= or href=, no http(s) but the SVG namespace)" \
  "$PY" -c "import re,sys; h=open('plan.html').read(); sys.exit(1 if re.search(r'\b(src|href)=', h) or re.sub(r'http://www.w3.org/2000/svg', '', h).count('http') else 0)"

# ---- a footprint plan page: the pallet drawn at every sub-goal with a planned heading -------
"$TSDPLAN" "$MAPS/doors.wkt" --method footprint --html fp.html --geojson fp.geojson 2>fp.stderr
browse "file://$T/fp.html" fp.dom
check "footprint plan page: runs without an error" clean fp.dom
n=$("$PY" -c "import json; print(sum(1 for f in json.load(open('fp.geojson'))['features'] if f['properties']['kind'] == 'subgoal' and 'heading_rad' in f['properties']))")
check "footprint plan page: a rectangle at each of the $n sub-goals with a heading (got $(grep -o '<g class="planned"' fp.dom | wc -l))" \
  test "$(grep -o '<g class="planned"' fp.dom | wc -l)" -eq "$n"

# ---- a transport page: 6 trials, short legs so that some recover and some fail ---------------
"$TSDTRANSPORT" "$MAPS/maze.wkt" --model "$MODELS/sle12" --trials 6 --threads 1 --seed 7 \
  --leg-steps 40 --html run.html --trajectories run.csv --json run.json --quiet >/dev/null
check "tsdtransport --html: the page written" test -s run.html
check "transport page: under 5 MB" test "$(wc -c <run.html)" -lt 5000000
browse "file://$T/run.html" run.dom
check "transport page: runs without an error" clean run.dom
check "transport page: starts playing when opened" test "$(attribute run.dom body data-playing)" = 1
# The trials it should show (auto): the first 3 plain successes, every failure or recovered trial.
want=$("$PY" -c "
import json; r = json.load(open('run.json'))['trial_results']; s = 0; n = 0
for t in sorted(r, key=lambda t: t['trial']):
    plain = t['success'] and t['recoveries'] == 0
    if not plain or s < 3: n += 1
    s += plain
print(n)")
check "transport page: shows $want trials (got $(attribute run.dom body data-trials))" \
  test "$(attribute run.dom body data-trials)" = "$want"
check "transport page: the trial picker names the failures" grep -q 'FAILED, ' run.dom
failed=$("$PY" -c "
import json; r = json.load(open('run.json'))['trial_results']
f = [t for t in r if not t['success']]; print(f[0]['trial'] if f else '')")
check "this run has a failed trial to look at" test -n "$failed"
# The pallet at two times of the failed trial, against the poses the run wrote (CSV, 0.1 mm).
for t in 6.0 21.4; do
  browse "file://$T/run.html?trial=$failed&t=$t" "at$t.dom" --screenshot="$T/at$t.png"
  check "t=$t: the page shows trial $failed, paused" \
    test "$(attribute "at$t.dom" body data-trial)/$(attribute "at$t.dom" body data-playing)" = "$failed/0"
  got="$(attribute "at$t.dom" pallet data-x) $(attribute "at$t.dom" pallet data-y) $(attribute "at$t.dom" pallet data-theta)"
  "$PY" - run.csv "$failed" "$t" "$got" >"at$t.check" <<'EOF'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["trial"] == sys.argv[2]]
t = float(sys.argv[3]); got = [float(v) for v in sys.argv[4].split()]
row = max((r for r in rows if float(r["t_s"]) <= t + 1e-9), key=lambda r: float(r["t_s"]))
want = [float(row["object_x"]), float(row["object_y"]), float(row["object_theta"])]
print("pallet drawn at %s, recorded %s at t %s" % (got, want, row["t_s"]))
sys.exit(0 if len(got) == 3 and all(abs(a - b) <= 0.0011 for a, b in zip(got, want)) else 1)
EOF
  rc=$?
  check "t=$t: the pallet is drawn at the recorded pose ($(cat "at$t.check"))" test $rc -eq 0
done
browse "file://$T/run.html?trial=$failed&t=6.0" again.dom --screenshot="$T/again.png"
check "screenshots taken" test -s at6.0.png -a -s at21.4.png -a -s again.png
check "screenshots: two times differ" bash -c "! cmp -s '$T/at6.0.png' '$T/at21.4.png'"
check "screenshots: one time twice is the same" cmp -s "$T/at6.0.png" "$T/again.png"
recoveries=$("$PY" -c "
import json; r = json.load(open('run.json'))['trial_results']
print([t for t in r if t['trial'] == $failed][0]['recoveries'])")
check "the failed trial's $recoveries recoveries are marked" \
  test "$(grep -o '<path class="recovery"' at6.0.dom | wc -l)" -eq "$recoveries"
check "the failed trial's end is marked" grep -q '<circle class="failure"' at6.0.dom
browse "file://$T/run.html?trial=999" bad.dom
check "?trial=999 (not in the page) is reported on the page" test "$(attribute bad.dom body data-errors)" = 1

# ---- a sim page ---------------------------------------------------------------------------
"$TSDSIM" --sle 6 --policy random --trials 5 --html sim.html --json >sim.json
browse "file://$T/sim.html?t=3" sim.dom
check "sim page: runs without an error" clean sim.dom
want=$("$PY" -c "import json; d = json.load(open('sim.json')); print(min(d['successes'], 3) + d['trials'] - d['successes'])")
check "sim page: the first 3 successes and every failure, $want (got $(attribute sim.dom body data-trials))" \
  test "$(attribute sim.dom body data-trials)" = "$want"
check "sim page: a sim page" test "$(attribute sim.dom body data-kind)" = sim

echo "html pages: $pass passed, $fail failed"
[ "$fail" -eq 0 ]

# Shared by the CLI contract tests (sourced): a temp dir $T, check/run helpers, the tally.
# run CMD...: runs CMD with stdout in $T/out, stderr in $T/err and its exit code in $RC.
PY=/usr/bin/python3
T=$(mktemp -d) || exit 70
trap 'rm -rf "$T"' EXIT
pass=0 fail=0 RC=0
check() {
  local what=$1; shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $what (exit $RC; $(head -c 300 "$T/err"))" >&2; fi
}
run() { timeout $((300 * ${TSD_TIMEOUT_SCALE:-1})) "$@" >"$T/out" 2>"$T/err"; RC=$?; }
is_rc() { [ "$RC" -eq "$1" ]; }
# One error line on stderr that contains the text.
one_line() { [ "$(awk 'END { print NR }' "$T/err")" = 1 ] && grep -qF -- "$1" "$T/err"; }
# Prints the tally; the script's exit code says whether every check passed.
finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}

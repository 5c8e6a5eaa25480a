#!/usr/bin/env bash
# Killed mid-run, nothing lost: tsdtrain is killed with SIGKILL at chosen points — half-way
# through writing a checkpoint's file, between a checkpoint's two files, during the final save,
# at an unplanned moment, and again while resuming — and each time `tsdtrain --resume` (or, when
# no checkpoint was complete yet, the same command again) ends with the weights and learning
# curve of a run never interrupted (cmp), no checkpoint and no temporary file left behind.
# The kill points come from TSD_TEST_KILL (core/src/atomic_file.cpp): stage:N kills half-way
# through the process's N-th temporary file, rename:N just before its N-th rename into place.
# Usage: bash kill_resume.sh PATH_TO_TSDTRAIN
set -u
TSDTRAIN=${1:?usage: kill_resume.sh PATH_TO_TSDTRAIN}
case $TSDTRAIN in /*) ;; *) TSDTRAIN=$PWD/$TSDTRAIN ;; esac
T=$(mktemp -d) || { echo "cannot make a temp dir" >&2; exit 70; }
trap 'rm -rf "$T"' EXIT
LIMIT=$((300 * ${TSD_TIMEOUT_SCALE:-1}))
# A small run of the rl preset: two units, each followed by a checkpoint (two files), then the
# model (weights.safetensors, model.json, training.csv): renames 1-4 are the checkpoints', 5-7
# the model's.
ARGS=(--sle 4 --preset rl --max-units 2 --seed 3 --quiet --set unit_episodes=10
      --set test_episodes=5 --set confirm_episodes=0 --set iterations_per_episode=10
      --set network.hidden=32,32 --set batch=32 --set epsilon_decay_episodes=20)

pass=0 fail=0
check() { # check DESCRIPTION COMMAND...
  local what=$1; shift
  if "$@"; then pass=$((pass + 1)); return 0; fi
  fail=$((fail + 1)); echo "FAIL: $what" >&2; return 1
}
train() { timeout "$LIMIT" "$TSDTRAIN" "${ARGS[@]}" --out "$1" 2>>"$T/log"; }
# Finishes an interrupted run as a user would: --resume when a checkpoint is there, else the
# same command again; then compares it with the straight run.
finish_and_compare() { # finish_and_compare WHAT DIR
  local what=$1 dir=$2 rc
  if [ -f "$dir/checkpoint.json" ]; then
    timeout "$LIMIT" "$TSDTRAIN" --resume "$dir" --quiet 2>>"$T/log"; rc=$?
  else
    train "$dir"; rc=$?
  fi
  check "$what: finishing exits 0 (got $rc)" test "$rc" -eq 0 || return
  check "$what: the weights of the uninterrupted run" cmp -s "$T/straight/weights.safetensors" "$dir/weights.safetensors"
  check "$what: its learning curve" cmp -s "$T/straight/training.csv" "$dir/training.csv"
  check "$what: no checkpoint left" test ! -e "$dir/checkpoint.tsd" -a ! -e "$dir/checkpoint.json"
  check "$what: no temporary file left" test -z "$(find "$dir" -name '.*.tmp*')"
}

train "$T/straight"; rc=$?
check "the uninterrupted run: exit 0" test "$rc" -eq 0 || { echo "$(cat "$T/log")" >&2; exit 1; }
(TSD_TEST_KILL=rename:8 train "$T/count") 2>/dev/null; rc=$?
check "the run makes exactly 7 renames (rename:8 never reached: exit 0, got $rc)" test "$rc" -eq 0

for point in stage:1 rename:1 rename:2 stage:3 rename:3 rename:4 rename:5 rename:6 rename:7; do
  dir=$T/k_${point/:/_}
  (TSD_TEST_KILL=$point train "$dir") 2>/dev/null; rc=$?  # (bash's "Killed" line not shown)
  check "killed at $point: by SIGKILL (exit 137, got $rc)" test "$rc" -eq 137 || continue
  # What the kill left, to compare below.
  cp "$dir/checkpoint.tsd" "$T/ckpt_${point/:/_}" 2>/dev/null
  finish_and_compare "killed at $point" "$dir"
done
# Between a checkpoint's two files (rename:2, rename:4) the new checkpoint.tsd is in place:
# the same state as when both files are (rename:3, rename:5: the next write not begun). Every
# byte the same but the wall time trained so far (a double at bytes 37-44, after the magic,
# seed, started flag, next unit, episode and step counts: learning/src/trainer.cpp).
same_state() { cmp -s -n 37 "$1" "$2" && cmp -s -i 45 "$1" "$2"; }
check "killed between unit 1's two files: its checkpoint.tsd is unit 1's" same_state "$T/ckpt_rename_2" "$T/ckpt_rename_3"
check "killed between unit 2's two files: its checkpoint.tsd is unit 2's" same_state "$T/ckpt_rename_4" "$T/ckpt_rename_5"
check "unit 2's checkpoint is not unit 1's" test -s "$T/ckpt_rename_4" -a -s "$T/ckpt_rename_3"
check "unit 2's checkpoint is not unit 1's (its state)" sh -c "! cmp -s -n 37 '$T/ckpt_rename_3' '$T/ckpt_rename_4'"
check "killed before any rename: no checkpoint" test ! -e "$T/ckpt_rename_1"

# Killed again while resuming (at the resumed run's first checkpoint rename), then resumed.
dir=$T/twice
(TSD_TEST_KILL=rename:3 train "$dir") 2>/dev/null
(TSD_TEST_KILL=rename:1 timeout "$LIMIT" "$TSDTRAIN" --resume "$dir" --quiet 2>>"$T/log") 2>/dev/null
rc=$?
check "killed while resuming: by SIGKILL (exit 137, got $rc)" test "$rc" -eq 137
finish_and_compare "killed, resumed, killed again" "$dir"

# An unplanned moment: SIGKILL from outside once the first checkpoint is there (tsdtrain itself
# in the background, not under timeout, so that $! is its PID).
dir=$T/outside
"$TSDTRAIN" "${ARGS[@]}" --out "$dir" 2>>"$T/log" & P=$!
for _ in $(seq $((3000 * ${TSD_TIMEOUT_SCALE:-1}))); do [ -f "$dir/checkpoint.json" ] && break; sleep 0.01; done
kill -KILL "$P" 2>/dev/null; wait "$P" 2>/dev/null; rc=$?
check "killed from outside: by SIGKILL (exit 137, got $rc)" test "$rc" -eq 137
finish_and_compare "killed from outside" "$dir"

echo "kill_resume: $pass passed, $fail failed"
[ "$fail" -eq 0 ]

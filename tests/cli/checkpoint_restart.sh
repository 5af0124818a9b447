#!/bin/bash
# Checkpoint and restart (docs/design.md §Checkpoint and restart): a case run for 4 revolutions in
# one go, and the same case run with --checkpoint-every 1 and killed (kill -9) while it writes its
# third checkpoint (ROTORLAB_TEST_CHECKPOINT_PAUSE=3 stops it with state.bin half written), then
# continued with `rotorlab run --restart` from the checkpoint of revolution 2, must give
# bitwise-identical loads.csv, wake/history.csv (but for its wall times), summary.json
# coefficients (compare_runs.sh) and the files of blade/, body/, wake/ and vtk/.
# Also: a checkpoint whose manifest names another build, and one whose state.bin is cut short, are
# refused with exit 2 (and loads.csv left alone).
# Options: --yaml asks for the checkpoints with output.checkpoint_every_revs instead of
# --checkpoint-every; --between-renames also restarts a copy whose checkpoint/ has been renamed to
# checkpoint.old/ (a kill between the two renames that replace a checkpoint) and compares it too.
# Usage: checkpoint_restart.sh ROTORLAB [--yaml] [--between-renames] CASE [run options giving 4 revolutions...]
set -u
exe=$1; shift
every=(--checkpoint-every 1)
renames=0
while [ $# -gt 0 ]; do
  case $1 in
    --yaml) every=(--set output.checkpoint_every_revs=1); shift ;;
    --between-renames) renames=1; shift ;;
    *) break ;;
  esac
done
case_file=$1; shift
work=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill -9 $pid 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$exe" run "$case_file" -o "$work/whole" --quiet "$@" 2>"$work/err_whole" || { cat "$work/err_whole"; fail "the whole run failed"; }
rows=$(($(wc -l <"$work/whole/loads.csv") - 1))
[ $((rows % 4)) -eq 0 ] || fail "the whole run has $rows steps, not 4 revolutions"
half=$((rows / 2))

ROTORLAB_TEST_CHECKPOINT_PAUSE=3 "$exe" run "$case_file" -o "$work/part" --quiet "${every[@]}" "$@" \
  2>"$work/err_part" &
pid=$!
# Wait (no time limit: ctest's timeout applies) until the run pauses inside its third checkpoint.
while [ ! -e "$work/part/checkpoint.tmp/paused" ]; do
  kill -0 $pid 2>/dev/null || { cat "$work/err_part"; fail "the run ended before its third checkpoint"; }
  sleep 0.2
done
kill -9 $pid
wait $pid 2>/dev/null
pid=
[ -f "$work/part/checkpoint/state.bin" ] || fail "no checkpoint left after kill -9 during the next one"
killed_rows=$(($(wc -l <"$work/part/loads.csv") - 1))
[ "$killed_rows" -eq $((3 * rows / 4)) ] || fail "loads.csv has $killed_rows rows at the kill, expected $((3 * rows / 4))"

if [ $renames -eq 1 ]; then
  cp -r "$work/part" "$work/renamed"
  mv "$work/renamed/checkpoint" "$work/renamed/checkpoint.old"
  "$exe" run --restart "$work/renamed" 2>"$work/err_renamed" || { cat "$work/err_renamed"; fail "the restart from checkpoint.old failed"; }
  grep -qF "restart from $work/renamed/checkpoint.old at step $half of $rows" "$work/err_renamed" ||
    { cat "$work/err_renamed"; fail "the restart did not take checkpoint.old at step $half"; }
  [ -f "$work/renamed/checkpoint/state.bin" ] && [ ! -e "$work/renamed/checkpoint.old" ] ||
    fail "the restart's next checkpoint did not replace checkpoint.old by checkpoint"
  /bin/bash "$(dirname "$0")/compare_runs.sh" "$work/whole" "$work/renamed" "one run" "a restart from checkpoint.old" ||
    exit 1
fi

cp -r "$work/part" "$work/other_build"
sed -i 's/^plugin_abi .*/plugin_abi 0/' "$work/other_build/checkpoint/manifest.txt"
"$exe" run --restart "$work/other_build" --quiet 2>"$work/err_other"
rc=$?
[ $rc -eq 2 ] || fail "a restart with another build's manifest exited with $rc, expected 2"
grep -qF "the checkpoint was written by another build or plugin set: 'plugin_abi 0' then, 'plugin_abi " \
  "$work/err_other" || { cat "$work/err_other"; fail "no message naming the differing build"; }

cp -r "$work/part" "$work/torn"
head -c 1000 "$work/part/checkpoint/state.bin" >"$work/torn/checkpoint/state.bin"
"$exe" run --restart "$work/torn" --quiet 2>"$work/err_torn"
rc=$?
[ $rc -eq 2 ] || fail "a restart from a truncated state.bin exited with $rc, expected 2"
grep -qF "rotorlab: error: --restart '$work/torn': $work/torn/checkpoint/state.bin: in kernel" "$work/err_torn" &&
  grep -qF ": the archive ends inside '" "$work/err_torn" || { cat "$work/err_torn"; fail "no message naming the torn entry"; }
cmp -s "$work/torn/loads.csv" "$work/part/loads.csv" || fail "the refused restart changed loads.csv"

"$exe" run --restart "$work/part" 2>"$work/err_restart" || { cat "$work/err_restart"; fail "the restart failed"; }
grep -qF "restart from $work/part/checkpoint at step $half of $rows" "$work/err_restart" ||
  { cat "$work/err_restart"; fail "the restart did not start at step $half of $rows"; }
[ ! -e "$work/part/checkpoint.tmp" ] || fail "the killed checkpoint's temporary folder is left behind"
if [ -f "$work/whole/wake/history.csv" ]; then  # every column but the wall times (time_*_s)
  keep() { awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i !~ /^time_.*_s$/) k[i] = 1 }
    { s = ""; for (i = 1; i <= NF; ++i) if (i in k) s = s "," $i; print s }' "$1"; }
  cmp -s <(keep "$work/whole/wake/history.csv") <(keep "$work/part/wake/history.csv") ||
    fail "wake/history.csv differs between one run and the restart (wall times aside)"
  echo "ok: wake/history.csv identical but for the wall times ($(($(wc -l <"$work/part/wake/history.csv") - 1)) rows)"
fi
# Every file written at the end from the state (blade maps, body surfaces, wake geometry, VTK series)
for d in blade body wake vtk; do
  [ -d "$work/whole/$d" ] || continue
  diff -r -q -x history.csv "$work/whole/$d" "$work/part/$d" >"$work/diff_$d" ||
    { cat "$work/diff_$d"; fail "$d/ differs between one run and the restart"; }
  echo "ok: $d/ identical ($(find "$work/part/$d" -type f ! -name history.csv | wc -l) files)"
done
exec /bin/bash "$(dirname "$0")/compare_runs.sh" "$work/whole" "$work/part" "one run" "a restart at step $half"

#!/bin/bash
# One case run with OMP_NUM_THREADS=1 and =2 must give bitwise-identical results: loads.csv (every
# step, as written) and summary.json's component and vehicle coefficients (compare_runs.sh).
# Usage: threads_agree.sh ROTORLAB CASE [run options...]
set -u
exe=$1; shift
case_file=$1; shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for t in 1 2; do
  OMP_NUM_THREADS=$t "$exe" run "$case_file" -o "$work/t$t" --quiet "$@" 2>"$work/err$t"
  rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAIL: the run with $t thread(s) exited with $rc:"; cat "$work/err$t"; exit 1
  fi
done
exec /bin/bash "$(dirname "$0")/compare_runs.sh" "$work/t1" "$work/t2" "1 thread" "2 threads"

#!/bin/bash
# One case run with OMP_NUM_THREADS=1 and =2 must give bitwise-identical results: loads.csv (every
# step, as written) and summary.json's component and vehicle coefficients (round-trip doubles).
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
if ! cmp -s "$work/t1/loads.csv" "$work/t2/loads.csv"; then
  echo "FAIL: loads.csv differs between 1 and 2 threads:"
  diff "$work/t1/loads.csv" "$work/t2/loads.csv" | head -5
  exit 1
fi
/usr/bin/python3 - "$work/t1/summary.json" "$work/t2/summary.json" <<'PY' || exit 1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
n = 0
for block in ("components", "vehicle"):
    for name, coeffs in (a.get(block) or {}).items():
        items = coeffs.items() if isinstance(coeffs, dict) else [(name, coeffs)]
        other = b[block][name] if isinstance(coeffs, dict) else b[block]
        for k, v in items:
            if isinstance(v, float):
                n += 1
                if other.get(k) != v:
                    sys.exit(f"FAIL: summary.json {block}.{name}.{k}: {v!r} with 1 thread, {other.get(k)!r} with 2")
if n < 8:
    sys.exit(f"FAIL: only {n} coefficients compared")
print(f"ok: loads.csv identical ({sum(1 for _ in open(sys.argv[1].replace('summary.json', 'loads.csv')))} lines), "
      f"{n} summary coefficients bitwise equal")
PY

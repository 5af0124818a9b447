#!/bin/bash
# Two runs' results must be bitwise identical: loads.csv (every step, as written) and
# summary.json's component and vehicle coefficients (round-trip doubles).
# Usage: compare_runs.sh DIR_A DIR_B "what A is" "what B is"
set -u
a=$1 b=$2 la=$3 lb=$4
if ! cmp -s "$a/loads.csv" "$b/loads.csv"; then
  echo "FAIL: loads.csv differs between $la and $lb:"
  diff "$a/loads.csv" "$b/loads.csv" | head -5
  exit 1
fi
/usr/bin/python3 - "$a/summary.json" "$b/summary.json" "$la" "$lb" <<'PY' || exit 1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
la, lb = sys.argv[3:5]
n = 0
for block in ("components", "vehicle"):
    for name, coeffs in (a.get(block) or {}).items():
        items = coeffs.items() if isinstance(coeffs, dict) else [(name, coeffs)]
        other = b[block][name] if isinstance(coeffs, dict) else b[block]
        for k, v in items:
            if isinstance(v, float):
                n += 1
                if other.get(k) != v:
                    sys.exit(f"FAIL: summary.json {block}.{name}.{k}: {v!r} with {la}, {other.get(k)!r} with {lb}")
if n < 8:
    sys.exit(f"FAIL: only {n} coefficients compared")
rows = sum(1 for _ in open(sys.argv[1].replace('summary.json', 'loads.csv'))) - 1
print(f"ok: loads.csv identical ({rows} rows), {n} summary coefficients bitwise equal")
PY

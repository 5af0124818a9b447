#!/usr/bin/env python3
"""Plot of a `rotorlab sweep` table: chosen summary numbers against one swept parameter.

    sweep_plot.py DIR/sweep.csv --x rotors.rotor.collective_deg --y components.rotor.CT [--y ...] -o DIR/sweep.png

One panel per --y column; points whose run did not end with exit code 0 are left out and counted
in the title. Each --group column (another swept parameter of a factorial sweep) gives one line per
combination of its values.
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("table")
    ap.add_argument("--x", required=True, help="a swept column")
    ap.add_argument("--y", action="append", required=True, help="a summary column (repeatable)")
    ap.add_argument("--group", action="append", default=[], help="another swept column: one line per value")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args(argv)
    with open(a.table, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"sweep_plot: {a.table} has no rows")
    head = list(rows[0].keys())
    for c in [a.x] + a.y + a.group:
        if c not in head:
            sys.exit(f"sweep_plot: no column '{c}' in {a.table}; columns: {', '.join(head[:12])}, ...")
    swept = [c for c in a.group if c != a.x]
    ok = [r for r in rows if r["exit_code"] == "0" and all(r[y] != "" for y in a.y)]
    fig, axes = plt.subplots(len(a.y), 1, figsize=(6.4, 2.8 * len(a.y)), squeeze=False, sharex=True)
    groups = {}
    for r in ok:
        groups.setdefault(tuple(r[c] for c in swept), []).append(r)
    for ax, y in zip(axes[:, 0], a.y):
        for key, rs in groups.items():
            rs = sorted(rs, key=lambda r: float(r[a.x]))
            label = ", ".join(f"{c} = {v}" for c, v in zip(swept, key)) or None
            ax.plot([float(r[a.x]) for r in rs], [float(r[y]) for r in rs], "o-", ms=3, label=label)
        ax.set_ylabel(y)
        ax.grid(alpha=0.3)
        if len(groups) > 1:
            ax.legend(fontsize=7)
    axes[-1, 0].set_xlabel(a.x)
    failed = len(rows) - len(ok)
    axes[0, 0].set_title(f"{len(ok)} of {len(rows)} points" + (f" ({failed} failed)" if failed else ""))
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)


if __name__ == "__main__":
    main()

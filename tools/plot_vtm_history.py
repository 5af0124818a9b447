#!/usr/bin/python3
"""Per-revolution mean C_T of one or more runs (their loads.csv), against the measured value.

usage: plot_vtm_history.py PNG RUN_DIR:LABEL [RUN_DIR:LABEL ...] [--rotor NAME] [--measured CT]
Prints the table (revolution, C_T, deviation from --measured in %) and writes the plot.
"""
import argparse
import csv
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def per_rev(run, rotor):
    with open(os.path.join(run, "loads.csv")) as f:
        rows = list(csv.DictReader(f))
    psi = [float(r["psi_main_deg"]) for r in rows]
    n = next((i + 1 for i in range(1, len(psi)) if abs(psi[i] % 360.0) < 1e-6), len(psi))
    ct = [float(r[rotor + ".CT"]) for r in rows]
    return [sum(ct[k * n:(k + 1) * n]) / n for k in range(len(ct) // n)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("png")
    ap.add_argument("runs", nargs="+", help="RUN_DIR:LABEL")
    ap.add_argument("--rotor", default="rotor")
    ap.add_argument("--measured", type=float, default=0.00459)
    a = ap.parse_args()
    plt.figure(figsize=(6.4, 3.8))
    for spec in a.runs:
        run, _, label = spec.partition(":")
        c = per_rev(run, a.rotor)
        print(label or run, " ".join("%d:%.5f(%+.1f%%)" % (k + 1, x, 100 * (x / a.measured - 1))
                                     for k, x in enumerate(c)))
        plt.plot(range(1, len(c) + 1), c, "o-", ms=3, label=label or run)
    plt.axhline(a.measured, color="k", lw=1, label="measured %.5f" % a.measured)
    plt.axhspan(0.98 * a.measured, 1.02 * a.measured, color="k", alpha=0.08, label="±2 % (measurement scatter)")
    plt.ylim(0.9 * a.measured, 1.12 * a.measured)
    plt.xlabel("revolution")
    plt.ylabel("C_T, mean over the revolution")
    plt.grid(alpha=0.3)
    plt.legend(fontsize=7)
    plt.tight_layout()
    plt.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""README figure: Caradonna-Tung hover (8 deg) sectional lift, rotorlab vs measurement.

Usage (from the repository root, after building):
  build/bin/rotorlab run configs/validation/caradonna_tung_hover.yaml -o out/ct_be --quiet
  build/bin/rotorlab run configs/validation/caradonna_tung_hover_weissinger_l.yaml -o out/ct_wl --quiet
  /usr/bin/python3 tools/plot_readme.py out/ct_be out/ct_wl docs/img/caradonna_tung_cl.png
"""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def blade_map(d):
    rows = list(csv.DictReader(open(d + "/blade/rotor.csv")))
    psi0 = rows[0]["psi_deg"]
    rows = [r for r in rows if r["psi_deg"] == psi0]
    return [float(r["r_over_R"]) for r in rows], [float(r["cl"]) for r in rows]


def ct(d):
    return json.load(open(d + "/summary.json"))["components"]["rotor"]["CT"]


def main(be, wl, out):
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data",
                        "caradonna_tung_1981_sectional_CL_theta8.csv")
    mr, mc = [], []
    for l in open(data):
        if l[0].isdigit():
            a, b = l.split(",")
            mr.append(float(a)); mc.append(float(b))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for d, label, style in ((be, "blade_element + uniform_inflow", "-"), (wl, "weissinger_l + uniform_inflow", "--")):
        r, c = blade_map(d)
        ax.plot(r, c, style, lw=2, label=f"{label} (C_T = {ct(d):.5f})")
    ax.plot(mr, mc, "ko", ms=7, label="Caradonna & Tung 1981, measured (C_T = 0.00459)")
    ax.set_xlabel("r/R"); ax.set_ylabel("sectional C_l")
    ax.set_title("Caradonna–Tung rotor in hover, θ = 8°, M_tip = 0.44")
    ax.set_xlim(0.15, 1.0); ax.set_ylim(0, 0.6); ax.grid(alpha=0.3); ax.legend(loc="lower center", fontsize=8)
    fig.tight_layout(); fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main(*sys.argv[1:4])

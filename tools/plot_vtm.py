#!/usr/bin/python3
"""Plots a VTM run (docs/vtm.md): |omega| in the plane y = 0 from DIR/wake/vtm_cells.csv (run with
--set wake.write_cells_csv=true), and the
sectional C_l of blade 0 (last revolution, DIR/blade/rotor.csv) against Caradonna & Tung's Table 17.

Usage: plot_vtm.py RUN_DIR OUT.png
"""
import collections
import csv
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, out = sys.argv[1], sys.argv[2]
R = 1.143
cells = list(csv.DictReader(open(run + "/wake/vtm_cells.csv")))
h = min(float(c["h"]) for c in cells)  # the finest level
xs, zs, ws = [], [], []
for c in cells:
    y = float(c["y"])
    if 0.0 < y < h:  # the cell layer just above y = 0
        xs.append(float(c["x"]) / R)
        zs.append(float(c["z"]) / R)
        ws.append(math.sqrt(float(c["wx"]) ** 2 + float(c["wy"]) ** 2 + float(c["wz"]) ** 2))
fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
sc = ax[0].scatter(xs, zs, c=np.log10(np.maximum(ws, 1e-3)), s=6, marker="s", cmap="viridis", vmin=0, vmax=3)
ax[0].plot([-1, 1], [0, 0], "k-", lw=2)
ax[0].set_xlabel("x/R")
ax[0].set_ylabel("z/R")
ax[0].set_aspect("equal")
ax[0].set_title("VTM cells next to the plane y = 0: log10 |ω| [1/s]")
fig.colorbar(sc, ax=ax[0], shrink=0.8)
acc = collections.defaultdict(list)
for l in open(run + "/blade/rotor.csv"):
    if l.startswith("p"):
        continue
    v = [float(x) for x in l.split(",")]
    acc[v[1]].append(v[4])
r = sorted(acc)
ax[1].plot(r, [sum(acc[k]) / len(acc[k]) for k in r], "b-", label="weissinger_l + vtm (h = R/16)")
meas = [(0.50, 0.2345), (0.68, 0.2815), (0.80, 0.2886), (0.89, 0.3143), (0.96, 0.2683)]
ax[1].plot([m[0] for m in meas], [m[1] for m in meas], "ko", label="Caradonna & Tung 1981, Table 17")
ax[1].set_xlabel("r/R")
ax[1].set_ylabel("sectional C_l")
ax[1].set_title("Caradonna–Tung, θ = 8°, 1250 rpm")
ax[1].legend(loc="lower center")
ax[1].grid(alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)

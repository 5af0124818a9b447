#!/usr/bin/python3
"""Verification plots for the vortex_panels body plugin (docs/vortex_panels.md).

Usage: tools/plot_vortex_panels.py SPHERE_RUN ROBIN_RUN ABC_RUN [-o docs/img]
Each *_RUN is the output directory of `rotorlab run` for configs/validation/sphere.yaml,
robin_fuselage.yaml and abc_fuselage_tailplane.yaml. Writes vortex_panels_sphere.png and
vortex_panels_centreline.png.
"""
import argparse
import csv
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sphere")
    ap.add_argument("robin")
    ap.add_argument("abc")
    ap.add_argument("-o", "--out", default="docs/img")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    s = read(os.path.join(a.sphere, "sphere_centreline.csv"))
    th = [math.degrees(math.acos(max(-1.0, min(1.0, 1 - 2 * r["x_over_length"])))) for r in s]
    exact = [1 - 2.25 * math.sin(math.radians(t)) ** 2 for t in th]
    err = max(abs(r["cp_inst"] - e) for r, e in zip(s, exact))
    fig, ax = plt.subplots(figsize=(6, 4))
    tt = [i * 0.5 for i in range(361)]
    ax.plot(tt, [1 - 2.25 * math.sin(math.radians(t)) ** 2 for t in tt], "k-", label="exact 1 − 9/4 sin²θ")
    ax.plot(th, [r["cp_inst"] for r in s], "o", ms=4, label=f"vortex rings, 1920 panels (max err {err:.3f})")
    ax.set_xlabel("θ from the front stagnation point [deg]")
    ax.set_ylabel("C_p")
    ax.set_title("Sphere in uniform flow, top centreline")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "vortex_panels_sphere.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(7, 4))
    for run, name, label in ((a.robin, "robin", "ROBIN (pylon), μ ≈ 0.151 basis"),
                             (a.abc, "fuselage", "ABC fuselage + tailplane, μ = 0.15")):
        r = read(os.path.join(run, f"{name}_centreline.csv"))
        ax.plot([x["x_over_length"] for x in r], [x["cpm_mean"] for x in r], "-", label=label)
    ax.invert_yaxis()
    ax.set_xlabel("x/ℓ")
    ax.set_ylabel("mean C'_p = 100 (p − p∞)/(½ρ(ΩR)²)")
    ax.set_title("Top-centreline pressure, bodies alone in the freestream")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "vortex_panels_centreline.png"), dpi=120)
    print(f"sphere max |ΔC_p| = {err:.4f}; wrote {a.out}/vortex_panels_sphere.png, vortex_panels_centreline.png")


if __name__ == "__main__":
    main()

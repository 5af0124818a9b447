#!/usr/bin/python3
"""Tip-vortex trajectory (z/R, r/R against wake age) from a VTM run's wake/vtm_cells.csv (written
when the case sets wake.write_cells_csv: true).

Hover, rotor at the origin, e3 = +z, anticlockwise, psi = 0 along +x. Blade b sits at its final
azimuth psi_b; the vertical half-plane at azimuth psi_b - psi_w then holds this blade's tip vortex of
age psi_w, and below it those of ages psi_w + k 360/Nb (the other blades'). The cells within 0.75 h
of the half-plane are binned on an (r, z) mesh of spacing h (mean |omega| per bin); the local maxima
of that image in r/R --rmin (0.75) ... --rmax (1.02; the rolled-up starting vortex lies outside) above `--floor` times the image's peak, ordered from the top down,
are the successive vortex passages (maxima within 2.5 h of a stronger one are dropped: one core
can show two). Points more than 1.5 h from the running median of 7 ages are dropped. Each is placed at the |omega|-weighted centroid of its 3 x 3
bins. Printed: CSV psi_w_deg, z_over_R (positive below the disk), r_over_R, omega (peak bin mean
|omega|, 1/s), averaged over the blades, for ages from --start to --end.

usage: vtm_tip_vortex.py RUN_DIR... [--plot PNG --label L ... --measured CSV] [--radius R] [--blades N] [--start DEG]
       [--end DEG] [--floor F] [--rmin X] [--rmax X]
"""
import argparse
import csv
import math
import os

import numpy as np


def passages(x, y, z, w, h, R, plane, floor, rmin, rmax):
    r = np.hypot(x, y)
    phi = np.arctan2(y, x)
    dphi = np.angle(np.exp(1j * (phi - plane)))
    sel = (np.abs(dphi) * np.maximum(r, h) < 0.75 * h) & (r > 0.5 * R) & (r < 1.3 * R) & (z < 0.5 * h)
    r, z, w = r[sel], z[sel], w[sel]
    ir = np.floor(r / h).astype(int)
    iz = np.floor(-z / h).astype(int)
    nr, nz = ir.max() + 2, iz.max() + 2
    s = np.zeros((nr, nz))
    c = np.zeros((nr, nz))
    np.add.at(s, (ir, iz), w)
    np.add.at(c, (ir, iz), 1.0)
    img = np.where(c > 0, s / np.maximum(c, 1), 0.0)
    peak = img[int(rmin * R / h):int(rmax * R / h) + 1, :].max()
    found = []
    for i in range(max(1, int(rmin * R / h)), min(nr - 1, int(rmax * R / h) + 1)):
        for k in range(0, nz - 1):
            v = img[i, k]
            if v < floor * peak:
                continue
            nb = img[i - 1:i + 2, max(k - 1, 0):k + 2]
            if v < nb.max():
                continue
            ws = nb.sum()
            rr = (np.arange(i - 1, i + 2)[:, None] + 0.5) * h
            zz = (np.arange(max(k - 1, 0), k + 2)[None, :] + 0.5) * h
            found.append(((nb * zz).sum() / ws / R, (nb * rr).sum() / ws / R, v))
    found.sort(key=lambda f: -f[2])
    merged = []  # one vortex may show two maxima: keep the stronger within 2.5 h
    for f in found:
        if all(math.hypot(f[0] - m[0], f[1] - m[1]) * R > 2.5 * h for m in merged):
            merged.append(f)
    merged.sort()
    return merged


def track(run, a):
    """[(age_deg, z/R, r/R, omega, n_blades)] of one run."""
    R = a.radius
    with open(os.path.join(run, "loads.csv")) as f:
        psi = float(list(csv.DictReader(f))[-1]["psi_main_deg"])
    path = os.path.join(run, "wake", "vtm_cells.csv")
    d = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    h = d[:, 6].min()  # the finest level
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    w = np.linalg.norm(d[:, 3:6], axis=1)
    spacing = 360.0 / a.blades
    rows = {}
    for b in range(a.blades):
        psib = psi + spacing * b
        for age0 in np.arange(a.start, a.start + spacing - 1e-9, 5.0):
            for k, p in enumerate(passages(x, y, z, w, h, R, math.radians(psib - age0), a.floor, a.rmin, a.rmax)):
                age = age0 + k * spacing
                if age <= a.end:
                    rows.setdefault(age, []).append(p)
    out = [(age,) + tuple(np.array(rows[age]).mean(axis=0)) + (len(rows[age]),) for age in sorted(rows)]
    # A passage missed or an extra maximum shifts the count for one age: drop the points more
    # than 1.5 h (z or r) from the running median of 7 ages.
    zs = np.array([o[1] for o in out])
    rs = np.array([o[2] for o in out])
    keep = []
    for i, o in enumerate(out):
        lo, hi = max(0, i - 3), min(len(out), i + 4)
        if (abs(o[1] - np.median(zs[lo:hi])) * R <= 1.5 * h and
                abs(o[2] - np.median(rs[lo:hi])) * R <= 1.5 * h):
            keep.append(o)
    return keep


def plot(runs, labels, a, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    m = None
    if os.path.isfile(a.measured):
        m = np.loadtxt(a.measured, delimiter=",", comments="#", skiprows=4)
    else:
        print("vtm_tip_vortex: no measurement at %s (--measured), plotting the runs only" % a.measured)
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for run, lab in zip(runs, labels):
        t = np.array(track(run, a))
        ax[0].plot(t[:, 0], t[:, 1], ".-", ms=3, label=lab)
        ax[1].plot(t[:, 0], t[:, 2], ".-", ms=3, label=lab)
    for k, col in ((0, 1), (1, 2)):
        if m is not None:
            ax[k].plot(m[:, 0], m[:, col], "ko", label="measured fit, TM-81232 Fig. 9 (+-0.01)")
        ax[k].set_xlabel("wake age [deg]")
        ax[k].grid(alpha=0.3)
    ax[0].set_ylabel("z/R below the disk")
    ax[1].set_ylabel("r/R")
    ax[0].legend(fontsize=7)
    fig.suptitle("Caradonna-Tung 8 deg: VTM tip-vortex trajectory (tools/vtm_tip_vortex.py)", fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", nargs="+")
    ap.add_argument("--label", action="append", help="legend label per run (with --plot)")
    ap.add_argument("--plot", help="write a PNG of z/R and r/R against age, with the measurement")
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--measured", default=os.path.join(here, "..", "..", "shared", "data",
                                                       "caradonna_tung_1981_fig9_wake_theta8_approx.csv"),
                    help="the measured trajectory CSV (default: ../shared/data next to the repository)")
    ap.add_argument("--radius", type=float, default=1.143)
    ap.add_argument("--blades", type=int, default=2)
    ap.add_argument("--start", type=float, default=70.0)
    ap.add_argument("--end", type=float, default=450.0)
    ap.add_argument("--floor", type=float, default=0.15)
    ap.add_argument("--rmin", type=float, default=0.75, help="inner edge of the search, r/R")
    ap.add_argument("--rmax", type=float, default=1.02, help="outer edge (excludes the starting vortex)")
    a = ap.parse_args()
    if a.plot:
        plot(a.run, a.label or a.run, a, a.plot)
        return
    print("psi_w_deg,z_over_R,r_over_R,omega,blades")
    for run in a.run:
        for t in track(run, a):
            print("%.0f,%.4f,%.4f,%.1f,%d" % t)


if __name__ == "__main__":
    main()

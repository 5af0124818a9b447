#!/usr/bin/python3
"""Verification plots of the Weissinger-L blade model (docs/weissinger_l.md).

Runs BUILD/bin/weissinger_l_verify (wing lift slopes, panel convergence, elliptic loading, Gormont
loop) and BUILD/bin/rotorlab on the Caradonna-Tung hover cases (weissinger_l open and closed near
wake, blade_element), then writes docs/img/weissinger_l_*.png. Needs python3-matplotlib.
Usage: tools/plot_weissinger_l.py [--build BUILD] [--shared SHARED_DIR]
"""
import argparse
import csv
import math
import os
import subprocess
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    head, data = rows[0], rows[1:]
    return {h: [float(r[i]) for r in data] for i, h in enumerate(head)}


def run_case(build, case, out, sets=()):
    cmd = [os.path.join(build, "bin", "rotorlab"), "run", os.path.join(ROOT, case), "-o", out, "--quiet", "--force"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    d = read(os.path.join(out, "blade", "rotor.csv"))
    radii = sorted(set(d["r_over_R"]))
    cl = [sum(c for r, c in zip(d["r_over_R"], d["cl"]) if r == x) /
          sum(1 for r in d["r_over_R"] if r == x) for x in radii]
    with open(os.path.join(out, "summary.json")) as f:
        text = f.read()
    ct = float(text.split('"CT":')[1].split(",")[0])
    return radii, cl, ct


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--shared", default=os.path.join(ROOT, "..", "shared"))
    args = ap.parse_args()
    img = os.path.join(ROOT, "docs", "img")
    os.makedirs(img, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="wl_plots_")
    subprocess.run([os.path.join(args.build, "bin", "weissinger_l_verify"), tmp,
                    os.path.join(ROOT, "data", "airfoils", "naca0012.csv")], check=True)

    # 1. lift slope against aspect ratio
    d = read(os.path.join(tmp, "wing_aspect_ratio.csv"))
    plt.figure(figsize=(6, 4))
    plt.plot(d["AR"], d["CLa_prandtl"], "k-", label="Prandtl lifting line, elliptic")
    plt.plot(d["AR"], d["CLa_helmbold"], "k--", label="Helmbold (approx. lifting surface)")
    plt.plot(d["AR"], d["CLa_weissinger_elliptic"], "o", label="weissinger_l, elliptic (160 panels)")
    plt.plot(d["AR"], d["CLa_quarter_chord_elliptic"], "x", label="same, collocation: quarter_chord")
    plt.plot(d["AR"], d["CLa_weissinger_swept45"], "s", label="weissinger_l, rectangular, sweep 45 deg")
    plt.plot([5.0], [3.443], "r*", ms=12, label="Bertin & Smith Ex. 7.2 (4 panels/semispan)")
    plt.xscale("log")
    plt.xlabel("aspect ratio")
    plt.ylabel("lift slope [1/rad]")
    plt.grid(alpha=0.3)
    plt.legend(fontsize=8)
    plt.tight_layout()
    plt.savefig(os.path.join(img, "weissinger_l_lift_slope.png"), dpi=110)
    plt.close()

    # 2. panel convergence (AR 12 elliptic) and elliptic loading
    d = read(os.path.join(tmp, "wing_convergence.csv"))
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    ref = d["CLa_cosine"][-1]
    ax[0].loglog(d["panels"], [abs(x - ref) / ref for x in d["CLa_cosine"][:-1]] + [float("nan")], "o-",
                 label="cosine")
    ref_u = d["CLa_uniform"][-1]
    ax[0].loglog(d["panels"], [abs(x - ref_u) / ref_u for x in d["CLa_uniform"][:-1]] + [float("nan")], "s-",
                 label="uniform")
    n = d["panels"]
    ax[0].loglog(n[1:-1], [1.0 / x for x in n[1:-1]], "k:", label="1/N")
    ax[0].set_xlabel("panels N")
    ax[0].set_ylabel("|C_La(N) - C_La(256)| / C_La(256)")
    ax[0].set_title("elliptic wing AR 12")
    ax[0].legend(fontsize=8)
    ax[0].grid(alpha=0.3, which="both")
    w = read(os.path.join(tmp, "wing_loading.csv"))
    eta = [x / 100.0 for x in range(-100, 101)]
    ax[1].plot(eta, [math.sqrt(max(1 - e * e, 0.0)) for e in eta], "k-", label="elliptic")
    ax[1].plot(w["eta"], w["gamma_over_gamma0_weissinger"], ".", label="weissinger_l (60 cosine panels)")
    ax[1].set_xlabel("2y/b")
    ax[1].set_ylabel("Gamma / Gamma_max")
    ax[1].set_title("elliptic wing AR 6, loading")
    ax[1].legend(fontsize=8)
    ax[1].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(img, "weissinger_l_convergence.png"), dpi=110)
    plt.close(fig)

    # 3. Caradonna-Tung hover, sectional lift
    wl = run_case(args.build, "configs/validation/caradonna_tung_hover_weissinger_l.yaml", os.path.join(tmp, "wl"))
    wlc = run_case(args.build, "configs/validation/caradonna_tung_hover_weissinger_l.yaml", os.path.join(tmp, "wlc"),
                   ["blade.near_wake_closure=closed"])
    be = run_case(args.build, "configs/validation/caradonna_tung_hover.yaml", os.path.join(tmp, "be"))
    plt.figure(figsize=(6, 4))
    plt.plot(wl[0], wl[1], "-", label="weissinger_l, open near wake (C_T %.5f)" % wl[2])
    plt.plot(wlc[0], wlc[1], "--", label="weissinger_l, closed near wake (C_T %.5f)" % wlc[2])
    plt.plot(be[0], be[1], ":", label="blade_element, Prandtl tip loss, kappa 1.15 (C_T %.5f)" % be[2])
    meas = os.path.join(args.shared, "data", "caradonna_tung_1981_sectional_CL_theta8.csv")
    if os.path.exists(meas):
        m = read(meas)
        plt.plot(m["r_over_R"], m["CL"], "ko", label="Caradonna & Tung 1981 (C_T 0.00459)")
    plt.xlabel("r/R")
    plt.ylabel("sectional C_l")
    plt.title("Caradonna-Tung hover, 8 deg, uniform inflow")
    plt.ylim(0, 0.45)
    plt.grid(alpha=0.3)
    plt.legend(fontsize=7)
    plt.tight_layout()
    plt.savefig(os.path.join(img, "weissinger_l_caradonna_tung.png"), dpi=110)
    plt.close()

    # 4. Gormont loop
    g = read(os.path.join(tmp, "gormont_loop.csv"))
    plt.figure(figsize=(5, 4))
    plt.plot(g["alpha_deg"], g["cl_static"], "k.", ms=2, label="static table (NACA 0012)")
    plt.plot(g["alpha_deg"], g["cl_dynamic"], "-", label="Gormont, 10 +- 10 deg, k = 0.1")
    plt.xlabel("alpha [deg]")
    plt.ylabel("C_l")
    plt.grid(alpha=0.3)
    plt.legend(fontsize=8)
    plt.tight_layout()
    plt.savefig(os.path.join(img, "weissinger_l_gormont.png"), dpi=110)
    plt.close()
    print("C_T: weissinger_l open %.5f, closed %.5f, blade_element %.5f" % (wl[2], wlc[2], be[2]))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Reads every VTK series a run writes (DIR/vtk/*.pvd) with VTK's own XML readers (python3-vtk9)
and checks it against the run's other outputs (docs/output.md).

Usage: vtk_output_test.py ROTORLAB SOURCE_DIR OUT_DIR

Three small cases (tests/fixtures/vtk/): a rotor on uniform inflow with a panelled sphere, a
prescribed wake and a coarse VTM grid, each with output.vtk_every_steps set. For every series:
the snapshots are the steps N, 2N, ... and the last, with timestep = that step's time in
loads.csv; each file's arrays have the documented names and component counts; the cell and
point counts follow from the case (blades x stations from blade/rotor.csv; panels from
body/<name>_surface.csv; filaments and nodes from wake/tip_vortex_paths.csv; VTM cells from the
vortical cell count of wake/history.csv at that step and of summary.json at the end), and the
last snapshot's values equal those of the CSV files (blade 0's gamma and c_l at the last step,
mean C'_p per panel, filament circulation) and the summary (sum |omega| h^3 over the cells).
Exit code 0 when every check passes, 1 otherwise (each failure printed).
"""
import csv
import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError as e:  # the test needs the Debian package, it does not pass without it
    print("vtk_output_test: cannot import VTK's Python modules (%s); install python3-vtk9 "
          "(tools/bootstrap.sh test)" % e)
    sys.exit(1)
import numpy as np

rotorlab, src, out = sys.argv[1:4]
failures = []
checks = 0


def check(ok, what):
    global checks
    checks += 1
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def near(a, b, rel, what):
    check(abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), "%s: %r against %r (relative %g)" % (what, a, b, rel))


def same(a, b, what, digits=9):
    """a (array) equals b (values from a CSV of `digits` significant digits) to the CSV's precision."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    tol = 10.0 ** (1 - digits) * max(np.abs(b).max(initial=0.0), 1e-300)
    err = float(np.abs(a - b).max(initial=0.0)) if a.shape == b.shape else math.inf
    check(err <= tol, "%s: largest difference %g above %g (shapes %s, %s)" % (what, err, tol, a.shape, b.shape))


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def run(case):
    d = os.path.join(out, case)
    cmd = [rotorlab, "run", os.path.join(src, "tests", "fixtures", "vtk", case + ".yaml"), "-o", d, "--force", "--quiet"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stderr)
        sys.exit("vtk_output_test: %s exited with %d" % (" ".join(cmd), r.returncode))
    return d


def series(d, name, every):
    """[(step, time, dataset)] of DIR/vtk/NAME.pvd, checked against the steps and times of loads.csv."""
    loads = rows(os.path.join(d, "loads.csv"))
    steps = len(loads)
    want = list(range(every, steps + 1, every)) if every > 0 else []
    if not want or want[-1] != steps:
        want.append(steps)
    root = ET.parse(os.path.join(d, "vtk", name + ".pvd")).getroot()
    check(root.get("type") == "Collection", "%s.pvd is a Collection" % name)
    entries = root.findall("./Collection/DataSet")
    check(len(entries) == len(want), "%s.pvd has %d snapshots, expected %d" % (name, len(entries), len(want)))
    got = []
    for e, step in zip(entries, want):
        f = e.get("file")
        check(f == "%s_%06d%s" % (name, step, os.path.splitext(f)[1]), "%s.pvd names step %d: %s" % (name, step, f))
        near(float(e.get("timestep")), float(loads[step - 1]["time"]), 1e-9, "%s step %d timestep" % (name, step))
        reader = vtkXMLPolyDataReader() if f.endswith(".vtp") else vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(d, "vtk", f))
        reader.Update()
        got.append((step, float(e.get("timestep")), reader.GetOutput()))
    return got


def arrays(data):
    """{name: (components, numpy array)} of a vtkPointData or vtkCellData."""
    res = {}
    for i in range(data.GetNumberOfArrays()):
        a = data.GetArray(i)
        res[a.GetName()] = (a.GetNumberOfComponents(), vtk_to_numpy(a))
    return res


def layout(ds, point, cell, what):
    p, c = arrays(ds.GetPointData()), arrays(ds.GetCellData())
    check({k: v[0] for k, v in p.items()} == point, "%s point arrays %s, expected %s" % (what, {k: v[0] for k, v in p.items()}, point))
    check({k: v[0] for k, v in c.items()} == cell, "%s cell arrays %s, expected %s" % (what, {k: v[0] for k, v in c.items()}, cell))
    return p, c


# 1. Rotor on uniform inflow with a sphere: blades and body series.
d = run("rotor_body")
bmap = rows(os.path.join(d, "blade", "rotor.csv"))
stations = len({r["r_over_R"] for r in bmap})
check(stations == 10, "blade map has %d stations, the case 10" % stations)
blade_cells = {"rotor": 1, "blade": 1, "r_over_R": 1, "gamma": 1, "cl": 1, "cd": 1, "cm": 1, "alpha_deg": 1,
               "mach": 1, "inflow": 1, "force": 3, "blade_velocity": 3}
snaps = series(d, "blades", 4)
check([s for s, _, _ in snaps] == [4, 8, 12], "blades snapshots at steps %s" % [s for s, _, _ in snaps])
for step, t, ds in snaps:
    check(ds.GetNumberOfCells() == 2 * stations, "blades step %d: %d cells, 2 blades x %d stations" % (step, ds.GetNumberOfCells(), stations))
    check(ds.GetNumberOfPoints() == 4 * 2 * stations, "blades step %d: %d points, 4 per panel" % (step, ds.GetNumberOfPoints()))
    _, c = layout(ds, {}, blade_cells, "blades step %d" % step)
last = bmap[-stations:]  # blade 0 at the last step (the map's last azimuth)
for key in ("gamma", "cl", "alpha_deg"):  # blade 0 comes first
    same(c[key][1][:stations], [float(r[key]) for r in last], "blades last snapshot %s of blade 0" % key, digits=8)
near(float(c["blade"][1][stations]), 1.0, 0, "blades: the second blade's cells follow the first's")

surface = rows(os.path.join(d, "body", "ball_surface.csv"))
check(len(surface) == 8 * 12, "ball_surface.csv has %d panels, the case 8 x 12" % len(surface))
body_cells = {"cpm_mean": 1, "cpm_rms": 1, "cpm_inst": 1, "cp_mean": 1, "cp_inst": 1, "gamma": 1, "area": 1,
              "normal": 3, "surface": 1}
snaps = series(d, "body_ball", 4)
for step, t, ds in snaps:
    check(ds.GetNumberOfCells() == len(surface), "body_ball step %d: %d cells, %d panels" % (step, ds.GetNumberOfCells(), len(surface)))
    # the sphere's vertices: 7 rings of 12 between the axial stations and the two poles
    check(ds.GetNumberOfPoints() == 7 * 12 + 2, "body_ball step %d: %d points, 7 x 12 + 2" % (step, ds.GetNumberOfPoints()))
    _, c = layout(ds, {}, body_cells, "body_ball step %d" % step)
for key, column in (("cpm_mean", "cpm_mean"), ("cpm_rms", "cpm_rms"), ("cpm_inst", "cpm_inst"), ("cp_mean", "cp_mean"),
                    ("gamma", "gamma"), ("area", "area")):
    same(c[key][1], [float(r[column]) for r in surface], "body_ball last snapshot %s" % key)
same(c["normal"][1][:, 2], [float(r["nz"]) for r in surface], "body_ball last snapshot normal z")

# 2. Prescribed wake: the filaments.
d = run("prescribed")
paths = rows(os.path.join(d, "wake", "tip_vortex_paths.csv"))
filaments = len({(r["rotor"], r["blade"], r["filament"]) for r in paths})
check(filaments == 2, "tip_vortex_paths.csv has %d filaments, the case 2 (tip vortices of 2 blades)" % filaments)
snaps = series(d, "wake", 5)
check([s for s, _, _ in snaps] == [5, 10, 15, 20, 24], "wake snapshots at steps %s" % [s for s, _, _ in snaps])
for step, t, ds in snaps:
    check(ds.GetNumberOfLines() == filaments, "wake step %d: %d polylines, %d filaments" % (step, ds.GetNumberOfLines(), filaments))
    p, c = layout(ds, {"gamma": 1, "core": 1, "age_deg": 1}, {"rotor": 1, "blade": 1, "tip": 1}, "wake step %d" % step)
check(ds.GetNumberOfPoints() == len(paths), "wake last snapshot: %d points, %d nodes in tip_vortex_paths.csv" % (ds.GetNumberOfPoints(), len(paths)))
same(p["gamma"][1], [float(r["gamma"]) for r in paths], "wake last snapshot gamma", digits=10)
same(p["age_deg"][1], [float(r["age_deg"]) for r in paths], "wake last snapshot age_deg", digits=10)
same(vtk_to_numpy(ds.GetPoints().GetData())[:, 2], [float(r["z"]) for r in paths], "wake last snapshot z", digits=10)
check(set(c["tip"][1]) == {1.0}, "wake: every filament is a tip vortex")
snaps = series(d, "blades", 5)
check(all(s[2].GetNumberOfCells() == 2 * 8 for s in snaps), "prescribed blades: 2 blades x 8 panels in every snapshot")

# 3. VTM: the vortical cells.
d = run("vtm")
history = {int(r["step"]): r for r in rows(os.path.join(d, "wake", "history.csv"))}
summary = json.load(open(os.path.join(d, "summary.json")))
wake = summary["wake"]
cells = {"vorticity": 3, "vorticity_magnitude": 1, "level": 1, "cell_size": 1}
snaps = series(d, "wake", 4)
check([s for s, _, _ in snaps] == [4, 8, 12], "vtm snapshots at steps %s" % [s for s, _, _ in snaps])
for step, t, ds in snaps:
    n = int(float(history[step]["vortical_cells"]))
    check(n > 0, "vtm step %d has vortical cells" % step)
    check(ds.GetNumberOfCells() == n, "vtm step %d: %d cells, %d vortical cells in history.csv" % (step, ds.GetNumberOfCells(), n))
    check(all(ds.GetCellType(i) == 12 for i in range(ds.GetNumberOfCells())), "vtm step %d: every cell a hexahedron" % step)
    # corners are shared: fewer than 8 points per cell, at least one more than the cells
    check(n < ds.GetNumberOfPoints() < 8 * n, "vtm step %d: %d points for %d cells" % (step, ds.GetNumberOfPoints(), n))
    _, c = layout(ds, {}, cells, "vtm step %d" % step)
    near(float(np.sum(c["vorticity_magnitude"][1].astype(float) * c["cell_size"][1].astype(float) ** 3)), float(history[step]["vorticity_abs_m3_s"]),
         1e-6, "vtm step %d: sum |omega| h^3 against history.csv (Float32 cells)" % step)
check(ds.GetNumberOfCells() == int(wake["vortical_cells"]), "vtm last snapshot: %d cells, summary.json %d"
      % (ds.GetNumberOfCells(), int(wake["vortical_cells"])))
wmag = c["vorticity_magnitude"][1].astype(float)
same(np.linalg.norm(c["vorticity"][1].astype(float), axis=1), wmag, "vtm: vorticity_magnitude is |vorticity|", digits=6)
near(float(c["cell_size"][1].min()), float(wake["level0_cell_size_m"]), 1e-7, "vtm: cell_size of level 0 (Float32)")
check(str(c["vorticity"][1].dtype) == "float32", "vtm: the cells are Float32 (%s)" % c["vorticity"][1].dtype)
b = ds.GetCell(0).GetBounds()
near(b[1] - b[0], float(wake["level0_cell_size_m"]), 1e-6, "vtm: the first hexahedron's x extent is h")

print("vtk_output_test: %d checks, %d failed" % (checks, len(failures)))
sys.exit(1 if failures else 0)

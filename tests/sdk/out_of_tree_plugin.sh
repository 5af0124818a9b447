#!/usr/bin/env bash
# out_of_tree_plugin.sh BUILD_DIR SOURCE_DIR: the SDK path of docs/writing_a_plugin.md, end to end.
# Installs the build into a fresh prefix, builds templates/wake_plugin against it with
# find_package(rotorlab), loads the plugin through ROTORLAB_PLUGIN_PATH and runs the installed
# Caradonna-Tung case with it: untwisted blades, linear lift (a = 2 pi), no tip loss, no profile
# drag, no root cut-out, a constant induced velocity of 10 m/s down through the disk (above the
# momentum-theory 7.0 m/s of the resulting thrust, so the run is plausible). Strip theory with the
# exact inflow angle phi = atan(lambda/x), lambda = 10 / (Omega R), and lift normal to the local flow
# gives C_T = (sigma a / 2) int_0^1 (x^2 + lambda^2)(theta - phi) cos(phi) dx (Leishman §3.1 before
# the small-angle step, which alone would be 1.1 % off here); the midpoint rule on 200 strips is
# within 1e-4 of the integral: 1e-3.
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in bin/rotorlab lib/librotorlab_kernel.so include/rotorlab/plugin.hpp lib/cmake/rotorlab/rotorlabConfig.cmake \
         lib/rotorlab/plugins/libwake_uniform_inflow.so share/rotorlab/data/airfoils/naca0012.csv \
         share/rotorlab/configs/validation/caradonna_tung_hover.yaml share/rotorlab/templates/wake_plugin/register.cpp; do
  [ -e "$work/prefix/$f" ] || { echo "not installed: $f" >&2; exit 1; }
done
cmake -S "$src/templates/wake_plugin" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/plugin" -j2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
export ROTORLAB_PLUGIN_PATH="$work/plugin"
"$work/prefix/bin/rotorlab" plugins | grep -q "constant_inflow" || { echo "plugin not listed" >&2; exit 1; }
"$work/prefix/bin/rotorlab" run "$work/prefix/share/rotorlab/configs/validation/caradonna_tung_hover.yaml" \
  -o "$work/out" --quiet --set 'wake={type: constant_inflow, velocity: [0, 0, -10]}' \
  --set blade.lift_model=linear --set blade.tip_loss=none --set blade.cd0=0 --set blade.stations=200 \
  --set rotors.rotor.root_cutout=0 --set time.revolutions=2
/usr/bin/python3 - "$work/out/summary.json" <<'PY'
import json, math, sys
s = json.load(open(sys.argv[1]))
assert s["status"] == "ok", s["status"]
p = s["plugins"]["wake"]
assert (p["type"], p["plugin"], p["version"]) == ("constant_inflow", "wake_constant", "1.0.0"), p
ct = s["components"]["rotor"]["CT"]
theta, a, sigma = math.radians(8.0), 2 * math.pi, 2 * 0.1905 / (math.pi * 1.143)
lam = 10.0 / (1250 * 2 * math.pi / 60 * 1.143)
n = 20000
integral = sum((x * x + lam * lam) * (theta - math.atan2(lam, x)) * math.cos(math.atan2(lam, x))
               for x in ((i + 0.5) / n for i in range(n))) / n
closed = sigma * a / 2 * integral
print(f"C_T {ct:.6g}, strip-theory integral {closed:.6g}, ratio {ct / closed:.6f}")
assert abs(ct / closed - 1) < 1e-3, (ct, closed)
PY

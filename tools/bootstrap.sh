#!/usr/bin/env bash
# rotorlab set-up on a fresh Debian 12 machine: install what is missing, configure, build (Release).
#   bash tools/bootstrap.sh run    ... then run the main job (the ABC study at quick resolution,
#                                      or Caradonna-Tung while the study is not available)
#   bash tools/bootstrap.sh test   ... then run the whole test suite with ctest, then the
#                                      sanitizer and fuzzing jobs (tools/sanitize.sh)
# As root the missing Debian packages are installed with apt-get; otherwise the exact apt-get
# line is printed and the script stops (exit 1).
set -euo pipefail
mode=${1:-run}
case "$mode" in run|test|build) ;; *) echo "usage: bash tools/bootstrap.sh run|test|build" >&2; exit 2;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ROTORLAB_BUILD_DIR:-$root/build}

# libopenmpi-dev, openmpi-bin: sweeps and studies under mpirun (librotorlab_mpi.so and its tests)
packages=(cmake g++ make libeigen3-dev libyaml-cpp-dev libboost-dev libboost-filesystem-dev nlohmann-json3-dev libcli11-dev libssl-dev
          libgtest-dev libbenchmark-dev python3-matplotlib python3-numpy libopenmpi-dev openmpi-bin)
# test mode also builds the libFuzzer targets with clang (tools/sanitize.sh) and reads the VTK
# output with VTK's own Python readers (python3-vtk9, tests/integration/vtk_output_test.py)
if [ "$mode" = test ]; then packages+=(clang-14 libclang-rt-14-dev libomp-14-dev python3-vtk9); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "[bootstrap] installing: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "[bootstrap] missing Debian packages; run as root:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
fi

jobs=$(nproc 2>/dev/null || echo 2)
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"$jobs"

case "$mode" in
  build) ;;
  run)
    cd "$root"
    if "$build/bin/rotorlab" --help | grep -q "^  study" && [ -f configs/abc/study_vtm.yaml ]; then
      "$build/bin/rotorlab" study configs/abc/study_vtm.yaml -o out/abc_vtm_study --quick --force
      echo "[bootstrap] report: out/abc_vtm_study/report.md"
    else
      "$build/bin/rotorlab" run configs/validation/caradonna_tung_hover.yaml -o out/caradonna_tung --force
      echo "[bootstrap] summary: out/caradonna_tung/summary.json"
    fi
    ;;
  test)
    cd "$build"
    ctest --output-on-failure -j"$jobs" --timeout 900
    bash "$root/tools/sanitize.sh" all 60
    ;;
esac

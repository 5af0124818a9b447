// sweep.hpp (private) — `rotorlab sweep SWEEP.yaml -o DIR [-j N]`: one case run at many points of
// one or more swept parameters (docs/sweeps.md).
//
// The sweep file names a base case, the swept dotted paths with their values (a list, or
// {from, to, count} for evenly spaced values), how they combine (`factorial`: every combination,
// the last path varying fastest; `zip`: the i-th value of each), fixed overrides (`set`) and an
// optional plot. Each point is a `rotorlab run CASE -o DIR/points/NNNN --force --set ...` child
// process; N of them run at once, each with OMP_NUM_THREADS = max(1, threads / N). A point that
// fails is recorded in the table with its exit code and status, and the others go on.
// DIR/sweep.csv has one row per point: point, exit_code, status, the swept values, then every
// number of its summary.json flattened to dotted names (components.rotor.CT, trim.residual, ...).
#pragma once
#include <rotorlab/export.hpp>

#include <string>
#include <vector>

namespace rotorlab {

/// One sweep, read from its YAML file.
struct ROTORLAB_API Sweep {
  std::string file, name, case_file;        ///< case_file: absolute
  std::vector<std::string> keys;            ///< swept dotted paths, in file order
  std::vector<std::vector<std::string>> values;  ///< per key: YAML scalars
  bool zip = false;                         ///< false: factorial
  std::vector<std::string> sets;            ///< fixed path=value overrides
  std::string plot_x;                       ///< "" for no plot
  std::vector<std::string> plot_y;
  /// Points as path=value lists, in table order.
  std::vector<std::vector<std::string>> points() const;
};

/// Reads and checks a sweep file; throws ConfigError with file:line diagnostics.
ROTORLAB_API Sweep read_sweep(const std::string& file);

/// The command; returns the exit code (0 every point ran, 1 a point failed, 2 bad input).
ROTORLAB_API int sweep_main(const std::vector<std::string>& args);

}  // namespace rotorlab

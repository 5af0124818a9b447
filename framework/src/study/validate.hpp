// validate.hpp (private) — `rotorlab validate [SUITE.yaml] -o DIR`: validation apart from
// verification. Every case of a suite file (default configs/validation/suite.yaml) runs at its
// documented resolution as a child `rotorlab run` (through the pool of point_pool.hpp, as the
// variants of a study), and tools/validation_report.py compares each with its measurement and
// writes DIR/validation.md, DIR/validation_results.json and DIR/figures/*.png; with --docs FILE it
// also replaces the generated part of FILE (docs/validation.md, between its markers) and writes the
// figures beside it; with --baseline FILE it compares every predicted number with a committed
// baseline (1e-6 relative) and fails (exit 1) on a difference, and --write-baseline FILE writes one.
// A suite file:
//
//   title: "..."
//   cases:
//     - name: ct08_blade_element_uniform          # a folder name, unique
//       label: "Caradonna–Tung hover, θ = 8°"
//       model: "blade_element + uniform_inflow"   # shown in the report
//       case: caradonna_tung_hover.yaml           # relative to the suite file
//       set: ["rotors.rotor.collective_deg=5"]    # optional, and unset: [...]
//       quick_set: ["time.revolutions=4"]         # optional: this case's overrides under --quick
//       convergence: "..."                        # the grid and time-step evidence (text)
//       notes: "..."                              # optional
//       compare:                                  # one or more
//         - quantity: rotor.CT                    # COMPONENT.KEY of summary.json, or
//           # profile: rotor.cl                   # ROTOR.COLUMN of the blade map, azimuth mean vs r/R
//           data: ../../data/validation/caradonna_tung_1981_CT.csv   # or measured: 0.00459
//           select: {theta_c_deg: 8, rpm: 1250}   # the data row(s); a profile gives x: its r/R column
//           column: CT
//           band: 0.10                            # relative tolerance of this comparison
//           source: "Caradonna & Tung 1981, NASA TM-81232, figs. 3-5"
//   quick: {set: [...]}                           # extra overrides with --quick
//
// Whether a case is a prediction or a fit comes from its runs' summary.json `fitted` block (the
// case's `fitted:` entries), never from the suite. Exit 0 when every case ran and the report was
// written (a comparison outside its band is reported, not an error), 1 when a run or the report
// failed, 2 for bad input (file:line, the key, the valid choices).
#pragma once
#include <string>
#include <vector>

namespace rotorlab {

/// Entry point of `rotorlab validate ...` (args after the word `validate`); returns the exit code.
int validate_main(const std::vector<std::string>& args);

/// configs/validation/suite.yaml of the source tree, or of the installed share/rotorlab/configs.
std::string default_suite();

}  // namespace rotorlab

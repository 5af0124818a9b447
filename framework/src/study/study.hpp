// study.hpp (private) — `rotorlab study STUDY.yaml -o DIR`: the reductionist comparison in one
// command (reference study §1.4, chapter 4, appendix A).
//
// A study file lists variants, each a case file plus `--set`-style overrides (the three ABC
// configurations, or one configuration under two wake models). Every variant is a child process
// `rotorlab run CASE -o DIR/<name> --force [--set ...] [--quick]` with its messages in
// DIR/<name>.log, run by the pool of point_pool.hpp: one at a time with all the threads (the
// default), N at once with -j N, or over the ranks of an MPI job (mpirun; DIR shared by the
// ranks, since the report reads every variant's folder). Then DIR/study.json (the manifest:
// variants, their run folders and exit status, difference pairs, report options) is written and
// the report script
// tools/study_report.py is run with Debian's /usr/bin/python3 (matplotlib) to write
// DIR/report.md and DIR/figures/*.png (docs/abc_configuration.md). The study file:
//
//   name: abc_reductionist              # optional
//   title: "..."                         # optional, report heading
//   variants:                            # required, non-empty, unique names
//     - {name: isolated_rotor, label: "Isolated main rotor", case: isolated_rotor.yaml,
//        unset: [wake], set: ["wake.type=prescribed_wake"]}   # unset: --unset paths, before set
//   differences: [[rotor_propulsor, full]]     # optional: maps of b − a
//   report: {main_rotor: [upper, lower], propulsor: prop, body: fuselage,
//            propulsor_revolutions: 17, main_revolutions: 4}   # optional
//   quick: {set: ["time.revolutions=20"]}      # optional: extra overrides with --quick / CI=true
//
// Options: -j N, --threads N (as for a sweep), --quick, --quiet, --only NAME (run one variant,
// keep the others' folders), --report-only (rerun only the report on existing run folders). Exit
// code: 0 when every variant ran and the report was written, 1 when a variant or the report
// failed, 2 for bad input.
#pragma once
#include <string>
#include <vector>

namespace rotorlab {

/// Entry point of `rotorlab study ...` (args after the word `study`); returns the exit code.
int study_main(const std::vector<std::string>& args);

/// Where the report scripts are: $ROTORLAB_TOOLS_DIR, else the source tree's tools/ the build came
/// from, else an installed <prefix>/share/rotorlab/tools beside the executable.
std::string tools_dir();

/// `s` quoted for /bin/sh (single quotes).
std::string shell_quote(const std::string& s);

/// Debian's /usr/bin/python3 (matplotlib, numpy) when present, else `python3` from PATH.
std::string python3_command();

/// A study or sweep owns its output directory: when `out` is a non-empty directory, prints
/// "output directory 'OUT' is not empty; ... an earlier WHAT's outputs there" and returns true.
bool refuse_non_empty_output(const std::string& out, const std::string& what);

}  // namespace rotorlab

// output_writer.hpp (private) — the output contract (docs/output.md): atomic files, loads.csv
// flushed per row, summary.json written last with "status".
#pragma once
#include "config/case_config.hpp"
#include "sim/simulation.hpp"

#include <rotorlab/output_file.hpp>

#include <fstream>
#include <string>

namespace rotorlab {


/// How a run was started, recorded in summary.json under "run".
struct RunProvenance {
  bool quick = false;       ///< the case's quick: block was applied (--quick)
  std::string command;      ///< the command line
  std::string case_sha256;  ///< SHA-256 of DIR/config.yaml as written (`sha256sum` reproduces it)
};

/// SHA-256 of `text` as 64 lower-case hexadecimal digits (OpenSSL's EVP digest; FIPS 180-4).
ROTORLAB_API std::string sha256_hex(const std::string& text);

/// summary.json: format_version, status ("ok", "untrimmed", "implausible" or "failed") with
/// status_reasons when not ok, case, versions (with the source
/// revision the kernel was configured from), how it was run, mean coefficients per component and
/// for the vehicle, controls, trim status, wake diagnostics, wall time.
ROTORLAB_API void write_summary(const std::string& dir, const CaseConfig& cfg, const PluginHost& host,
                                const RunResult& result, const std::string& status,
                                const std::string& error, const RunProvenance& run = {});

}  // namespace rotorlab

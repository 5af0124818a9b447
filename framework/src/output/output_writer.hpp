// output_writer.hpp (private) — the output contract (docs/output.md): atomic files, loads.csv
// flushed per row, summary.json written last with "status".
#pragma once
#include "config/case_config.hpp"
#include "sim/simulation.hpp"

#include <fstream>
#include <string>

namespace rotorlab {

/// Writes `content` to `path` atomically (temporary file in the same directory, then rename; a
/// link at `path` is replaced, not written through). Throws Error naming the file and the
/// system's reason (errno) when a write, the close or the rename fails; the temporary is removed.
ROTORLAB_API void write_file_atomic(const std::string& path, const std::string& content);

/// summary.json: format_version, status ("ok" or "failed"), case, versions, mean coefficients
/// per component and for the vehicle, controls, trim status, wall time.
ROTORLAB_API void write_summary(const std::string& dir, const CaseConfig& cfg, const PluginHost& host,
                                const RunResult& result, const std::string& status,
                                const std::string& error);

}  // namespace rotorlab

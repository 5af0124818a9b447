// text_file.hpp (private) — reads an input file whole, refusing what is not a regular file or is
// larger than a limit (docs/configuration.md §Limits): a FIFO or /dev/zero named as an input would
// otherwise block or grow without end.
#pragma once
#include <rotorlab/export.hpp>

#include <cstddef>
#include <string>

namespace rotorlab {

/// Largest case file (YAML) read, in bytes.
inline constexpr std::size_t kMaxYamlBytes = std::size_t(4) << 20;
/// Largest airfoil table (CSV or C81) read, in bytes.
inline constexpr std::size_t kMaxAirfoilBytes = std::size_t(16) << 20;

/// The contents of the regular file `path` of at most `max_bytes`. Throws ConfigError located at
/// the file, "cannot read <what> '<path>': <reason>" (the system's reason, "not a regular file" or
/// "larger than the limit of N bytes").
ROTORLAB_API std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& what);

/// A folder of shipped files (tools, presets): $`env_var` when set, else `build_tree` when it is a
/// folder (the source tree the build came from; may be null), else `installed` below the
/// installation prefix of the running executable (<prefix>/share/rotorlab/...).
ROTORLAB_API std::string shipped_dir(const char* env_var, const char* build_tree, const std::string& installed);

}  // namespace rotorlab

// rotorlab/error.hpp — how rotorlab reports user mistakes and run-time failures.
//
// Two kinds of failure, kept apart as in preCICE (PRECICE_CHECK vs PRECICE_ASSERT):
//  * ConfigError — a user mistake in an input (YAML, airfoil table, mesh, command line). It carries
//    every Diagnostic found, each with file:line:col, the offending key path and a hint; the command
//    prints them GCC-style and exits with code 2.
//  * Error — a run-time failure (divergence, NaN, a plugin that threw), with context.
// Both destructors are defined in the kernel library, so the vtable, typeinfo and destructor of an
// exception thrown by a plugin are kernel code, not code of the library that threw it.
// ROTORLAB_ASSERT is for programmer invariants only and is compiled out in release builds.
#pragma once
#include <rotorlab/export.hpp>

#include <cassert>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorlab {

/// Where a value came from: file and 1-based line and column (0 when unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:col" (or "file" when line is unknown).
  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

/// One user-facing message: `file:line:col: error: path: message` and an optional hint line.
struct Diagnostic {
  SourceLocation loc;
  std::string path;     ///< dotted key path, e.g. "rotors.upper.radius" (may be empty)
  std::string message;  ///< what is wrong
  std::string hint;     ///< how to fix it ("did you mean ...", the valid choices); may be empty
  std::string format() const {
    std::string s = loc.str();
    if (!s.empty()) s += ": ";
    s += "error: ";
    if (!path.empty()) s += path + ": ";
    s += message;
    if (!hint.empty()) s += "\n  hint: " + hint;
    return s;
  }
};

/// A user input error holding every diagnostic found (collect all, report together).
class ROTORLAB_VISIBLE ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> d)
      : std::runtime_error(join(d)), diagnostics_(std::move(d)) {}
  explicit ConfigError(Diagnostic d) : ConfigError(std::vector<Diagnostic>{std::move(d)}) {}
  ~ConfigError() override;  // defined in the kernel library (the key function)
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  static std::string join(const std::vector<Diagnostic>& d) {
    std::string s;
    for (const auto& x : d) s += (s.empty() ? "" : "\n") + x.format();
    return s;
  }
  std::vector<Diagnostic> diagnostics_;
};

/// A run-time failure with context (component, step); printed as "error: <what>".
class ROTORLAB_VISIBLE Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  ~Error() override;  // defined in the kernel library (the key function)
};

}  // namespace rotorlab

#ifdef NDEBUG
#define ROTORLAB_ASSERT(cond, msg) ((void)0)
#else
#define ROTORLAB_ASSERT(cond, msg) assert((cond) && (msg))
#endif

// cli.hpp (private) — the `rotorlab` command: run, check, plugins, describe, bench.
#pragma once
#include <rotorlab/export.hpp>

#include <string>
#include <vector>

namespace rotorlab {

class PluginHost;
class Services;
struct ConfigNode;
struct CaseConfig;

/// A case named on the command line with its overrides.
struct CaseArgs {
  std::string file, out;
  std::vector<std::string> sets;  ///< --set path=value, in order
  bool quick = false, quiet = false;
};

/// The composed document of a case: its `extends` chain and `remove` lists, then its `quick:`
/// overrides when quick, then --set. Throws ConfigError. Loads no library and validates nothing.
ROTORLAB_API ConfigNode compose_case(const CaseArgs& a);

/// Loads a case (extends, `quick:` overrides when quick or CI=true, then --set), loads the
/// libraries of its `plugins:` list and validates it. Throws ConfigError with every diagnostic.
ROTORLAB_API CaseConfig prepare_case(const CaseArgs& a, PluginHost& host, const Services& services);

/// Entry point of the command; returns the process exit code
/// (0 success, 1 run-time failure, 2 bad input or usage).
ROTORLAB_API int cli_main(const std::vector<std::string>& args);

}  // namespace rotorlab

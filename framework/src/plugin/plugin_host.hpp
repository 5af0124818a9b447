// plugin_host.hpp (private) — loads plugin libraries (Boost.DLL) and owns the type registry.
//
// Search order: <prefix>/lib/rotorlab/plugins (prefix from the executable's location), then each
// directory of ROTORLAB_PLUGIN_PATH (':'-separated), then the case's `plugins:` list. Never
// LD_LIBRARY_PATH or the current directory. A library is opened with RTLD_NOW | RTLD_LOCAL; no
// `rotorlab_abi_version` symbol means "not a rotorlab plugin"; the ABI integer is checked, then
// the build fingerprint, and only then is the registration function called.
//
// Lifetime: the host is created first and destroyed last. Its libraries are declared before the
// registry so that they are unloaded after every factory and schema that points into them; all
// plugin objects (owned by Simulation) must be destroyed before the host, and so must every
// exception a plugin threw (cli_main owns the host outside its try block).
#pragma once
#include <rotorlab/export.hpp>
#include <rotorlab/plugin.hpp>

#include <memory>
#include <string>
#include <vector>

namespace boost::dll { class shared_library; }

namespace rotorlab {

class ROTORLAB_API PluginHost final : public Registrar {
 public:
  PluginHost();
  ~PluginHost() override;
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  /// Loads every library in the default search path. Refused libraries are recorded in
  /// warnings() (and do not stop the others).
  void load_default_paths();
  /// Loads one library; throws Error naming the file (and both ABIs/fingerprints on mismatch).
  void load_library(const std::string& file);
  /// Registers types directly (unit tests, static builds): `fn` is a plugin's register function.
  void register_builtin(void (*fn)(Registrar&), const std::string& plugin, const std::string& version);

  void add_entry(TypeEntry entry) override;
  const TypeEntry* find(const std::string& kind, const std::string& type) const;
  std::vector<std::string> types(const std::string& kind) const;
  const std::vector<TypeEntry>& entries() const { return entries_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::vector<std::string>& search_dirs() const { return dirs_; }

  /// Creates an object of registered type `e`, converting plugin exceptions into rotorlab errors.
  template <class I>
  std::unique_ptr<I> create(const TypeEntry& e, const Params& p, const Services& s) const {
    auto f = reinterpret_cast<Factory<I>>(e.factory);
    try {
      return f(p, s);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& ex) {
      throw Error(e.kind + " '" + e.type + "' (plugin " + e.plugin + "): " + ex.what());
    }
  }

 private:
  std::vector<std::shared_ptr<boost::dll::shared_library>> libs_;  // destroyed last
  std::vector<TypeEntry> entries_;
  std::vector<std::string> warnings_;
  std::vector<std::string> dirs_;
  std::vector<std::string> loaded_files_;
  std::string cur_library_, cur_plugin_, cur_version_;
};

/// Kind names in CLI order: wake, blade, body, trim.
ROTORLAB_API const std::vector<std::string>& plugin_kinds();

}  // namespace rotorlab

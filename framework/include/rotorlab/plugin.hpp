// rotorlab/plugin.hpp — how a plugin library registers its types with the kernel.
//
// Each plugin library has exactly one registration function, written with ROTORLAB_PLUGIN in its
// register.cpp (the only plugin file that knows the plugin system):
//
//   #include <rotorlab/plugin.hpp>
//   #include "uniform_inflow.hpp"
//   ROTORLAB_PLUGIN("wake_uniform_inflow", "1.0.0", registrar) {
//     registrar.add<rotorlab::WakeModel, UniformInflow>("uniform_inflow");
//   }
//
// The macro writes the plugin note (version.hpp: ABI version and build fingerprint in the ELF
// section .rotorlab_plugin) and exports three Boost.DLL aliases: rotorlab_abi_version (int()),
// rotorlab_build_fingerprint (const char*()) and rotorlab_register_v1 (void(Registrar&)), plus
// rotorlab_plugin_info (const char*()) with the plugin's name and version. The kernel reads the
// note from the file before loading it (no code of a stale or foreign-built library runs), checks
// the exported ABI integer and fingerprint again after loading, and only then calls the
// registration function: no C++ type crosses the boundary before the handshake (gz-plugin's habit). Registration is explicit, never
// a static initializer, so it is deterministic and callable from unit tests
// (`rotorlab_plugin_register(registrar)` is also declared for in-tree tests).
//
// Each registered Impl provides `static ParamSchema schema();` and a constructor
// `Impl(const Params&, const Services&)` that leaves it fully built.
#pragma once
#include <rotorlab/body.hpp>
#include <rotorlab/lifting_surface.hpp>
#include <rotorlab/params.hpp>
#include <rotorlab/services.hpp>
#include <rotorlab/trim_law.hpp>
#include <rotorlab/version.hpp>
#include <rotorlab/wake_model.hpp>

#include <boost/dll/alias.hpp>
#include <memory>
#include <string>
#include <type_traits>

namespace rotorlab {

/// Interface kinds and their YAML/CLI names.
template <class I> struct KindName;
template <> struct KindName<WakeModel> { static constexpr const char* value = "wake"; };
template <> struct KindName<LiftingSurface> { static constexpr const char* value = "blade"; };
template <> struct KindName<Body> { static constexpr const char* value = "body"; };
template <> struct KindName<TrimLaw> { static constexpr const char* value = "trim"; };

template <class I> using Factory = std::unique_ptr<I> (*)(const Params&, const Services&);
using AnyFactory = void (*)();  ///< a Factory<I> cast for storage; cast back by kind

/// One registered type.
struct TypeEntry {
  std::string kind;       ///< "wake", "blade", "body", "trim"
  std::string type;       ///< snake_case YAML name, e.g. "uniform_inflow"
  ParamSchema schema;
  AnyFactory factory = nullptr;
  std::string library;    ///< file the type came from ("" for built-in/test registration)
  std::string plugin;     ///< plugin name given to ROTORLAB_PLUGIN
  std::string version;    ///< plugin version
};

class ROTORLAB_VISIBLE Registrar {
 public:
  virtual ~Registrar() = default;
  /// Registers Impl (derived from Interface I) under the YAML type name `type`.
  template <class I, class Impl>
  void add(const std::string& type) {
    static_assert(std::is_base_of_v<I, Impl>, "Impl must derive from the interface");
    static_assert(std::is_constructible_v<Impl, const Params&, const Services&>,
                  "Impl needs a constructor Impl(const Params&, const Services&)");
    Factory<I> f = [](const Params& p, const Services& s) -> std::unique_ptr<I> {
      return std::make_unique<Impl>(p, s);
    };
    TypeEntry e;
    e.kind = KindName<I>::value;
    e.type = type;
    e.schema = Impl::schema();
    e.factory = reinterpret_cast<AnyFactory>(f);
    add_entry(std::move(e));
  }
  virtual void add_entry(TypeEntry entry) = 0;
};

}  // namespace rotorlab

#ifndef ROTORLAB_PLUGIN_ABI_FOR_BUILD
/// Test fixtures may define this to build a deliberately stale plugin; never set it otherwise.
#define ROTORLAB_PLUGIN_ABI_FOR_BUILD ::rotorlab::kPluginAbiVersion
#endif

#define ROTORLAB_PLUGIN(NAME, VERSION, REG)                                              \
  namespace rotorlab_plugin_entry {                                                      \
  __attribute__((used, section(ROTORLAB_PLUGIN_NOTE_SECTION))) const ::rotorlab::PluginNote \
      plugin_note = {"rotorlab plugin", ROTORLAB_PLUGIN_ABI_FOR_BUILD, ROTORLAB_BUILD_FINGERPRINT}; \
  int abi_version() { return ROTORLAB_PLUGIN_ABI_FOR_BUILD; }                            \
  const char* build_fingerprint() { return ROTORLAB_BUILD_FINGERPRINT; }                 \
  const char* plugin_info() { return NAME "\n" VERSION; }                                \
  void register_types(::rotorlab::Registrar& REG);                                       \
  }                                                                                      \
  BOOST_DLL_ALIAS(rotorlab_plugin_entry::abi_version, rotorlab_abi_version)              \
  BOOST_DLL_ALIAS(rotorlab_plugin_entry::build_fingerprint, rotorlab_build_fingerprint)  \
  BOOST_DLL_ALIAS(rotorlab_plugin_entry::plugin_info, rotorlab_plugin_info)              \
  BOOST_DLL_ALIAS(rotorlab_plugin_entry::register_types, rotorlab_register_v1)           \
  void rotorlab_plugin_entry::register_types(::rotorlab::Registrar& REG)

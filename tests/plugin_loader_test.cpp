// The plugin loader: real libraries load and register their types; a stale-ABI library is refused
// with a message naming the file and both ABI versions.
#include "config/validate.hpp"
#include "config/yaml_loader.hpp"
#include "plugin/plugin_host.hpp"

#include <rotorlab/body.hpp>

#include <gtest/gtest.h>

#include <exception>
#include <string>

using namespace rotorlab;

namespace {
const std::string kPlugins = std::string(ROTORLAB_BINARY_DIR) + "/lib/rotorlab/plugins/";
}

TEST(PluginLoader, LoadsARealPluginAndRegistersItsTypes) {
  PluginHost host;
  host.load_library(kPlugins + "libwake_uniform_inflow.so");
  const TypeEntry* e = host.find("wake", "uniform_inflow");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->plugin, "wake_uniform_inflow");
  EXPECT_EQ(e->version, "1.0.0");
  EXPECT_EQ(e->library, kPlugins + "libwake_uniform_inflow.so");
  EXPECT_NE(e->schema.find("relaxation"), nullptr);
  EXPECT_EQ(host.types("wake"), std::vector<std::string>{"uniform_inflow"});
}

TEST(PluginLoader, DefaultSearchPathFindsTheFirstPlugins) {
  PluginHost host;
  host.load_default_paths();
  for (const auto& [k, t] : std::vector<std::pair<std::string, std::string>>{
           {"wake", "uniform_inflow"}, {"blade", "blade_element"}, {"trim", "fixed_controls"}, {"trim", "thrust"}})
    EXPECT_NE(host.find(k, t), nullptr) << k << " " << t;
  EXPECT_TRUE(host.warnings().empty());
}

TEST(PluginLoader, RefusesAStaleAbiPluginNamingFileAndVersions) {
  PluginHost host;
  const std::string f = std::string(ROTORLAB_BINARY_DIR) + "/tests/fixtures/libstale_abi_plugin.so";
  try {
    host.load_library(f);
    FAIL() << "stale plugin was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "plugin '" + f + "' was built for plugin ABI 999 but this rotorlab has plugin ABI " +
                                         std::to_string(kPluginAbiVersion) + "; rebuild the plugin against this rotorlab");
  }
  EXPECT_TRUE(host.entries().empty());
}

TEST(PluginLoader, RejectsALibraryThatIsNotAPlugin) {
  PluginHost host;
  const std::string f = std::string(ROTORLAB_BINARY_DIR) + "/lib/librotorlab_kernel.so";
  try {
    host.load_library(f);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "'" + f + "' is not a rotorlab plugin (no rotorlab_abi_version symbol)");
  }
}

namespace {
struct NullServices final : Services {
  void log(LogLevel, const std::string&) const override {}
  std::string output_dir() const override { return ""; }
  std::shared_ptr<const AirfoilTable> airfoil(const std::string&) const override { return nullptr; }
};
}  // namespace

// Issue 19: a ConfigError thrown by plugin code (a malformed mesh) is destroyed after its library
// is unloaded; its destructor and vtable are kernel code, so this must not crash.
TEST(PluginLoader, AnExceptionFromAPluginOutlivesItsLibrary) {
  std::exception_ptr thrown;
  {
    PluginHost host;
    host.load_library(kPlugins + "libbody_vortex_panels.so");
    const TypeEntry* e = host.find("body", "vortex_panels");
    ASSERT_NE(e, nullptr);
    std::vector<Diagnostic> d;
    const Params p = validate_block(parse_yaml("geometry: mesh\nmesh_file: tests/fixtures/cli/malformed.stl\n",
                                               "<test>"), e->schema, "bodies.body", d);
    ASSERT_TRUE(d.empty());
    NullServices services;
    try {
      host.create<Body>(*e, p, services);
    } catch (...) {
      thrown = std::current_exception();
    }
  }  // the host unloads the plugin here
  ASSERT_TRUE(thrown);
  try {
    std::rethrow_exception(thrown);
  } catch (const ConfigError& err) {
    ASSERT_EQ(err.diagnostics().size(), 1u);
    EXPECT_EQ(err.diagnostics()[0].format(),
              "tests/fixtures/cli/malformed.stl:5:1: error: 'vertex' needs three finite numbers");
  }
  thrown = nullptr;  // destroys the exception object
}

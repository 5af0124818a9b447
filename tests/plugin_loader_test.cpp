// The plugin loader: real libraries load and register their types; a stale-ABI library is refused
// with a message naming the file and both ABI versions.
#include "config/validate.hpp"
#include "config/yaml_loader.hpp"
#include "plugin/plugin_host.hpp"

#include <rotorlab/body.hpp>

#include <gtest/gtest.h>

#include <elf.h>
#include <sys/stat.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

namespace {
// The message load_library throws for `f`, or "loaded".
std::string load_error(PluginHost& host, const std::string& f) {
  try {
    host.load_library(f);
  } catch (const Error& e) {
    return e.what();
  }
  return "loaded";
}

const std::string kFixtures = std::string(ROTORLAB_BINARY_DIR) + "/tests/fixtures/";

// A scratch directory of its own under the system's temporary directory.
std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("rotorlab_loader_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}
}  // namespace

// Refused from the plugin note in the file: the fixture's static constructor never runs (it had,
// when the library was opened before the check).
TEST(PluginLoader, RefusesAStaleAbiPluginBeforeAnyOfItsCodeRuns) {
  unsetenv("ROTORLAB_FIXTURE_CODE_RAN");
  PluginHost host;
  const std::string f = kFixtures + "libstale_abi_plugin.so";
  EXPECT_EQ(load_error(host, f), "plugin '" + f + "' was built for plugin ABI 999 but this rotorlab has plugin ABI " +
                                     std::to_string(kPluginAbiVersion) + "; rebuild the plugin against this rotorlab");
  EXPECT_TRUE(host.entries().empty());
  EXPECT_EQ(std::getenv("ROTORLAB_FIXTURE_CODE_RAN"), nullptr);
}

// A fingerprint mismatch names the field that differs and, for the alignment, the compiler flag.
TEST(PluginLoader, AFingerprintMismatchNamesTheDifferingField) {
  unsetenv("ROTORLAB_FIXTURE_CODE_RAN");
  PluginHost host;
  const std::string f = kFixtures + "libmisaligned_plugin.so";
  const std::string fp = ROTORLAB_BUILD_FINGERPRINT;
  const std::string align = fp.substr(fp.rfind("; ") + 2);
  ASSERT_EQ(align.rfind("align ", 0), 0u) << fp;
  ASSERT_NE(align, "align 0");
  EXPECT_EQ(load_error(host, f),
            "plugin '" + f + "' has build fingerprint [" + fp.substr(0, fp.rfind("; ")) + "; align 0] but this rotorlab has [" +
                fp + "]; they differ in 'align 0' against '" + align +
                "' (Eigen's alignment follows the instruction set: compile the plugin with the kernel's -march; rotorlab "
                "builds with -march=native unless ROTORLAB_NATIVE=OFF); rebuild the plugin against this rotorlab");
  EXPECT_EQ(std::getenv("ROTORLAB_FIXTURE_CODE_RAN"), nullptr);
}

TEST(PluginLoader, RejectsALibraryThatIsNotAPlugin) {
  PluginHost host;
  const std::string f = std::string(ROTORLAB_BINARY_DIR) + "/lib/librotorlab_kernel.so";
  EXPECT_EQ(load_error(host, f), "'" + f + "' is not a rotorlab plugin (no .rotorlab_plugin section: a library built "
                                           "before plugin ABI 7 has none; rebuild it)");
}

// Files that are not loadable libraries are refused by reading them, never by mapping them: a
// truncated library (SIGBUS before), a FIFO named lib*.so (a hang before), a text file ("Bad file
// descriptor" before), a directory, a missing file.
TEST(PluginLoader, RefusesFilesThatAreNotLoadableLibraries) {
  namespace fs = std::filesystem;
  const fs::path d = scratch("files");
  PluginHost host;
  const fs::path cut = d / "libcut.so";
  fs::copy_file(kPlugins + "libwake_uniform_inflow.so", cut);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  const std::string e = load_error(host, cut.string());
  EXPECT_EQ(e.rfind("cannot load plugin library '" + cut.string() + "': truncated", 0), 0u) << e;
  const fs::path fifo = d / "libfifo.so";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(load_error(host, fifo.string()), "cannot load plugin library '" + fifo.string() + "': not a regular file");
  const fs::path text = d / "libtext.so";
  std::ofstream(text) << "not a library, but long enough to hold an ELF header of sixty-four bytes\n";
  EXPECT_EQ(load_error(host, text.string()), "cannot load plugin library '" + text.string() + "': not an ELF shared library");
  EXPECT_EQ(load_error(host, d.string()), "cannot load plugin library '" + d.string() + "': not a regular file");
  // a relocation that points outside the library (dlopen had written there: SIGSEGV)
  const fs::path reloc = d / "libreloc.so";
  fs::copy_file(kPlugins + "libwake_uniform_inflow.so", reloc);
  {
    std::fstream f(reloc, std::ios::in | std::ios::out | std::ios::binary);
    Elf64_Ehdr eh{};
    f.read(reinterpret_cast<char*>(&eh), sizeof eh);
    std::vector<Elf64_Shdr> sh(eh.e_shnum);
    f.seekg(static_cast<std::streamoff>(eh.e_shoff));
    f.read(reinterpret_cast<char*>(sh.data()), static_cast<std::streamsize>(sh.size() * sizeof(Elf64_Shdr)));
    bool patched = false;
    for (const auto& x : sh)
      if (x.sh_type == SHT_RELA && x.sh_size >= sizeof(Elf64_Rela) && !patched) {
        Elf64_Rela r{};
        f.seekg(static_cast<std::streamoff>(x.sh_offset));
        f.read(reinterpret_cast<char*>(&r), sizeof r);
        r.r_offset += std::uint64_t(1) << 40;
        f.seekp(static_cast<std::streamoff>(x.sh_offset));
        f.write(reinterpret_cast<const char*>(&r), sizeof r);
        patched = true;
      }
    ASSERT_TRUE(patched);
  }
  const std::string er = load_error(host, reloc.string());
  EXPECT_EQ(er.rfind("cannot load plugin library '" + reloc.string() + "': corrupt relocation: it would write at address ", 0), 0u)
      << er;
  EXPECT_EQ(load_error(host, (d / "libnone.so").string()),
            "cannot load plugin library '" + (d / "libnone.so").string() + "': No such file or directory");
  EXPECT_TRUE(host.entries().empty());
}

// ROTORLAB_PLUGIN_PATH: relative entries are ignored with a warning (never the current directory);
// a directory holding a FIFO and a truncated library loads the rest and warns for each.
TEST(PluginLoader, SearchPathIgnoresRelativeEntriesAndBadFiles) {
  namespace fs = std::filesystem;
  const fs::path d = scratch("path");
  ASSERT_EQ(mkfifo((d / "liba_fifo.so").c_str(), 0600), 0);
  fs::copy_file(kPlugins + "libwake_uniform_inflow.so", d / "libb_cut.so");
  fs::resize_file(d / "libb_cut.so", 4096);
  const char* old = std::getenv("ROTORLAB_PLUGIN_PATH");
  const std::string saved = old ? old : "";
  setenv("ROTORLAB_PLUGIN_PATH", ("plugins:" + d.string()).c_str(), 1);
  PluginHost host;
  host.load_default_paths();
  if (old) setenv("ROTORLAB_PLUGIN_PATH", saved.c_str(), 1); else unsetenv("ROTORLAB_PLUGIN_PATH");
  ASSERT_EQ(host.warnings().size(), 3u);
  EXPECT_EQ(host.warnings()[0],
            "ROTORLAB_PLUGIN_PATH entry 'plugins' ignored: entries must be absolute (the current directory is never searched)");
  EXPECT_EQ(host.warnings()[1], "cannot load plugin library '" + (d / "liba_fifo.so").string() + "': not a regular file");
  EXPECT_EQ(host.warnings()[2].rfind("cannot load plugin library '" + (d / "libb_cut.so").string() + "': truncated", 0), 0u)
      << host.warnings()[2];
  EXPECT_NE(host.find("wake", "uniform_inflow"), nullptr);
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

// case_fuzz — libFuzzer target for the case loader (framework/src/config): the input is a case
// file, composed as `rotorlab check --quick` composes it (extends, remove, quick:, --set) and
// validated by build_case against the schemas of the in-tree plugins, without running anything.
//  * The input is written to <scratch>/configs/fuzz/case.yaml, where <scratch>/configs/<dir> link
//    to the repository's configs/<dir> and <scratch>/data to data/: the seeds' `extends:
//    ../validation/...` and `airfoil: ../../data/...` resolve to the real files.
//  * Lines starting with "#set " (YAML comments) are passed as --set overrides, in order.
//  * The `plugins:` list is dropped before validation: loading a library runs its code by design
//    (docs/design.md), which is not what this target tests.
#include <rotorlab/testing/null_services.hpp>

#include "app/cli.hpp"
#include "config/case_config.hpp"
#include "config/config_node.hpp"
#include "fuzz_support.hpp"
#include "plugin/plugin_host.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using namespace rotorlab;

namespace {

PluginHost* g_host = nullptr;  // never destroyed: the plugin libraries stay loaded until exit
std::string g_case;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path scratch = fuzz::scratch_dir();
  const fs::path src = fs::path(ROTORLAB_SOURCE_DIR);
  fs::create_directories(scratch / "configs" / "fuzz");
  for (const auto& d : fs::directory_iterator(src / "configs"))
    if (d.is_directory()) fs::create_directory_symlink(d.path(), scratch / "configs" / d.path().filename());
  fs::create_directory_symlink(src / "data", scratch / "data");
  g_case = (scratch / "configs" / "fuzz" / "case.yaml").string();
  g_host = new PluginHost;
  g_host->load_default_paths();
  for (const auto& w : g_host->warnings()) std::fprintf(stderr, "case_fuzz: warning: %s\n", w.c_str());
  if (g_host->types("blade").empty() || g_host->types("wake").empty()) {
    std::fprintf(stderr, "case_fuzz: no plugin types found next to the executable\n");
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const test_support::NullServices services;
  fuzz::write_file(g_case, data, size);
  CaseArgs a;
  a.file = g_case;
  a.quick = true;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string l; std::getline(lines, l);)
    if (l.rfind("#set ", 0) == 0) a.sets.push_back(l.substr(5));
  fuzz::bad_input_is_normal([&] {
    ConfigNode root = compose_case(a);
    root.erase("plugins");
    volatile std::size_t rotors = build_case(root, a.file, *g_host, services).rotors.size();
    (void)rotors;
  });
  return 0;
}

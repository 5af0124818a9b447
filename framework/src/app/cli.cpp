#include "app/cli.hpp"

#include "app/describe.hpp"
#include "config/case_config.hpp"
#include "config/diagnostics.hpp"
#include "config/yaml_loader.hpp"
#include "output/output_writer.hpp"
#include "plugin/plugin_host.hpp"
#include "sim/simulation.hpp"
#include "output/json_writer.hpp"

#include <omp.h>
#include <unistd.h>

#if __has_include("velocity/bench_velocity.hpp")
#include "velocity/bench_velocity.hpp"
#define ROTORLAB_HAVE_BENCH_VELOCITY 1
#endif
#if __has_include("study/study.hpp")
#include "study/study.hpp"
#define ROTORLAB_HAVE_STUDY 1
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>

namespace fs = std::filesystem;

namespace rotorlab {
namespace {

const char* kUsage =
    "usage: rotorlab <command> [options]\n"
    "commands:\n"
    "  run CASE -o DIR [--set path=value]... [--quick] [--quiet]   run a case\n"
    "  check CASE [--set path=value]... [--quick]                   validate a case, run nothing\n"
    "  study STUDY -o DIR [--quick] [--quiet]                       run variants and write a report\n"
    "  plugins                                                      list plugin types\n"
    "  describe TYPE|case [--markdown|--json]                       parameters of a type\n"
    "  describe --all [--markdown]                                  every type (docs/plugins.md)\n"
    "  bench velocity --n N [--distribution uniform|wake] [--tolerance T] --json\n"
    "  bench case CASE [--repeat N] [--set path=value]... [--quick] [--json]   time whole runs\n"
    "  --version\n";

class KernelServices final : public Services {
 public:
  KernelServices(std::string out, bool quiet, bool quick) : out_(std::move(out)), quiet_(quiet), quick_(quick) {}
  void log(LogLevel level, const std::string& message) const override {
    if (quiet_ && level != LogLevel::Warning) return;
    if (level == LogLevel::Debug && !std::getenv("ROTORLAB_DEBUG")) return;
    std::fprintf(stderr, "[rotorlab] %s%s\n", level == LogLevel::Warning ? "warning: " : "", message.c_str());
  }
  std::string output_dir() const override { return out_; }
  std::shared_ptr<const AirfoilTable> airfoil(const std::string& path) const override {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = cache_.find(path);
    if (it != cache_.end()) return it->second;
    auto t = std::make_shared<const AirfoilTable>(AirfoilTable::read(path));
    cache_[path] = t;
    return t;
  }
  bool quick() const override { return quick_; }

 private:
  std::string out_;
  bool quiet_, quick_;
  mutable std::mutex mu_;
  mutable std::map<std::string, std::shared_ptr<const AirfoilTable>> cache_;
};

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "rotorlab: error: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

void print_config_error(const ConfigError& e) {
  for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.format().c_str());
  std::fprintf(stderr, "rotorlab: %zu error%s; nothing was run\n", e.diagnostics().size(),
               e.diagnostics().size() == 1 ? "" : "s");
}

// Parses run/check options. Returns "" or an error message.
std::string parse_case_args(const std::vector<std::string>& a, std::size_t i, CaseArgs& c, bool need_out) {
  for (; i < a.size(); ++i) {
    const std::string& s = a[i];
    if (s == "-o" || s == "--output") {
      if (++i >= a.size()) return "-o needs a directory";
      c.out = a[i];
    } else if (s == "--set") {
      if (++i >= a.size()) return "--set needs path=value";
      c.sets.push_back(a[i]);
    } else if (s.rfind("--set=", 0) == 0) {
      c.sets.push_back(s.substr(6));
    } else if (s == "--quick") {
      c.quick = true;
    } else if (s == "--quiet") {
      c.quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      return "unknown option '" + s + "'" + std::string("; valid options: -o, --set, --quick, --quiet");
    } else if (c.file.empty()) {
      c.file = s;
    } else {
      return "unexpected argument '" + s + "'";
    }
  }
  if (c.file.empty()) return "missing CASE file";
  if (need_out && c.out.empty()) return "missing -o DIR";
  return "";
}

}  // namespace

ConfigNode compose_case(const CaseArgs& a) {
  ConfigNode root = load_case(a.file);
  if (a.quick) {
    if (const ConfigNode* q = root.find("quick"); q && q->is_map()) {
      std::vector<std::string> sets;
      for (const auto& e : q->map) sets.push_back(e.key + "=" + e.value.to_yaml());
      apply_overrides(root, sets);
    }
  }
  apply_overrides(root, a.sets);
  return root;
}

/// Loads a case (extends, quick overrides, --set), loads its plugins and validates it.
CaseConfig prepare_case(const CaseArgs& a, PluginHost& host, const Services& services) {
  ConfigNode root = compose_case(a);
  if (const ConfigNode* pl = root.find("plugins"); pl && pl->is_seq()) {
    std::vector<Diagnostic> d;
    for (const auto& p : pl->seq) {
      fs::path f(p.scalar);
      if (f.is_relative()) f = fs::path(p.loc.file).parent_path() / f;
      try {
        host.load_library(f.string());
      } catch (const std::exception& e) {
        d.push_back(Diagnostic{p.loc, "plugins", e.what(), ""});
      }
    }
    if (!d.empty()) throw ConfigError(d);
  }
  return build_case(root, a.file, host, services);
}

namespace {

int cmd_run(const std::vector<std::string>& args, bool check_only, PluginHost& host) {
  CaseArgs a;
  const std::string err = parse_case_args(args, 1, a, !check_only);
  if (!err.empty()) return usage_error(err);
  host.load_default_paths();
  for (const auto& w : host.warnings()) std::fprintf(stderr, "[rotorlab] warning: %s\n", w.c_str());
  KernelServices services(check_only ? "" : a.out, a.quiet, a.quick);
  CaseConfig cfg;
  try {
    cfg = prepare_case(a, host, services);
  } catch (const ConfigError& e) {
    print_config_error(e);
    return 2;
  }
  if (check_only) {
    Simulation probe(cfg, host, services, RunOptions{"", true});  // plugins check their parameters
    std::printf("%s: ok (%zu rotor%s, %zu bod%s, %ld steps)\n", a.file.c_str(), cfg.rotors.size(),
                cfg.rotors.size() == 1 ? "" : "s", cfg.bodies.size(), cfg.bodies.size() == 1 ? "y" : "ies",
                cfg.time.steps);
    return 0;
  }
  // Build every plugin object before anything is written: a constructor that rejects its
  // parameters (Params::fail) must leave no output behind.
  Simulation sim(cfg, host, services, RunOptions{a.out, a.quiet});
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) {
    std::fprintf(stderr, "rotorlab: error: cannot create output directory '%s': %s\n", a.out.c_str(),
                 ec.message().c_str());
    return 2;
  }
  fs::remove(fs::path(a.out) / "summary.json", ec);  // never leave an old result behind
  write_file_atomic((fs::path(a.out) / "config.yaml").string(),
                    "# composed case " + a.file + " (extends and --set applied)\n" + cfg.root.to_yaml());
  RunProvenance prov;
  prov.quick = a.quick;
  prov.command = "rotorlab";
  for (const auto& s : args) prov.command += " " + s;
  RunResult result;
  try {
    result = sim.run();
  } catch (const std::exception& e) {
    result.steps = sim.completed_steps();
    write_summary(a.out, cfg, host, result, "failed", e.what(), prov);
    throw;  // reported by cli_main (exit 1)
  }
  write_summary(a.out, cfg, host, result, result.status, "", prov);
  for (const auto& why : result.status_reasons)
    std::fprintf(stderr, "[rotorlab] status %s: %s\n", result.status.c_str(), why.c_str());
  if (!a.quiet) {
    for (const auto& c : result.components)
      if (c.kind == "rotor")
        std::fprintf(stderr, "[rotorlab] %-10s CT %.6g  CP %.6g  CMz %.6g\n", c.name.c_str(), c.ct, c.cp, c.cf(5));
    std::fprintf(stderr, "[rotorlab] wrote %s/summary.json (%.2f s)\n", a.out.c_str(), result.wall_time);
  }
  return 0;
}

// `rotorlab bench case CASE [--repeat N] [--set ...] [--quick] --json`: times whole runs.
int cmd_bench_case(const std::vector<std::string>& args, PluginHost& host) {
  CaseArgs a;
  int repeat = 3;
  bool json = false;
  std::vector<std::string> rest{"bench"};
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--repeat" && i + 1 < args.size()) {
      try {
        repeat = std::stoi(args[++i]);
      } catch (...) {
        repeat = 0;
      }
      if (repeat < 1) return usage_error("--repeat needs a positive integer");
    } else if (args[i] == "--json") {
      json = true;
    } else {
      rest.push_back(args[i]);
    }
  }
  const std::string err = parse_case_args(rest, 1, a, false);
  if (!err.empty()) return usage_error(err);
  host.load_default_paths();
  const std::string dir = (fs::temp_directory_path() / ("rotorlab_bench_" + std::to_string(::getpid()))).string();
  KernelServices services(dir, true, a.quick);
  CaseConfig cfg = prepare_case(a, host, services);
  fs::create_directories(dir);
  std::vector<double> times;
  RunResult best_run;
  for (int k = 0; k < repeat; ++k) {
    Simulation sim(cfg, host, services, RunOptions{dir, true});
    RunResult r = sim.run();
    if (times.empty() || r.wall_time < *std::min_element(times.begin(), times.end())) best_run = r;
    times.push_back(r.wall_time);
  }
  // Per reference revolution (or per run without rotors): the phases of the best run and the
  // wake's diagnostics (for the VTM, cell counts per level and its own time split).
  const double revs = cfg.time.revolutions > 0 ? cfg.time.revolutions : 1.0;
  std::string phases, wake;
  for (const auto& [name, v] : best_run.phases)
    phases += (phases.empty() ? "" : ", ") + JsonWriter::escape(name) + ": " + std::to_string(v / revs);
  for (const auto& [name, v] : best_run.wake)
    wake += (wake.empty() ? "" : ", ") + JsonWriter::escape(name) + ": " + std::to_string(v);
  fs::remove_all(dir);
  std::sort(times.begin(), times.end());
  const double best = times.front(), median = times[times.size() / 2];
  if (json)
    std::printf("{\"case\": %s, \"steps\": %ld, \"repeat\": %d, \"threads\": %d, \"best_s\": %.6g, "
                "\"median_s\": %.6g, \"steps_per_s\": %.6g, \"revolutions\": %.6g, "
                "\"phase_s_per_revolution\": {%s}, \"wake\": {%s}}\n",
                JsonWriter::escape(a.file).c_str(), cfg.time.steps, repeat, omp_get_max_threads(), best, median,
                cfg.time.steps / best, revs, phases.c_str(), wake.c_str());
  else
    std::printf("%s: %ld steps, best %.4g s, median %.4g s over %d runs (%.4g steps/s, %d threads)\n"
                "  per revolution [s]: %s\n%s%s%s",
                a.file.c_str(), cfg.time.steps, best, median, repeat, cfg.time.steps / best, omp_get_max_threads(),
                phases.c_str(), wake.empty() ? "" : "  wake: ", wake.c_str(), wake.empty() ? "" : "\n");
  return 0;
}

int cmd_plugins(PluginHost& host) {
  host.load_default_paths();
  for (const auto& w : host.warnings()) std::fprintf(stderr, "[rotorlab] warning: %s\n", w.c_str());
  std::printf("%-6s %-20s %-24s %-8s %s\n", "kind", "type", "plugin", "version", "summary");
  for (const auto& kind : plugin_kinds())
    for (const auto& t : host.types(kind)) {
      const TypeEntry* e = host.find(kind, t);
      const std::string& sum = e->schema.summary();
      const auto dot = sum.find(". ");
      std::printf("%-6s %-20s %-24s %-8s %s\n", kind.c_str(), t.c_str(), e->plugin.c_str(),
                  e->version.c_str(), dot == std::string::npos ? sum.c_str() : sum.substr(0, dot + 1).c_str());
    }
  return 0;
}

std::vector<std::pair<std::string, ParamSchema>> kernel_schemas() {
  return {{"flight", flight_schema()}, {"reference", reference_schema()}, {"rotors.<name>", rotor_schema()},
          {"time", time_schema()}, {"output", output_schema()}};
}

int cmd_describe(const std::vector<std::string>& args, PluginHost& host) {
  DescribeFormat fmt = DescribeFormat::Text;
  std::string what;
  bool all = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--markdown") fmt = DescribeFormat::Markdown;
    else if (args[i] == "--json") fmt = DescribeFormat::Json;
    else if (args[i] == "--all") all = true;
    else if (args[i][0] == '-') return usage_error("unknown option '" + args[i] + "'; valid: --markdown, --json, --all");
    else what = args[i];
  }
  host.load_default_paths();
  if (all) {
    std::string out = fmt == DescribeFormat::Markdown
                          ? "# rotorlab plugin and case reference\n\nGenerated by `rotorlab describe --all "
                            "--markdown`; do not edit by hand.\n\nKeys ending in `_deg` are degrees in YAML "
                            "(radians inside); every other key is SI.\n\n# Kernel blocks\n\n"
                          : "";
    for (const auto& [n, s] : kernel_schemas()) out += describe_schema(n, "kernel block", s, fmt);
    for (const auto& kind : plugin_kinds()) {
      if (fmt == DescribeFormat::Markdown) out += "# Kind `" + kind + "`\n\n";
      for (const auto& t : host.types(kind)) {
        const TypeEntry* e = host.find(kind, t);
        out += describe_schema(t, kind + " type from plugin " + e->plugin + " " + e->version, e->schema, fmt);
      }
    }
    std::fputs(out.c_str(), stdout);
    return 0;
  }
  if (what.empty()) return usage_error("describe needs a TYPE (see `rotorlab plugins`) or --all");
  if (what == "case") {
    for (const auto& [n, s] : kernel_schemas()) std::fputs(describe_schema(n, "kernel block", s, fmt).c_str(), stdout);
    return 0;
  }
  std::vector<std::string> all_types{"case"};
  for (const auto& kind : plugin_kinds())
    for (const auto& t : host.types(kind)) {
      all_types.push_back(t);
      if (t == what) {
        const TypeEntry* e = host.find(kind, t);
        std::fputs(describe_schema(t, kind + " type from plugin " + e->plugin + " " + e->version +
                                          (e->library.empty() ? "" : " (" + e->library + ")"),
                                   e->schema, fmt).c_str(), stdout);
        return 0;
      }
    }
  std::fprintf(stderr, "rotorlab: error: unknown type '%s'\n  hint: %s\n", what.c_str(),
               suggestion(what, all_types).c_str());
  return 2;
}

}  // namespace

int cli_main(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string& cmd = args[0];
  // The host outlives the handlers below: an exception thrown by plugin code is destroyed at the
  // end of its handler, before the host unloads any library.
  PluginHost host;
  try {
    if (cmd == "--version") {
      std::printf("rotorlab %s (plugin ABI %d)\n", ROTORLAB_VERSION_STRING, kPluginAbiVersion);
      return 0;
    }
    if (cmd == "run") return cmd_run(args, false, host);
    if (cmd == "check") return cmd_run(args, true, host);
    if (cmd == "plugins" || cmd == "--list-plugins") return cmd_plugins(host);
    if (cmd == "describe") return cmd_describe(args, host);
    if (cmd == "bench") {
      if (args.size() < 2) return usage_error("bench needs a benchmark name; valid: velocity, case");
      if (args[1] == "case") return cmd_bench_case(std::vector<std::string>(args.begin() + 2, args.end()), host);
#ifdef ROTORLAB_HAVE_BENCH_VELOCITY
      if (args[1] == "velocity") return bench_velocity(std::vector<std::string>(args.begin() + 2, args.end()));
#endif
      return usage_error("unknown benchmark '" + args[1] + "'; valid: velocity, case");
    }
#ifdef ROTORLAB_HAVE_STUDY
    if (cmd == "study") return study_main(std::vector<std::string>(args.begin() + 1, args.end()));
#endif
  } catch (const ConfigError& e) {
    print_config_error(e);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotorlab: error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "rotorlab: error: an exception that is not a std::exception\n");
    return 1;
  }
  return usage_error("unknown command '" + cmd + "'; " +
                     suggestion(cmd, {"run", "check", "study", "plugins", "describe", "bench"}, "valid commands"));
}

}  // namespace rotorlab

#include "sweep/sweep.hpp"

#include "config/diagnostics.hpp"
#include "config/yaml_loader.hpp"
#include "output/output_writer.hpp"
#include "study/study.hpp"

#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <omp.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

extern char** environ;

namespace fs = std::filesystem;

namespace rotorlab {
namespace {

const char* kSweepUsage =
    "usage: rotorlab sweep SWEEP.yaml -o DIR [-j N] [--quick] [--force] [--quiet]\n";

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

// The values of one swept key: a list of scalars, or {from, to, count}.
std::vector<std::string> sweep_values(const ConfigNode& v, const std::string& path, std::vector<Diagnostic>& d) {
  std::vector<std::string> out;
  if (v.is_seq()) {
    for (const auto& x : v.seq) {
      if (!x.is_scalar()) {
        d.push_back(Diagnostic{x.loc, path, "a swept value must be a scalar", ""});
        continue;
      }
      out.push_back(x.scalar);
    }
  } else if (v.is_map()) {
    for (const auto& e : v.map)
      if (e.key != "from" && e.key != "to" && e.key != "count")
        d.push_back(Diagnostic{e.key_loc, path + "." + e.key, "unknown key", "valid keys: from, to, count"});
    auto num = [&](const char* k, double& x) {
      const ConfigNode* n = v.find(k);
      try {
        std::size_t used = 0;
        if (!n || !n->is_scalar()) throw std::invalid_argument(k);
        x = std::stod(n->scalar, &used);
        if (used != n->scalar.size() || !std::isfinite(x)) throw std::invalid_argument(k);
        return true;
      } catch (const std::exception&) {
        d.push_back(Diagnostic{n ? n->loc : v.loc, path + "." + k, "needs a finite number", ""});
        return false;
      }
    };
    double a = 0, b = 0, c = 0;
    if (num("from", a) && num("to", b) && num("count", c)) {
      if (!(c >= 2 && c <= 100000 && c == std::floor(c))) {
        d.push_back(Diagnostic{v.find("count")->loc, path + ".count", "must be an integer in [2, 100000]", ""});
      } else {
        const long n = static_cast<long>(c);
        for (long i = 0; i < n; ++i) out.push_back(number(a + (b - a) * double(i) / double(n - 1)));
      }
    }
  } else {
    d.push_back(Diagnostic{v.loc, path, "expected a list of values or {from, to, count}",
                           "e.g. rotors.rotor.collective_deg: {from: 0, to: 12, count: 13}"});
  }
  if (out.empty() && d.empty()) d.push_back(Diagnostic{v.loc, path, "no values", ""});
  return out;
}

void flatten(const nlohmann::json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_number()) {
    out.emplace_back(prefix, number(j.get<double>()));
  } else if (j.is_boolean()) {
    out.emplace_back(prefix, j.get<bool>() ? "1" : "0");
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}


}  // namespace

std::vector<std::vector<std::string>> Sweep::points() const {
  std::vector<std::vector<std::string>> pts;
  if (keys.empty()) return pts;
  if (zip) {
    for (std::size_t i = 0; i < values[0].size(); ++i) {
      std::vector<std::string> p;
      for (std::size_t k = 0; k < keys.size(); ++k) p.push_back(keys[k] + "=" + values[k][i]);
      pts.push_back(p);
    }
    return pts;
  }
  std::vector<std::size_t> idx(keys.size(), 0);
  while (true) {
    std::vector<std::string> p;
    for (std::size_t k = 0; k < keys.size(); ++k) p.push_back(keys[k] + "=" + values[k][idx[k]]);
    pts.push_back(p);
    std::size_t k = keys.size();
    while (k > 0 && ++idx[k - 1] == values[k - 1].size()) idx[--k] = 0;
    if (k == 0) break;
  }
  return pts;
}

Sweep read_sweep(const std::string& file) {
  const ConfigNode root = read_yaml_file(file);
  std::vector<Diagnostic> d;
  Sweep s;
  s.file = file;
  if (!root.is_map()) throw ConfigError(Diagnostic{root.loc, "", "a sweep file is a map", "see docs/sweeps.md"});
  const std::vector<std::string> valid{"name", "description", "case", "combine", "sweep", "set", "plot"};
  for (const auto& e : root.map)
    if (std::find(valid.begin(), valid.end(), e.key) == valid.end())
      d.push_back(Diagnostic{e.key_loc, e.key, "unknown key", suggestion(e.key, valid, "valid keys")});
  if (const ConfigNode* n = root.find("name"); n && n->is_scalar()) s.name = n->scalar;
  const ConfigNode* c = root.find("case");
  if (!c || !c->is_scalar() || c->scalar.empty()) {
    d.push_back(Diagnostic{c ? c->loc : root.loc, "case", "missing case file", "case: ../validation/caradonna_tung_hover.yaml"});
  } else {
    fs::path p(c->scalar);
    if (p.is_relative()) p = fs::absolute(fs::path(file)).parent_path() / p;
    s.case_file = p.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(s.case_file, ec))
      d.push_back(Diagnostic{c->loc, "case", "no such case file '" + s.case_file + "'", ""});
  }
  if (const ConfigNode* m = root.find("combine")) {
    if (m->is_scalar() && (m->scalar == "factorial" || m->scalar == "zip"))
      s.zip = m->scalar == "zip";
    else
      d.push_back(Diagnostic{m->loc, "combine", "expected factorial or zip", "valid choices: factorial, zip"});
  }
  const ConfigNode* sw = root.find("sweep");
  if (!sw || !sw->is_map() || sw->map.empty()) {
    d.push_back(Diagnostic{sw ? sw->loc : root.loc, "sweep", "missing block of swept paths",
                           "sweep: {rotors.rotor.collective_deg: {from: 0, to: 12, count: 13}}"});
  } else {
    for (const auto& e : sw->map) {
      s.keys.push_back(e.key);
      s.values.push_back(sweep_values(e.value, "sweep." + e.key, d));
    }
    if (s.zip)
      for (std::size_t k = 1; k < s.values.size(); ++k)
        if (s.values[k].size() != s.values[0].size())
          d.push_back(Diagnostic{sw->map[k].key_loc, "sweep." + s.keys[k],
                                 "zip needs lists of one length: " + std::to_string(s.values[k].size()) + " values against " +
                                     std::to_string(s.values[0].size()),
                                 "give every path as many values, or combine: factorial"});
    std::size_t n = 1;
    for (const auto& v : s.values) n = s.zip ? v.size() : n * std::max<std::size_t>(v.size(), 1);
    if (n > 100000) d.push_back(Diagnostic{sw->loc, "sweep", std::to_string(n) + " points are more than 100000", ""});
  }
  if (const ConfigNode* st = root.find("set")) {
    if (!st->is_map()) {
      d.push_back(Diagnostic{st->loc, "set", "expected a block of path: value", "set: {time.revolutions: 4}"});
    } else {
      for (const auto& e : st->map) {
        std::string v = e.value.to_yaml();
        while (!v.empty() && v.back() == '\n') v.pop_back();
        s.sets.push_back(e.key + "=" + v);
      }
    }
  }
  if (const ConfigNode* pl = root.find("plot")) {
    const ConfigNode* x = pl->is_map() ? pl->find("x") : nullptr;
    const ConfigNode* y = pl->is_map() ? pl->find("y") : nullptr;
    if (!x || !x->is_scalar() || !y || !(y->is_seq() || y->is_scalar())) {
      d.push_back(Diagnostic{pl->loc, "plot", "expected {x: swept path, y: [summary names]}",
                             "plot: {x: rotors.rotor.collective_deg, y: [components.rotor.CT]}"});
    } else {
      s.plot_x = x->scalar;
      if (y->is_scalar()) s.plot_y.push_back(y->scalar);
      for (const auto& q : y->seq)
        if (q.is_scalar()) s.plot_y.push_back(q.scalar);
    }
  }
  if (!d.empty()) throw ConfigError(d);
  return s;
}

int sweep_main(const std::vector<std::string>& args) {
  std::string file, out;
  int jobs = 1;
  bool quick = false, quiet = false, force = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      if (++i >= args.size()) return std::fprintf(stderr, "rotorlab: error: -o needs a directory\n%s", kSweepUsage), 2;
      out = args[i];
    } else if (a == "-j" || a == "--jobs") {
      char* end = nullptr;
      const long j = ++i < args.size() ? std::strtol(args[i].c_str(), &end, 10) : 0;
      if (i >= args.size() || *end != '\0' || j < 1 || j > 256)
        return std::fprintf(stderr, "rotorlab: error: -j needs a number of parallel points in [1, 256]\n%s", kSweepUsage), 2;
      jobs = static_cast<int>(j);
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--force") {
      force = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "rotorlab: error: unknown option '%s'; valid: -o, -j, --quick, --force, --quiet\n%s", a.c_str(),
                   kSweepUsage);
      return 2;
    } else if (file.empty()) {
      file = a;
    } else {
      std::fprintf(stderr, "rotorlab: error: unexpected argument '%s'\n%s", a.c_str(), kSweepUsage);
      return 2;
    }
  }
  if (file.empty() || out.empty()) {
    std::fprintf(stderr, "rotorlab: error: %s\n%s", file.empty() ? "missing SWEEP file" : "missing -o DIR", kSweepUsage);
    return 2;
  }
  const Sweep s = read_sweep(file);  // ConfigError: exit 2 in cli_main
  if (!force && refuse_non_empty_output(out, "sweep")) return 2;
  {
    std::error_code ec;
    fs::remove_all(fs::path(out) / "points", ec);
    fs::create_directories(fs::path(out) / "points");
  }
  const auto points = s.points();
  std::error_code ec;
  // the points are `rotorlab run` processes: this executable, or $ROTORLAB_EXE (for tests that
  // drive the command from another binary)
  const char* exe_env = std::getenv("ROTORLAB_EXE");
  const std::string exe = exe_env ? std::string(exe_env) : fs::read_symlink("/proc/self/exe", ec).string();
  const int threads = std::max(1, omp_get_max_threads() / jobs);
  // the environment of every point: this one with OMP_NUM_THREADS set for its share of the cores
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env_store.push_back(*e);
  env_store.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
  std::vector<char*> envp;
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);

  auto point_dir = [&](std::size_t i) {
    char b[16];
    std::snprintf(b, sizeof b, "%04zu", i);
    return (fs::path(out) / "points" / b).string();
  };
  std::vector<int> exit_codes(points.size(), -1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  auto reap = [&] {
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid <= 0) return;
    const auto it = running.find(pid);
    if (it == running.end()) return;
    exit_codes[it->second] = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    if (!quiet)
      std::fprintf(stderr, "[rotorlab] sweep: point %zu/%zu done (exit %d)\n", it->second + 1, points.size(),
                   exit_codes[it->second]);
    running.erase(it);
  };
  while (next < points.size() || !running.empty()) {
    while (next < points.size() && static_cast<int>(running.size()) < jobs) {
      std::vector<std::string> argv_s{exe, "run", s.case_file, "-o", point_dir(next), "--force", "--quiet"};
      if (quick) argv_s.push_back("--quick");
      for (const auto& x : s.sets) argv_s.push_back("--set"), argv_s.push_back(x);
      for (const auto& x : points[next]) argv_s.push_back("--set"), argv_s.push_back(x);
      std::vector<char*> argv;
      for (auto& x : argv_s) argv.push_back(x.data());
      argv.push_back(nullptr);
      const std::string log = point_dir(next) + ".log";
      posix_spawn_file_actions_t fa;
      posix_spawn_file_actions_init(&fa);
      posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&fa, 1, 2);
      pid_t pid = 0;
      const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), envp.data());
      posix_spawn_file_actions_destroy(&fa);
      if (rc != 0) {
        std::fprintf(stderr, "rotorlab: error: cannot start point %zu: %s\n", next + 1, std::strerror(rc));
        exit_codes[next] = 127;
      } else {
        running[pid] = next;
      }
      ++next;
    }
    if (!running.empty()) reap();
  }

  // the table: point, exit code, status, swept values, then every number of each summary.json
  std::vector<std::vector<std::pair<std::string, std::string>>> rows(points.size());
  std::vector<std::string> status(points.size(), "none");
  std::vector<std::string> columns;
  std::map<std::string, bool> seen;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::ifstream in(point_dir(i) + "/summary.json");
    if (!in) continue;
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) continue;
    if (j.contains("status") && j["status"].is_string()) status[i] = j["status"].get<std::string>();
    flatten(j, "", rows[i]);
    for (const auto& [k, v] : rows[i])
      if (!seen[k]) seen[k] = true, columns.push_back(k);
  }
  std::ostringstream csv;
  csv << "point,exit_code,status";
  for (const auto& k : s.keys) csv << "," << csv_field(k);
  for (const auto& k : columns) csv << "," << csv_field(k);
  csv << "\n";
  bool failed = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    failed = failed || exit_codes[i] != 0;
    csv << i << "," << exit_codes[i] << "," << status[i];
    for (const auto& p : points[i]) csv << "," << csv_field(p.substr(p.find('=') + 1));
    std::map<std::string, std::string> by(rows[i].begin(), rows[i].end());
    for (const auto& k : columns) csv << "," << (by.count(k) ? by[k] : "");
    csv << "\n";
  }
  const std::string table = (fs::path(out) / "sweep.csv").string();
  write_file_atomic(table, csv.str());
  std::fprintf(stderr, "[rotorlab] sweep: %zu points, %zu failed; wrote %s\n", points.size(),
               static_cast<std::size_t>(std::count_if(exit_codes.begin(), exit_codes.end(), [](int c) { return c != 0; })),
               table.c_str());
  if (!s.plot_x.empty()) {
    const std::string script = (fs::path(tools_dir()) / "sweep_plot.py").string();
    std::string cmd = python3_command() + " " + shell_quote(script) + " " + shell_quote(table) + " --x " + shell_quote(s.plot_x) +
                      " -o " + shell_quote((fs::path(out) / "sweep.png").string());
    for (const auto& y : s.plot_y) cmd += " --y " + shell_quote(y);
    for (const auto& k : s.keys)
      if (k != s.plot_x) cmd += " --group " + shell_quote(k);
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "rotorlab: error: the plot script failed (%s)\n", cmd.c_str());
      return 1;
    }
  }
  return failed ? 1 : 0;
}

}  // namespace rotorlab

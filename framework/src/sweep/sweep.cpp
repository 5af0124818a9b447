#include "sweep/sweep.hpp"

#include "app/cli.hpp"
#include "config/diagnostics.hpp"
#include "config/yaml_loader.hpp"
#include "output/output_writer.hpp"
#include "study/study.hpp"
#include "sweep/point_pool.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

namespace fs = std::filesystem;

namespace rotorlab {
namespace {

const char* kSweepUsage =
    "usage: rotorlab sweep SWEEP.yaml -o DIR [-j N] [--threads N] [--quick] [--force] [--quiet]\n"
    "       mpirun -np R rotorlab sweep SWEEP.yaml -o DIR [-j N] [--threads N] ...\n";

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

namespace {

int sweep_root(const std::vector<std::string>& args, PointPool& pool) {
  std::string file, out;
  PoolOptions opt;
  bool quick = false, quiet = false, force = false;
  CLI::App app;
  app.set_help_flag();
  std::vector<std::string> positional;
  PoolArgs pa;
  app.add_option("SWEEP", positional);
  app.add_option("-o,--output", out)->expected(1);
  add_pool_options(app, pa);
  app.add_flag("--quick", quick);
  app.add_flag("--quiet", quiet);
  app.add_flag("--force", force);
  std::string err = parse_cli(app, args, 0, "-o, -j, --threads, --quick, --force, --quiet");
  if (err.empty()) err = apply_pool_args(pa, opt);
  if (err.empty() && positional.size() > 1) err = "unexpected argument '" + positional[1] + "'";
  if (err.empty() && positional.empty()) err = "missing SWEEP file";
  if (err.empty() && out.empty()) err = "missing -o DIR";
  if (!err.empty()) return std::fprintf(stderr, "rotorlab: error: %s\n%s", err.c_str(), kSweepUsage), 2;
  file = positional[0];
  const Sweep s = read_sweep(file);  // ConfigError: exit 2 in cli_main
  if (!force && refuse_non_empty_output(out, "sweep")) return 2;
  {
    std::error_code ec;
    fs::remove_all(fs::path(out) / "points", ec);
    fs::create_directories(fs::path(out) / "points");
  }
  const auto points = s.points();
  auto point_dir = [&](std::size_t i) {
    char b[16];
    std::snprintf(b, sizeof b, "%04zu", i);
    return (fs::absolute(out) / "points" / b).string();
  };
  const std::string exe = point_executable();
  std::vector<PointJob> jobs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    PointJob job;
    job.argv = {exe, "run", s.case_file, "-o", point_dir(i), "--force", "--quiet"};
    if (quick) job.argv.push_back("--quick");
    for (const auto& x : s.sets) job.argv.push_back("--set"), job.argv.push_back(x);
    for (const auto& x : points[i]) job.argv.push_back("--set"), job.argv.push_back(x);
    job.log = point_dir(i) + ".log";
    job.summary = point_dir(i) + "/summary.json";
    jobs.push_back(std::move(job));
  }
  if (!quiet) std::fprintf(stderr, "[rotorlab] sweep: %zu points, %s\n", points.size(), pool.describe(opt).c_str());
  const std::vector<PointResult> results = pool.run(jobs, opt, [&](std::size_t i, const PointResult& r) {
    if (!quiet)
      std::fprintf(stderr, "[rotorlab] sweep: point %zu/%zu done (exit %d%s%s)\n", i + 1, points.size(), r.exit_code,
                   r.where.empty() ? "" : ", ", r.where.c_str());
  });
  std::vector<int> exit_codes;
  for (const auto& r : results) exit_codes.push_back(r.exit_code);

  // the table: point, exit code, status, swept values, then every number of each summary.json
  std::vector<std::vector<std::pair<std::string, std::string>>> rows(points.size());
  std::vector<std::string> status(points.size(), "none");
  std::vector<std::string> columns;
  std::map<std::string, bool> seen;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (results[i].summary.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(results[i].summary, nullptr, false);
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

}  // namespace

int sweep_main(const std::vector<std::string>& args) {
  const std::unique_ptr<PointPool> pool = make_point_pool();
  return run_on_pool(*pool, [&] { return sweep_root(args, *pool); });
}

}  // namespace rotorlab

// velocity/bench_velocity.cpp — `rotorlab bench velocity` (see bench_velocity.hpp).
#include "velocity/bench_velocity.hpp"

#include "output/json_writer.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <random>
#include <stdexcept>

#include "rotorlab/fast_summation.hpp"
#include "velocity/distributions.hpp"

namespace rotorlab {

namespace {

struct BenchArgs {
  long n = 100000;
  std::string distribution = "uniform";
  FastSummationOptions options;
  long sample = 2000;
  int repeat = 1;
  unsigned long long seed = 1;
  bool json = false;
};

constexpr const char* kUsage =
    "usage: rotorlab bench velocity --n N [--distribution uniform|wake] [--tolerance T] "
    "[--order P] [--theta X] [--leaf L] [--sample S] [--repeat R] [--seed K] [--json]";

// The options, parsed with CLI11; throws std::invalid_argument with the option and its range.
BenchArgs parse(const std::vector<std::string>& args) {
  BenchArgs b;
  double n = 1e5, sample = 2000, seed = 1;
  int leaf = 0;
  CLI::App app;
  app.set_help_flag();
  app.add_flag("--json", b.json);
  app.add_option("--n", n)->check(CLI::Range(1.0, 5e7));
  app.add_option("--distribution", b.distribution);
  app.add_option("--tolerance", b.options.tolerance)->check(CLI::Range(1e-12, 0.5));
  app.add_option("--order", b.options.order)->check(CLI::Range(2, 12));
  app.add_option("--theta", b.options.theta)->check(CLI::Range(0.05, 0.95));
  app.add_option("--leaf", leaf)->check(CLI::Range(1, 4096));
  app.add_option("--sample", sample)->check(CLI::Range(1.0, 1e7));
  app.add_option("--repeat", b.repeat)->check(CLI::Range(1, 100));
  app.add_option("--seed", seed)->check(CLI::Range(0.0, 1e15));
  std::vector<std::string> rest(args.rbegin(), args.rend());
  try {
    app.parse(rest);
  } catch (const CLI::ExtrasError&) {
    throw std::invalid_argument("bench velocity: unknown argument '" + app.remaining().front() +
                                "'; valid: --n, --distribution, --tolerance, --order, --theta, --leaf, --sample, "
                                "--repeat, --seed, --json");
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(std::string("bench velocity: ") + e.what());
  }
  if (b.distribution != "uniform" && b.distribution != "wake")
    throw std::invalid_argument("bench velocity: --distribution '" + b.distribution +
                                "' is not valid; valid choices: uniform, wake");
  b.n = std::lround(n);
  b.sample = std::lround(sample);
  b.seed = static_cast<unsigned long long>(seed);
  if (leaf > 0) b.options.source_leaf_size = b.options.target_leaf_size = leaf;
  return b;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int bench_velocity(const std::vector<std::string>& args) {
  BenchArgs b;
  try {
    b = parse(args);
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n" << kUsage << "\n";
    return 2;
  }
  const BiotSavartSources src = velocity::make_distribution(b.distribution, b.n, b.seed);
  const Points& targets = src.particle_position;

  double fast_s = HUGE_VAL;
  FastSummationStats stats;
  Points u_fast(3, b.n);
  for (int r = 0; r < b.repeat; ++r) {
    u_fast.setZero();
    const double t0 = now();
    const FastBiotSavart fmm(src, b.options);
    fmm.evaluate(targets, u_fast, nullptr, &stats);
    fast_s = std::min(fast_s, now() - t0);
  }

  // Direct oracle on all targets or on a random sample (scaled to N targets).
  const bool sampled = b.n > 20000 && b.sample < b.n;
  std::vector<long> pick(b.n);
  std::iota(pick.begin(), pick.end(), 0L);
  if (sampled) {
    std::mt19937_64 rng(b.seed + 7);
    std::shuffle(pick.begin(), pick.end(), rng);
    pick.resize(b.sample);
    std::sort(pick.begin(), pick.end());
  }
  const long ns = static_cast<long>(pick.size());
  Points sample_targets(3, ns), u_direct = Points::Zero(3, ns);
  for (long i = 0; i < ns; ++i) sample_targets.col(i) = targets.col(pick[i]);
  const double t0 = now();
  direct_biot_savart(src, sample_targets, u_direct);
  const double direct_s = (now() - t0) * static_cast<double>(b.n) / static_cast<double>(ns);
  double err2 = 0.0, ref2 = 0.0, max_rel = 0.0;
  const double rms_ref = std::sqrt(u_direct.squaredNorm() / static_cast<double>(ns));
  for (long i = 0; i < ns; ++i) {
    const double e = (u_fast.col(pick[i]) - u_direct.col(i)).norm();
    err2 += e * e;
    ref2 += u_direct.col(i).squaredNorm();
    max_rel = std::max(max_rel, e / rms_ref);
  }
  const double rel_l2 = std::sqrt(err2 / ref2);
  const int threads = omp_get_max_threads();
  const double tps = static_cast<double>(b.n) / fast_s;
  JsonWriter j;
  j.begin_object().value("n", b.n).value("distribution", b.distribution).value("tolerance", b.options.tolerance);
  j.value("threads", threads).value("order", stats.order).value("theta", stats.theta).value("fast_s", fast_s);
  j.value("build_s", stats.build_s).value("evaluate_s", stats.evaluate_s).value("direct_s", direct_s);
  j.value("direct_sampled", sampled).value("sample_size", ns).value("rel_l2_error", rel_l2);
  j.value("max_error_over_rms", max_rel).value("speedup", direct_s / fast_s).value("targets_per_s", tps);
  j.value("targets_per_s_per_thread", tps / threads).value("m2l", static_cast<long>(stats.m2l));
  j.value("p2p_pairs", static_cast<long>(stats.p2p_pairs)).value("mutual_pairs", static_cast<long>(stats.mutual_pairs));
  j.end_object();
  if (b.json) {
    std::cout << j.str();
  } else {
    std::cout << "bench velocity: n=" << b.n << " " << b.distribution << ", " << threads
              << " threads: fast " << fast_s << " s, direct " << direct_s << " s"
              << (sampled ? " (sampled)" : "") << ", rel L2 error " << rel_l2 << ", "
              << tps << " targets/s\n";
  }
  return 0;
}

}  // namespace rotorlab

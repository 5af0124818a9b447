// velocity/bench_velocity.cpp — `rotorlab bench velocity` (see bench_velocity.hpp).
#include "velocity/bench_velocity.hpp"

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

// Parses a positive number written like 1e5 or 100000; throws with the argument's name.
double number(const std::string& name, const std::string& text, double lo, double hi) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v >= lo && v <= hi))
    throw std::invalid_argument("bench velocity: " + name + " expects a number in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
                                text + "'");
  return v;
}

BenchArgs parse(const std::vector<std::string>& args) {
  BenchArgs b;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      b.json = true;
      continue;
    }
    const bool known = a == "--n" || a == "--distribution" || a == "--tolerance" ||
                       a == "--order" || a == "--theta" || a == "--leaf" || a == "--sample" ||
                       a == "--repeat" || a == "--seed";
    if (!known)
      throw std::invalid_argument("bench velocity: unknown argument '" + a +
                                  "'; valid: --n, --distribution, --tolerance, --order, --theta, "
                                  "--leaf, --sample, --repeat, --seed, --json");
    if (i + 1 >= args.size()) throw std::invalid_argument("bench velocity: " + a + " needs a value");
    const std::string& v = args[++i];
    if (a == "--n") b.n = std::lround(number(a, v, 1, 5e7));
    if (a == "--distribution") {
      if (v != "uniform" && v != "wake")
        throw std::invalid_argument("bench velocity: --distribution '" + v +
                                    "' is not valid; valid choices: uniform, wake");
      b.distribution = v;
    }
    if (a == "--tolerance") b.options.tolerance = number(a, v, 1e-12, 0.5);
    if (a == "--order") b.options.order = static_cast<int>(number(a, v, 2, 12));
    if (a == "--theta") b.options.theta = number(a, v, 0.05, 0.95);
    if (a == "--leaf") {
      b.options.source_leaf_size = static_cast<int>(number(a, v, 1, 4096));
      b.options.target_leaf_size = b.options.source_leaf_size;
    }
    if (a == "--sample") b.sample = std::lround(number(a, v, 1, 1e7));
    if (a == "--repeat") b.repeat = static_cast<int>(number(a, v, 1, 100));
    if (a == "--seed") b.seed = static_cast<unsigned long long>(number(a, v, 0, 1e15));
  }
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
  char line[1024];
  std::snprintf(line, sizeof line,
                "{\"n\": %ld, \"distribution\": \"%s\", \"tolerance\": %.3g, \"threads\": %d, "
                "\"order\": %d, \"theta\": %.3f, \"fast_s\": %.4f, \"build_s\": %.4f, "
                "\"evaluate_s\": %.4f, \"direct_s\": %.4f, \"direct_sampled\": %s, "
                "\"sample_size\": %ld, \"rel_l2_error\": %.3e, \"max_error_over_rms\": %.3e, "
                "\"speedup\": %.1f, \"targets_per_s\": %.4g, \"targets_per_s_per_thread\": %.4g, "
                "\"m2l\": %lld, \"p2p_pairs\": %lld, \"mutual_pairs\": %lld}",
                b.n, b.distribution.c_str(), b.options.tolerance, threads, stats.order, stats.theta,
                fast_s, stats.build_s, stats.evaluate_s, direct_s, sampled ? "true" : "false", ns,
                rel_l2, max_rel, direct_s / fast_s, tps, tps / threads, stats.m2l, stats.p2p_pairs, stats.mutual_pairs);
  if (b.json) {
    std::cout << line << "\n";
  } else {
    std::cout << "bench velocity: n=" << b.n << " " << b.distribution << ", " << threads
              << " threads: fast " << fast_s << " s, direct " << direct_s << " s"
              << (sampled ? " (sampled)" : "") << ", rel L2 error " << rel_l2 << ", "
              << tps << " targets/s\n";
  }
  return 0;
}

}  // namespace rotorlab

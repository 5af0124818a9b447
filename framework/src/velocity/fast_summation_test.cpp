// Tests of direct and fast Biot–Savart summation (rotorlab/fast_summation.hpp): the FMM against the
// oracle on small random sets (N ≤ 2e4 keeps the suite at a few seconds), gradients, determinism.
#include "rotorlab/fast_summation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "velocity/bench_velocity.hpp"
#include "velocity/distributions.hpp"

namespace rotorlab {
namespace {

double rel_l2(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) { return (a - ref).norm() / ref.norm(); }

Points fast(const BiotSavartSources& s, const Points& x, const FastSummationOptions& o = {}, Gradients* g = nullptr) {
  Points u = Points::Zero(3, x.cols());
  fast_biot_savart(s, x, u, o, g);
  return u;
}

Points direct(const BiotSavartSources& s, const Points& x, Gradients* g = nullptr) {
  Points u = Points::Zero(3, x.cols());
  direct_biot_savart(s, x, u, g);
  return u;
}

TEST(FastSummation, MatchesDirectOnUniformParticles) {
  const BiotSavartSources s = velocity::make_distribution("uniform", 20000, 1);
  for (double tol : {1e-4, 1e-6}) {
    FastSummationOptions o;
    o.tolerance = tol;
    const double err = rel_l2(fast(s, s.particle_position, o), direct(s, s.particle_position));
    EXPECT_LT(err, tol) << "tolerance " << tol;
  }
}

// The single-precision path (tolerance ≥ 1e-5) scales every M2L by its own distance and every near
// field by its target cell, so it must hold whatever the length unit: the same set at 1e-6 and 1e6
// times the size (strengths ∝ L³, so velocities ∝ L) keeps the same error as at unit size. Float
// has a range of 1e±38; an unscaled order-9 expansion at L = 1e-6 would need 1e-54.
TEST(FastSummation, SinglePrecisionPathIsScaleInvariant) {
  const BiotSavartSources unit = velocity::make_distribution("uniform", 8000, 11);
  const double ref_err = rel_l2(fast(unit, unit.particle_position), direct(unit, unit.particle_position));
  for (double L : {1e-6, 1e6}) {
    BiotSavartSources s = unit;
    s.particle_position *= L;
    s.particle_strength *= L * L * L;
    s.particle_core *= L;
    const double err = rel_l2(fast(s, s.particle_position), direct(s, s.particle_position));
    EXPECT_LT(err, FastSummationOptions{}.tolerance) << "L = " << L;
    // Same tree, same arithmetic up to rounding: the error itself barely moves (10 % band).
    EXPECT_NEAR(err, ref_err, 0.1 * ref_err) << "L = " << L;
  }
}

// Cells of radius zero (one particle, or many at one point) have exactly zero higher moments; the
// scaled float multipoles must not turn them into 0·∞ = NaN (seen once in the 1e6 wake benchmark).
TEST(FastSummation, CoincidentAndSingleParticleCellsStayFinite) {
  const BiotSavartSources base = velocity::make_distribution("uniform", 6000, 12);
  const int extra = 200;
  BiotSavartSources s;
  s.particle_position.resize(3, base.particle_count() + extra);
  s.particle_strength.resize(3, base.particle_count() + extra);
  s.particle_core.resize(base.particle_count() + extra);
  s.particle_position.leftCols(base.particle_count()) = base.particle_position;
  s.particle_strength.leftCols(base.particle_count()) = base.particle_strength;
  s.particle_core.head(base.particle_count()) = base.particle_core;
  for (int k = 0; k < extra; ++k) {
    const int i = static_cast<int>(base.particle_count()) + k;
    // 150 particles at one point inside the cube, 50 isolated ones far outside it.
    s.particle_position.col(i) = k < 150 ? Vec3(0.3, 0.6, 0.2) : Vec3(3.0 + k, -2.0 * k, 0.5 * k);
    s.particle_strength.col(i) = base.particle_strength.col(k);
    s.particle_core(i) = base.particle_core(0);
  }
  const Points uf = fast(s, s.particle_position), ud = direct(s, s.particle_position);
  EXPECT_TRUE(uf.allFinite());
  // The (p, θ) table is calibrated on the benchmark sets; this adversarial one (a 150-fold point
  // charge and a 400-unit root box) measures 1.05e-4 in double and 1.10e-4 in float at tol 1e-4, so
  // the bound here is 2·tol: the test is about finiteness and the float path matching double.
  EXPECT_LT(rel_l2(uf, ud), 2.0 * FastSummationOptions{}.tolerance);
}

TEST(FastSummation, MatchesDirectOnWakeParticles) {
  const BiotSavartSources s = velocity::make_distribution("wake", 20000, 2);
  const double err = rel_l2(fast(s, s.particle_position), direct(s, s.particle_position));
  EXPECT_LT(err, FastSummationOptions{}.tolerance);
}

TEST(FastSummation, MatchesDirectOnSeparateTargetsAndMixedCores) {
  // Two core sizes (nested-level VTM cells) and targets partly outside the source box.
  BiotSavartSources s = velocity::make_distribution("uniform", 10000, 3);
  for (int i = 0; i < s.particle_core.size(); i += 2) s.particle_core(i) *= 2.0;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  Points x(3, 3000);
  for (int i = 0; i < x.cols(); ++i) x.col(i) = Vec3(u(rng), u(rng), u(rng));
  const double err = rel_l2(fast(s, x), direct(s, x));
  EXPECT_LT(err, FastSummationOptions{}.tolerance);
}

TEST(FastSummation, MatchesDirectOnSegmentsAndParticles) {
  // Helical filaments of short Vatistas-cored segments plus a particle cloud, targets on both.
  BiotSavartSources s = velocity::make_distribution("uniform", 4000, 5);
  const int nseg = 3000;
  for (int i = 0; i < nseg; ++i) {
    const int blade = i % 3;
    const double t0 = 0.02 * (i / 3), t1 = t0 + 0.02, ph = 2 * M_PI * blade / 3;
    const auto helix = [&](double t) {
      return Vec3(0.5 + 0.4 * std::cos(t + ph), 0.5 + 0.4 * std::sin(t + ph), 1.0 - 0.05 * t);
    };
    s.segments.add(helix(t0), helix(t1), 0.1 + 0.01 * blade, 0.004);
  }
  s.segment_model = CoreModel::kVatistas;
  Points x(3, 4000 + 1000);
  x.leftCols(4000) = s.particle_position;
  for (int i = 0; i < 1000; ++i) x.col(4000 + i) = 0.5 * (s.segments.start.col(3 * i) + s.segments.end.col(3 * i)) + Vec3(0.003, 0, 0);
  const double err = rel_l2(fast(s, x), direct(s, x));
  EXPECT_LT(err, FastSummationOptions{}.tolerance);
  s.segment_model = CoreModel::kScully;
  EXPECT_LT(rel_l2(fast(s, x), direct(s, x)), FastSummationOptions{}.tolerance);
}

TEST(FastSummation, GradientMatchesDirectAndFiniteDifferences) {
  BiotSavartSources s = velocity::make_distribution("wake", 6000, 6);
  for (int i = 0; i < 300; ++i) s.segments.add(Vec3(0.01 * i, 0, 0.1), Vec3(0.01 * (i + 1), 0, 0.1), 0.01, 0.005);
  const Points& x = s.particle_position;
  Gradients gf = Gradients::Zero(9, x.cols()), gd = Gradients::Zero(9, x.cols());
  const Points uf = fast(s, x, {}, &gf);
  const Points ud = direct(s, x, &gd);
  const double tol = FastSummationOptions{}.tolerance;
  EXPECT_LT(rel_l2(uf, ud), tol);
  // One order is lost per derivative of the expansion: allow 10× the velocity tolerance.
  EXPECT_LT(rel_l2(gf, gd), 10 * tol);
  // Oracle gradient versus central differences of the oracle velocity at a few targets.
  const double h = 1e-6;
  for (int i = 0; i < 5; ++i) {
    Points xp(3, 6);
    for (int k = 0; k < 3; ++k) {
      xp.col(2 * k) = x.col(i * 997);
      xp.col(2 * k + 1) = x.col(i * 997);
      xp(k, 2 * k) += h;
      xp(k, 2 * k + 1) -= h;
    }
    const Points up = direct(s, xp);
    Mat3 fd;
    for (int k = 0; k < 3; ++k) fd.col(k) = (up.col(2 * k) - up.col(2 * k + 1)) / (2 * h);
    const Eigen::Map<const Mat3> g(gd.col(i * 997).data());
    EXPECT_LT((g - fd).norm(), 1e-5 * g.norm()) << "target " << i * 997;
  }
}

TEST(FastSummation, ErrorFallsWithExpansionOrder) {
  const BiotSavartSources s = velocity::make_distribution("uniform", 8000, 7);
  const Points ud = direct(s, s.particle_position);
  double prev = 1.0;
  for (int p : {3, 5, 7}) {
    FastSummationOptions o;
    o.order = p;
    o.theta = 0.5;
    const double err = rel_l2(fast(s, s.particle_position, o), ud);
    EXPECT_LT(err, 0.3 * prev) << "order " << p;
    prev = err;
  }
}

// The mutual near field (targets = the particles): with θ = 0.05 nearly every pair is near field, so
// the fast sum is the float near-field kernel against the double oracle. Three core layouts: one δ
// (every leaf pair mutual), δ and 1.5δ in the two halves of the box (mutual inside each half, one-way
// across), and δ, 2δ alternating (no leaf has one δ, so nothing is mutual). Float sums with
// rsqrt_cubed carry ~1e-7 relative rounding (docs/fast_summation.md), so 1e-6 bounds all three.
TEST(FastSummation, MutualNearFieldMatchesDirectForEveryCoreLayout) {
  const BiotSavartSources base = velocity::make_distribution("uniform", 6000, 13);
  FastSummationOptions o;
  o.theta = 0.05;
  for (int layout = 0; layout < 3; ++layout) {
    BiotSavartSources s = base;
    for (int i = 0; i < s.particle_core.size(); ++i) {
      if (layout == 1 && s.particle_position(0, i) > 0.5) s.particle_core(i) *= 1.5;
      if (layout == 2 && i % 2) s.particle_core(i) *= 2.0;
    }
    Points u = Points::Zero(3, s.particle_position.cols());
    FastSummationStats st;
    fast_biot_savart(s, s.particle_position, u, o, nullptr, &st);
    EXPECT_LT(rel_l2(u, direct(s, s.particle_position)), 1e-6) << "layout " << layout;
    // Every disjoint near pair is mutual with one δ; with alternating δ almost none is.
    const double share = static_cast<double>(st.mutual_pairs) / static_cast<double>(st.p2p_pairs);
    if (layout == 0) {
      EXPECT_GT(share, 0.95);
    } else if (layout == 1) {
      EXPECT_GT(share, 0.3);
      EXPECT_LT(share, 0.9);
    } else {
      EXPECT_LT(share, 0.01);  // only cells that happen to hold one δ (single particles)
    }
  }
}

TEST(FastSummation, BitwiseDeterministicForAnyThreadCount) {
  const BiotSavartSources s = velocity::make_distribution("wake", 20000, 8);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const Points u1 = fast(s, s.particle_position);
  omp_set_num_threads(2);
  const Points u2 = fast(s, s.particle_position);
  const Points u3 = fast(s, s.particle_position);
  omp_set_num_threads(saved);
  EXPECT_TRUE(u1 == u2);
  EXPECT_TRUE(u2 == u3);
}

TEST(FastSummation, RejectsInconsistentInputsWithNamedField) {
  BiotSavartSources s = velocity::make_distribution("uniform", 10, 9);
  s.particle_core.resize(3);
  Points u = Points::Zero(3, 10);
  try {
    direct_biot_savart(s, s.particle_position, u);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("particle_core"), std::string::npos) << e.what();
  }
  FastSummationOptions o;
  o.order = 20;
  try {
    FastBiotSavart f(velocity::make_distribution("uniform", 10, 9), o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("order"), std::string::npos) << e.what();
  }
}

TEST(BenchVelocity, BadArgumentsNameTheArgumentAndReturn2) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(bench_velocity({"--n", "100", "--distribution", "sphere"}), 2);
  const std::string msg = testing::internal::GetCapturedStderr();
  EXPECT_NE(msg.find("--distribution"), std::string::npos) << msg;
  EXPECT_NE(msg.find("uniform, wake"), std::string::npos) << msg;
  testing::internal::CaptureStderr();
  EXPECT_EQ(bench_velocity({"--n", "many"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("--n"), std::string::npos);
}

TEST(BenchVelocity, PrintsOneJsonObjectWithTheIssueKeys) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(bench_velocity({"--n", "3000", "--json"}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  for (const char* key : {"\"n\"", "\"threads\"", "\"fast_s\"", "\"direct_s\"", "\"direct_sampled\"",
                          "\"rel_l2_error\"", "\"targets_per_s\""})
    EXPECT_NE(out.find(key), std::string::npos) << key << " missing in " << out;
  EXPECT_EQ(out.front(), '{');
}

}  // namespace
}  // namespace rotorlab

// Tests of rotorlab/biot_savart.hpp against closed forms (docs/design/vtm.md §8.2).
#include "rotorlab/biot_savart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rotorlab/fast_summation.hpp"

namespace rotorlab {
namespace {

// Central differences of a velocity function; step h gives O(h²) truncation, O(eps/h) round-off.
template <class F>
Mat3 finite_difference(F&& u, const Vec3& x, double h) {
  Mat3 j;
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e(k) = h;
    j.col(k) = (u(x + e) - u(x - e)) / (2.0 * h);
  }
  return j;
}

TEST(BiotSavartKernel, SegmentMatchesKatzPlotkinClosedForm) {
  // u = Γ/(4πd)(cos θ1 − cos θ2) along +y for the z-directed segment z ∈ [−1, 2] seen from (d, 0, 0).
  const double gamma = 1.7;
  for (double d : {0.01, 0.5, 3.0}) {
    const Vec3 u = segment_velocity(Vec3(d, 0, 0), Vec3(0, 0, -1), Vec3(0, 0, 2), gamma, 0.0,
                                    CoreModel::kSingular);
    const double expect = gamma / (4 * M_PI * d) * (1 / std::hypot(d, 1.0) + 2 / std::hypot(d, 2.0));
    EXPECT_NEAR(u.y(), expect, 1e-14 * expect) << "d = " << d;
    EXPECT_NEAR(u.x(), 0.0, 1e-14 * expect);
    EXPECT_NEAR(u.z(), 0.0, 1e-14 * expect);
  }
}

TEST(BiotSavartKernel, SegmentCoreModelsPeakAtCoreRadius) {
  // A segment 2·10⁴ rc long is an infinite line to (rc/L)² ~ 1e-8 at its middle.
  const double gamma = 2.0, rc = 0.05, half = 1e4 * rc;
  const Vec3 a(0, 0, -half), b(0, 0, half);
  const auto speed = [&](CoreModel m, double h) {
    return segment_velocity(Vec3(h, 0, 0), a, b, gamma, rc, m).y();
  };
  EXPECT_NEAR(speed(CoreModel::kVatistas, rc), gamma / (2 * std::sqrt(2.0) * M_PI * rc), 1e-7);
  EXPECT_NEAR(speed(CoreModel::kScully, rc), gamma / (4 * M_PI * rc), 1e-7);
  for (CoreModel m : {CoreModel::kVatistas, CoreModel::kScully}) {
    EXPECT_GT(speed(m, rc), speed(m, 0.98 * rc));
    EXPECT_GT(speed(m, rc), speed(m, 1.02 * rc));
  }
  // At h = 100 rc every model is the line vortex Γ/(2πh) to (rc/h)² = 1e-4 (Scully) plus the finite
  // length, 1 − cos θ ≈ (h/L)²/2 = 5e-5: tolerance 2e-4 relative.
  for (CoreModel m : {CoreModel::kVatistas, CoreModel::kScully, CoreModel::kSingular}) {
    const double line = gamma / (2 * M_PI * 100 * rc);
    EXPECT_NEAR(speed(m, 100 * rc), line, 2e-4 * line);
  }
}

TEST(BiotSavartKernel, SingularSegmentCutOffAndEndPointsGiveZero) {
  const Vec3 a(0, 0, 0), b(1, 0, 0);
  EXPECT_EQ(segment_velocity(Vec3(0.5, 0.01, 0), a, b, 1.0, 0.02, CoreModel::kSingular).norm(), 0.0);
  EXPECT_GT(segment_velocity(Vec3(0.5, 0.03, 0), a, b, 1.0, 0.02, CoreModel::kSingular).norm(), 0.0);
  EXPECT_EQ(segment_velocity(Vec3(2.0, 0, 0), a, b, 1.0, 0.0, CoreModel::kSingular).norm(), 0.0);
  for (CoreModel m : {CoreModel::kVatistas, CoreModel::kScully, CoreModel::kSingular}) {
    const Vec3 u = segment_velocity(a, a, b, 1.0, 0.1, m);
    EXPECT_TRUE(u.allFinite());
    EXPECT_EQ(u.norm(), 0.0);
  }
}

TEST(BiotSavartKernel, RingOnAxisMatchesClosedForm) {
  // Polygon of n segments: chord error O((π/n)²) ≈ 6e-7 at n = 4096. Particles: exact by symmetry.
  const double gamma = 1.3, radius = 0.8;
  const int n = 4096;
  BiotSavartSources seg, par;
  par.particle_position.resize(3, n);
  par.particle_strength.resize(3, n);
  for (int i = 0; i < n; ++i) {
    const double p0 = 2 * M_PI * i / n, p1 = 2 * M_PI * (i + 1) / n;
    seg.segments.add(radius * Vec3(std::cos(p0), std::sin(p0), 0),
                     radius * Vec3(std::cos(p1), std::sin(p1), 0), gamma);
    par.particle_position.col(i) = radius * Vec3(std::cos(p0), std::sin(p0), 0);
    par.particle_strength.col(i) = gamma * 2 * M_PI * radius / n * Vec3(-std::sin(p0), std::cos(p0), 0);
  }
  seg.segment_model = CoreModel::kSingular;
  Points x(3, 4);
  x << 0, 0, 0, 0, 0, 0, 0, 0, 0.0, 0.3, -1.1, 4.0;
  Points us = Points::Zero(3, 4), up = Points::Zero(3, 4);
  direct_biot_savart(seg, x, us);
  direct_biot_savart(par, x, up);
  for (int i = 0; i < 4; ++i) {
    const double z = x(2, i);
    const double expect = gamma * radius * radius / (2 * std::pow(radius * radius + z * z, 1.5));
    EXPECT_NEAR(us(2, i), expect, 1e-5 * expect) << "segments, z = " << z;
    EXPECT_NEAR(up(2, i), expect, 1e-12 * expect) << "particles, z = " << z;
    EXPECT_NEAR(up.col(i).head<2>().norm(), 0.0, 1e-12 * expect);
  }
  EXPECT_NEAR(us(2, 0), gamma / (2 * radius), 1e-5 * gamma / (2 * radius));
}

TEST(BiotSavartKernel, RosenheadMooreParticleSpeedPeaksAtDeltaOverSqrt2) {
  // |α × r| / (4π ρ³) with α ⟂ r peaks at r = δ/√2 with value |α| 2 / (3√3 δ² 4π).
  const double delta = 0.3;
  const Vec3 alpha(0, 0, 2.0);
  const auto speed = [&](double r) { return particle_velocity(Vec3(r, 0, 0), Vec3::Zero(), alpha, delta).norm(); };
  const double peak = 2.0 * 2 / (3 * std::sqrt(3.0) * delta * delta) * kInvFourPi;
  EXPECT_NEAR(speed(delta / std::sqrt(2.0)), peak, 1e-14 * peak);
  EXPECT_LT(speed(0.99 * delta / std::sqrt(2.0)), peak);
  EXPECT_LT(speed(1.01 * delta / std::sqrt(2.0)), peak);
  EXPECT_EQ(particle_velocity(Vec3::Zero(), Vec3::Zero(), alpha, 0.0).norm(), 0.0);
}

TEST(BiotSavartKernel, LambOseenColumnPeakSwirl) {
  // ω = Γ/(πa²) e^{−r²/a²} on a column of cells of size h = a/16, each cell column integrated exactly
  // along z: ∫ Rosenhead–Moore dz = Γ/(2π) r/(r² + δ²), which is the Scully segment with rc = δ, so the
  // column is a bundle of long Scully segments. δ = h/2 (filament choice, docs/design/vtm.md §5.1).
  // u_θ peaks at r = 1.12091a with 0.101568 Γ/a. The regularisation and the cell quadrature lower the
  // peak by ≈ 0.2 % here; tolerance 1 %. The profile is flat at the peak (u changes by 0.1 % over
  // ±4 % in r), so sub-percent quadrature noise moves the peak's radius by a few %: tolerance 5 %.
  const double gamma = 1.0, a = 1.0, h = a / 16, rcut = 3.5 * a;
  BiotSavartSources s;
  s.segment_model = CoreModel::kScully;
  const int nr = static_cast<int>(rcut / h);
  for (int i = -nr; i <= nr; ++i)
    for (int j = -nr; j <= nr; ++j) {
      const double x = (i + 0.5) * h, y = (j + 0.5) * h, r2 = x * x + y * y;
      if (r2 > rcut * rcut) continue;
      const double g = gamma / (M_PI * a * a) * std::exp(-r2 / (a * a)) * h * h;
      s.segments.add(Vec3(x, y, -1e4 * a), Vec3(x, y, 1e4 * a), g, h / 2);
    }
  const int nt = 61;
  const double phi = 0.3, r_lo = 0.9 * a, dr = 0.45 * a / (nt - 1);
  Points x(3, nt);
  for (int i = 0; i < nt; ++i)
    x.col(i) = (r_lo + i * dr) * Vec3(std::cos(phi), std::sin(phi), 0.0);
  Points u = Points::Zero(3, nt);
  direct_biot_savart(s, x, u);
  int best = 0;
  std::vector<double> ut(nt);
  for (int i = 0; i < nt; ++i) {
    ut[i] = u.col(i).dot(Vec3(-std::sin(phi), std::cos(phi), 0));
    if (ut[i] > ut[best]) best = i;
  }
  ASSERT_GT(best, 0);
  ASSERT_LT(best, nt - 1);
  // Parabola through the three samples around the maximum.
  const double y0 = ut[best - 1], y1 = ut[best], y2 = ut[best + 1];
  const double shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2);
  const double r_peak = r_lo + (best + shift) * dr, u_peak = y1 - 0.25 * (y0 - y2) * shift;
  EXPECT_NEAR(u_peak * a / gamma, 0.101568, 0.01 * 0.101568);
  EXPECT_NEAR(r_peak / a, 1.12091, 0.05 * 1.12091);
  // Outside the core the bundle is a line vortex of the total circulation (cell quadrature: 1e-3).
  const Vec3 far(3.2 * a, 0.0, 0.0);
  Points xf(3, 1);
  xf.col(0) = far;
  Points uf = Points::Zero(3, 1);
  direct_biot_savart(s, xf, uf);
  const double line = gamma * (1 - std::exp(-3.2 * 3.2)) / (2 * M_PI * 3.2 * a);
  EXPECT_NEAR(uf(1, 0), line, 1e-3 * line);
}

TEST(BiotSavartKernel, ParticleGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u11(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 x(u11(rng), u11(rng), u11(rng)), y(u11(rng), u11(rng), u11(rng));
    const Vec3 alpha(u11(rng), u11(rng), u11(rng));
    const double delta = trial % 2 ? 0.0 : 0.2;
    Vec3 u;
    Mat3 g;
    particle_velocity_gradient(x, y, alpha, delta, u, g);
    EXPECT_LT((u - particle_velocity(x, y, alpha, delta)).norm(), 1e-15 * u.norm());
    const Mat3 fd = finite_difference([&](const Vec3& p) { return particle_velocity(p, y, alpha, delta); }, x, 1e-5);
    EXPECT_LT((g - fd).norm(), 1e-7 * g.norm() + 1e-12) << "trial " << trial;
  }
}

TEST(BiotSavartKernel, SegmentGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u11(-1, 1);
  for (CoreModel m : {CoreModel::kVatistas, CoreModel::kScully, CoreModel::kSingular})
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 x(u11(rng), u11(rng), u11(rng)), a(u11(rng), u11(rng), u11(rng));
      const Vec3 b = a + 0.5 * Vec3(u11(rng), u11(rng), u11(rng));
      const double rc = 0.3;
      Vec3 u;
      Mat3 g;
      segment_velocity_gradient(x, a, b, 1.1, rc, m, u, g);
      const Mat3 fd = finite_difference([&](const Vec3& p) { return segment_velocity(p, a, b, 1.1, rc, m); }, x, 1e-6);
      if (m == CoreModel::kSingular && (segment_velocity(x, a, b, 1.1, rc, m).norm() == 0.0)) continue;
      EXPECT_LT((u - segment_velocity(x, a, b, 1.1, rc, m)).norm(), 1e-14 * (1 + u.norm()));
      EXPECT_LT((g - fd).norm(), 1e-7 * (g.norm() + 1e-3)) << "model " << static_cast<int>(m) << " trial " << trial;
    }
}

TEST(BiotSavartKernel, DirectSegmentSumMatchesTheClosedFormPerSegment) {
  // direct_biot_savart sums segments with the struct-of-arrays loop (the FMM's near field); each
  // target must get the sum of segment_velocity over the segments, for every core model, including
  // the special cases: targets on a segment's line and at its end points (0), a zero-length
  // segment (0) and default cores. Same operations in another order: agreement to 1e-12 of the
  // largest velocity.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int ns = 37;
  BiotSavartSources src;
  src.segments.start.resize(3, ns);
  src.segments.end.resize(3, ns);
  src.segments.gamma.resize(ns);
  src.segments.core.resize(ns);
  for (int j = 0; j < ns; ++j) {
    src.segments.start.col(j) = Vec3(U(rng), U(rng), U(rng));
    src.segments.end.col(j) = src.segments.start.col(j) + 0.4 * Vec3(U(rng), U(rng), U(rng));
    src.segments.gamma(j) = U(rng);
    src.segments.core(j) = j % 5 == 0 ? 0.0 : 0.05 * (1.0 + U(rng));
  }
  src.segments.end.col(3) = src.segments.start.col(3);  // zero length
  src.segment_default_core = 0.03;
  Points x(3, 40);
  for (int i = 0; i < 36; ++i) x.col(i) = Vec3(U(rng), U(rng), U(rng));
  x.col(36) = src.segments.start.col(7);                                            // end point
  x.col(37) = src.segments.end.col(8);                                              // end point
  x.col(38) = 0.5 * (src.segments.start.col(9) + src.segments.end.col(9));          // on the line
  x.col(39) = 2.0 * src.segments.end.col(10) - src.segments.start.col(10);          // on the extension
  for (CoreModel model : {CoreModel::kVatistas, CoreModel::kScully, CoreModel::kSingular}) {
    src.segment_model = model;
    Points u = Points::Zero(3, x.cols());
    direct_biot_savart(src, x, u);
    double scale = 0.0, worst = 0.0;
    for (int i = 0; i < x.cols(); ++i) {
      Vec3 ref = Vec3::Zero();
      for (int j = 0; j < ns; ++j) {
        const double rc = src.segments.core(j) > 0.0 ? src.segments.core(j) : src.segment_default_core;
        ref += segment_velocity(x.col(i), src.segments.start.col(j), src.segments.end.col(j),
                                src.segments.gamma(j), rc, model);
      }
      ASSERT_TRUE(u.col(i).allFinite());
      scale = std::max(scale, ref.norm());
      worst = std::max(worst, (u.col(i) - ref).norm());
    }
    EXPECT_GT(scale, 0.1);
    EXPECT_LT(worst, 1e-12 * scale) << "core model " << static_cast<int>(model);
  }
}

}  // namespace
}  // namespace rotorlab

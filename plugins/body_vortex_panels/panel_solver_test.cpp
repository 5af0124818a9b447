// panel_solver_test.cpp — the vortex-ring panel method against closed-form potential flows.
#include "geometry.hpp"
#include "panel_solver.hpp"

#include <rotorlab/conventions.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace rotorlab::panels {
namespace {

SolverOptions options(const Vec3& vinf, SurfaceVelocity sv = SurfaceVelocity::InteriorCorrected) {
  SolverOptions o;
  o.freestream = vinf;
  o.wake_direction = vinf.normalized();
  o.density = 1.0;
  o.surface_velocity = sv;
  return o;
}

Points uniform(const PanelSolver& s, const Vec3& v) {
  Points on(3, s.size());
  on.colwise() = v;
  return on;
}

/// Max |C_p − (1 − 9/4 sin²θ)| over the panels of a unit sphere in a unit stream along x.
double sphere_error(int n_axial, int n_around, SurfaceVelocity sv, double* worst_cp = nullptr) {
  const Vec3 v(1, 0, 0);
  PanelSolver s(make_sphere(1.0, n_axial, n_around), options(v, sv));
  s.solve(uniform(s, v), 0.0);
  double err = 0;
  for (int i = 0; i < s.size(); ++i) {
    const Vec3 x = s.geometry().centroid.col(i).normalized();
    const double sin2 = 1.0 - x.x() * x.x();
    const double exact = 1.0 - 2.25 * sin2, cp = s.pressure()(i) / 0.5;
    err = std::max(err, std::abs(cp - exact));
  }
  if (worst_cp) *worst_cp = s.leak();
  return err;
}

TEST(VortexPanels, SpherePressureWithinTwoHundredthsAt2000Panels) {
  // 40 × 48 = 1920 panels (poles are triangles). Requirement (issue 6): max |ΔC_p| ≤ 0.02;
  // measured 0.008 with the interior-corrected surface velocity (0.013 on 32 × 64).
  double leak = 0;
  const double e = sphere_error(40, 48, SurfaceVelocity::InteriorCorrected, &leak);
  RecordProperty("max_cp_error", std::to_string(e));
  EXPECT_LE(e, 0.02);
  EXPECT_LT(leak, 1e-6);  // divergence-free onset: the bordered leak unknown stays ~0
}

TEST(VortexPanels, SpherePressureConvergesWithPanelCount) {
  // Halving the panel size reduces the maximum error about 3× (measured 0.051 → 0.015 for
  // 16×32 → 32×64; between first and second order); require at least 2×.
  const double e1 = sphere_error(8, 16, SurfaceVelocity::InteriorCorrected);
  const double e2 = sphere_error(16, 32, SurfaceVelocity::InteriorCorrected);
  const double e3 = sphere_error(32, 64, SurfaceVelocity::InteriorCorrected);
  EXPECT_GT(e1 / e2, 2.0);
  EXPECT_GT(e2 / e3, 2.0);
}

TEST(VortexPanels, SheetJumpAloneIsFirstOrder) {
  // Without the interior probe the discrete interior flow (a few % of V∞) is not removed:
  // 0.025 on 32 × 64, converging at first order (0.048 on 16 × 32). Documented, gated loosely.
  const double e2 = sphere_error(16, 32, SurfaceVelocity::SheetJump);
  const double e3 = sphere_error(32, 64, SurfaceVelocity::SheetJump);
  EXPECT_LE(e3, 0.03);
  EXPECT_GT(e2 / e3, 1.6);
}

TEST(VortexPanels, ProlateSpheroidMatchesExactSurfacePressure) {
  // a/b = 6 (shared/data/README.md §5.4): k = 0.04518, C_p,min = −0.0924 at the equator.
  const double a = 3.0, b = 0.5, e = std::sqrt(1 - b * b / (a * a));
  const double a0 = 2 * (1 - e * e) / (e * e * e) * (0.5 * std::log((1 + e) / (1 - e)) - e);
  const double k = a0 / (2 - a0);
  EXPECT_NEAR(k, 0.04518, 1e-4);
  const Vec3 v(1, 0, 0);
  PanelSolver s(make_spheroid(a, b, 48, 40), options(v));
  s.solve(uniform(s, v), 0.0);
  double err = 0, err_pole = 0;
  for (int i = 0; i < s.size(); ++i) {
    const Vec3 c = s.geometry().centroid.col(i);
    const double xb = std::clamp(c.x() / a, -1.0, 1.0);
    const double q = (1 + k) * std::sqrt((1 - xb * xb) / (1 - e * e * xb * xb));
    const double d = std::abs(s.pressure()(i) / 0.5 - (1 - q * q));
    (std::abs(xb) < 0.99 ? err : err_pole) = std::max(std::abs(xb) < 0.99 ? err : err_pole, d);
  }
  // Measured: 0.008 for |x/a| < 0.99, 0.06 on the pole triangles (one-sided gradient at the
  // stagnation point, C_p ≈ 0.9). Gates 0.015 and 0.08.
  EXPECT_LE(err, 0.015);
  EXPECT_LE(err_pole, 0.08);
}

TEST(VortexPanels, SymmetricBodyAtZeroIncidenceHasNoLift) {
  // The ROBIN body is symmetric in y only, the spheroid in y and z: both give zero side force,
  // the spheroid zero lift, within 1e-6 of the dynamic pressure × frontal area.
  const Vec3 v(1, 0, 0);
  PanelSolver s(make_spheroid(3.0, 0.5, 24, 24), options(v));
  s.solve(uniform(s, v), 0.0);
  const double q_s = 0.5 * kPi * 0.25;
  EXPECT_NEAR(s.force().z() / q_s, 0.0, 1e-6);
  EXPECT_NEAR(s.force().y() / q_s, 0.0, 1e-6);
}

TEST(VortexPanels, AcceleratingStreamGivesAddedMassForce) {
  // Sphere in a uniformly accelerating onset U(t) = U0 + a t: the unsteady Bernoulli term must
  // give F = (1 + k) ρ V a = 2π ρ R³ a (Froude–Krylov + added mass, k = ½); the quasi-steady
  // part is fore–aft symmetric and gives no drag. Gate 2 %: panel-area error of the sphere.
  const double R = 1.0, U0 = 1.0, acc = 0.5, dt = 0.1;
  const Vec3 v(U0, 0, 0);
  PanelSolver s(make_sphere(R, 24, 48), options(v));
  for (int n = 0; n < 3; ++n) s.solve(uniform(s, Vec3(U0 + acc * n * dt, 0, 0)), dt);
  const double exact = 2 * kPi * R * R * R * acc;  // ρ = 1
  EXPECT_NEAR(s.force().x() / exact, 1.0, 0.02);
  EXPECT_NEAR(s.force().z() / exact, 0.0, 1e-6);
}

}  // namespace
}  // namespace rotorlab::panels

namespace rotorlab::panels {
// The induced velocity at many points (a VTM grid) comes from the kernel's fast summation over the
// panel edges; it equals the direct edge sum (small batches) within the fast method's relative L2
// tolerance kFastTolerance = 1e-5. A spheroid at incidence (so that every edge carries strength),
// 4096 points around and near it.
TEST(VortexPanels, FastEdgeSumMatchesTheDirectSum) {
  const Vec3 v(1, 0, 0.2);
  PanelSolver s(make_spheroid(2.0, 0.5, 32, 32), options(v));
  s.solve(uniform(s, v), 0.0);
  Points x(3, 4096);
  unsigned state = 12345;
  const auto rnd = [&]() { state = state * 1664525u + 1013904223u; return (state >> 8) / 16777216.0 * 2.0 - 1.0; };
  for (Eigen::Index i = 0; i < x.cols(); ++i) x.col(i) = Vec3(3.0 * rnd(), 1.2 * rnd(), 1.2 * rnd());
  Points fast = Points::Zero(3, x.cols()), direct = Points::Zero(3, x.cols());
  ASSERT_GE(static_cast<double>(x.cols()) * 32 * 32 * 2, 2e6);
  s.add_induced_velocity(x, fast);
  for (Eigen::Index i = 0; i < x.cols(); i += 128)
    s.add_induced_velocity(x.middleCols(i, 128), direct.middleCols(i, 128));
  const double err = (fast - direct).norm() / direct.norm();
  std::printf("fast edge sum: relative L2 error %.2e\n", err);
  EXPECT_LT(err, 1e-5);
  EXPECT_GT(direct.norm(), 1e-3 * std::sqrt(static_cast<double>(x.cols())));
}
}  // namespace rotorlab::panels

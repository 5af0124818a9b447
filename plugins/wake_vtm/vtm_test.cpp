// Tests of the VTM wake (plugin wake_vtm): the WAF operator against the reference diffusion table of
// shared/design/vtm.md §8.5, exact deposition, conservation of Σ ω h³ under transport, and the
// self-induced speed of a Gaussian-core vortex ring against Saffman's formula (§8.3).
#include "vtm_wake.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/testing/null_services.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <vector>

using namespace rotorlab;

namespace {

Params params(const std::map<std::string, ParamValue>& over = {}) {
  Params p("wake", {});
  const ParamSchema schema = VorticityTransportWake::schema();
  for (const auto& s : schema.specs())
    if (s.default_value) p.set(s.name, *s.default_value, {});
  for (const auto& [k, v] : over) p.set(k, v, {});
  return p;
}

// A wake that loses no vorticity (no deletion, activation threshold or flush, no far limit) with
// cell size h and any further keys.
Params lossless(double h, std::map<std::string, ParamValue> over = {}) {
  over.insert({{"cell_size", h}, {"deletion", 0.0}, {"activation", 0.0}, {"flush", 0.0},
               {"max_distance_radii", 100.0}});
  return params(over);
}

// 2-D periodic scalar advection with the plugin's 1-D WAF flux, Strang-alternated XY / YX sweeps:
// a Lamb–Oseen core q = exp(−r²/a²), as cell averages, carried 100 cells along its path (|U| T =
// 100 h) at the CFL number `cfl` of the faster axis; returns (peak ratio, ν_eff/(U h)) where a²
// grows as a² + 4 ν t (second moment, isotropic equivalent). These are the conventions of the
// note's reference experiment, which its text leaves open: with the core point-sampled at cell
// centres, or with the diagonal carried 100 cells per axis, rows of the table are missed by up to
// 0.07 in the peak.
std::pair<double, double> advect_2d(double a_over_h, bool diagonal, double cfl, vtm::Limiter lim) {
  const int N = 128;
  std::vector<double> q(N * N), t(N * N);
  auto at = [&](std::vector<double>& v, int i, int j) -> double& { return v[((i + N) % N) + N * ((j + N) % N)]; };
  const double c0 = N / 2.0;
  auto moments = [&](const std::vector<double>& v, double& peak, double& a2) {
    double m = 0, mx = 0, my = 0;
    peak = 0;
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) {
        const double w = v[i + N * j];
        m += w; mx += w * i; my += w * j;
        peak = std::max(peak, w);
      }
    mx /= m; my /= m;
    double s = 0;
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) {
        double dx = i - mx, dy = j - my;
        dx -= N * std::round(dx / N);
        dy -= N * std::round(dy / N);
        s += v[i + N * j] * (dx * dx + dy * dy);
      }
    a2 = s / m;  // = a² for a Gaussian exp(−r²/a²) (second moment a²/2 per axis)
  };
  // cell average of exp(−x²/a²) over [i, i + 1] is (√π a/2)(erf((i + 1 − c0)/a) − erf((i − c0)/a))
  std::vector<double> g(N);
  for (int i = 0; i < N; ++i)
    g[i] = 0.5 * std::sqrt(kPi) * a_over_h * (std::erf((i + 1 - c0) / a_over_h) - std::erf((i - c0) / a_over_h));
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) q[i + N * j] = g[i] * g[j];
  double p0, a20;
  moments(q, p0, a20);
  const double ux = diagonal ? std::sqrt(0.5) : 1.0, uy = diagonal ? std::sqrt(0.5) : 0.0;
  const double umax = std::max(ux, uy), dt = cfl / umax;  // h = 1
  const int steps = static_cast<int>(std::round(100.0 / (std::hypot(ux, uy) * dt)));
  auto sweep = [&](int axis, double u) {
    if (u == 0.0) return;
    const double c = u * dt;
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) {
        auto Q = [&](int k) { return axis == 0 ? at(q, i + k, j) : at(q, i, j + k); };
        const double fp = vtm::waf_flux(Q(-1), Q(0), Q(1), Q(2), u, c, lim);
        const double fm = vtm::waf_flux(Q(-2), Q(-1), Q(0), Q(1), u, c, lim);
        at(t, i, j) = Q(0) - dt * (fp - fm);
      }
    q.swap(t);
  };
  for (int n = 0; n < steps; ++n) {
    if (n % 2 == 0) { sweep(0, ux); sweep(1, uy); } else { sweep(1, uy); sweep(0, ux); }
  }
  double p1, a21;
  moments(q, p1, a21);
  const double T = steps * dt, U = std::hypot(ux, uy);
  return {p1 / p0, (a21 - a20) / (4.0 * T) / U};
}

}  // namespace

// shared/design/vtm.md §8.5 [M]: WAF-Superbee, 128² periodic grid, 100 cells of travel, all eight
// rows of the table at the note's regression band, ±0.005 on the peak ratio and on ν_eff (U h).
TEST(VtmOperator, WafSuperbeeMatchesTheReferenceDiffusionTable) {
  struct Row { double a; bool diag; double cfl; double peak, nu; };
  const Row rows[] = {{2, false, 0.5, 0.596, 0.006}, {2, false, 0.9, 0.800, 0.002}, {2, true, 0.5, 0.404, 0.009},
                      {2, true, 0.9, 0.696, 0.002},  {4, false, 0.5, 0.869, -0.002}, {4, false, 0.9, 0.944, -0.002},
                      {4, true, 0.5, 0.780, -0.005}, {4, true, 0.9, 0.912, -0.003}};
  for (const Row& r : rows) {
    const auto [peak, nu] = advect_2d(r.a, r.diag, r.cfl, vtm::Limiter::Superbee);
    std::printf("a/h %g %s cfl %.1f: peak %.4f (ref %.3f) nu %.4f (ref %.3f)\n", r.a, r.diag ? "diag" : "axis",
                r.cfl, peak, r.peak, nu, r.nu);
    EXPECT_NEAR(peak, r.peak, 0.005) << "a/h " << r.a << (r.diag ? " diag" : " axis") << " cfl " << r.cfl;
    EXPECT_NEAR(nu, r.nu, 0.005) << "a/h " << r.a << (r.diag ? " diag" : " axis") << " cfl " << r.cfl;
  }
  // First-order upwind: modified equation ν = (U h / 2)(1 − c) per axis → 0.125 isotropic at c = 0.5;
  // the table's upwind peak 0.211 at the same band.
  const auto [pu, nuu] = advect_2d(2, false, 0.5, vtm::Limiter::Upwind);
  std::printf("upwind a/h 2 axis cfl 0.5: peak %.4f (ref 0.211) nu %.4f (ref 0.125)\n", pu, nuu);
  EXPECT_NEAR(nuu, 0.125, 0.005);
  EXPECT_NEAR(pu, 0.211, 0.005);
}

// Deposition is exact for Σ ω h³ = Σ Γ (b − a), whatever the segment crosses.
TEST(VtmGrid, DepositionIsExactForTheVorticityVector) {
  vtm::Grid g(0.1, Vec3(0.013, -0.02, 0.007));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec3 expect = Vec3::Zero();
  for (int k = 0; k < 200; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng)), b = a + 0.7 * Vec3(u(rng), u(rng), u(rng));
    const double gam = u(rng);
    g.deposit(a, b, gam);
    expect += gam * (b - a);
  }
  EXPECT_LT((g.total() - expect).norm(), 1e-12 * expect.norm());
}

// Deletion reports what left both ways: a closed square vortex loop (Γ = 1, side 0.4) deposited
// beyond max_distance is deleted whole; its Σ ω h³ is zero (a closed loop), and Σ |ω| h³ deleted
// equals what the cells held, to round-off.
TEST(VtmGrid, DeletionCountsTheMagnitudeOfWhatLeaves) {
  vtm::Grid g(0.1, Vec3(0.013, -0.02, 0.007));
  const Vec3 c(5.0, 0.0, 0.0), p[4] = {c + Vec3(0, -0.2, -0.2), c + Vec3(0, 0.2, -0.2), c + Vec3(0, 0.2, 0.2),
                                     c + Vec3(0, -0.2, 0.2)};
  for (int k = 0; k < 4; ++k) g.deposit(p[k], p[(k + 1) % 4], 1.0);
  double held = 0.0;
  for (const auto& b : g.block_list())
    for (int i = 0; i < vtm::kB3; ++i) held += Vec3(b.w[0][i], b.w[1][i], b.w[2][i]).norm() * 1e-3;
  ASSERT_GT(held, 1.0);  // at least the loop's length × Γ, smeared over cells
  double gone = 0.0;
  const Vec3 vec = g.adapt(1e-6, 1e-7, Vec3::Zero(), 2.0, -1.0, &gone);
  EXPECT_EQ(g.block_list().size(), 0u);
  EXPECT_LT(vec.norm(), 1e-12 * held);
  EXPECT_NEAR(gone, held, 1e-12 * held);
}

// Area-weighted deposition keeps Σ ω h³ and also the first moment Σ x_c ⊗ ω_c h³ = Σ Γ ∫ x ⊗ dl
// (= Γ ½(a + b) ⊗ (b − a) per segment): the vorticity stays centred where it was released. The
// cell deposition moves each piece to its cell centre, so its first moment is off by up to
// h/2 · |Σ Γ (b − a)|; measured below as a check that the test can tell the two apart.
TEST(VtmGrid, AreaWeightedDepositionKeepsTheVorticityCentroid) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<Vec3, 2>> seg;
  std::vector<double> gam;
  for (int k = 0; k < 200; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng));
    seg.push_back({a, a + 0.3 * Vec3(u(rng), u(rng), u(rng))});
    gam.push_back(u(rng));
  }
  Eigen::Matrix3d expect = Eigen::Matrix3d::Zero();
  Vec3 total = Vec3::Zero();
  for (std::size_t k = 0; k < seg.size(); ++k) {
    expect += gam[k] * 0.5 * (seg[k][0] + seg[k][1]) * (seg[k][1] - seg[k][0]).transpose();
    total += gam[k] * (seg[k][1] - seg[k][0]);
  }
  const auto moment = [&](vtm::Deposition d) {
    vtm::Grid g(0.1, Vec3(0.013, -0.02, 0.007));
    g.set_deposition(d);
    for (std::size_t k = 0; k < seg.size(); ++k) g.deposit(seg[k][0], seg[k][1], gam[k]);
    EXPECT_LT((g.total() - total).norm(), 1e-12 * total.norm());
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    const double vol = std::pow(g.h(), 3);
    for (const auto& b : g.block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        m += g.centre(b, c) * Vec3(b.w[0][c], b.w[1][c], b.w[2][c]).transpose() * vol;
    return (m - expect).norm() / expect.norm();
  };
  const double aw = moment(vtm::Deposition::AreaWeighted), cell = moment(vtm::Deposition::Cell);
  std::printf("first-moment error: area_weighted %.2e, cell %.2e\n", aw, cell);
  EXPECT_LT(aw, 1e-12);
  EXPECT_GT(cell, 1e-3);
}

namespace {
// Gaussian-core vortex ring of radius R, circulation Γ, core a, axis z through c:
// ω_θ = Γ/(π a²) exp(−s²/a²), s the distance from the core circle.
void add_ring(vtm::Grid& g, double R, double a, double gamma, const Vec3& c) {
  // Sampled at cell centres (faces on multiples of h about c), out to s = 3.5a (exp(−12.25)).
  const double h = g.h(), ext = R + 3.5 * a;
  const int n = static_cast<int>(std::ceil(ext / h)), nz = static_cast<int>(std::ceil(3.5 * a / h));
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j)
      for (int k = -nz; k < nz; ++k) {
        const Vec3 p = c + h * Vec3(i + 0.5, j + 0.5, k + 0.5);
        const double rho = std::hypot(p.x() - c.x(), p.y() - c.y());
        const double s2 = (rho - R) * (rho - R) + (p.z() - c.z()) * (p.z() - c.z());
        if (s2 > 12.25 * a * a) continue;
        const Vec3 et(-(p.y() - c.y()) / rho, (p.x() - c.x()) / rho, 0.0);
        g.add(p, gamma / (kPi * a * a) * std::exp(-s2 / (a * a)) * et);
      }
}
// Saffman's ring position: z weighted by (x × ω)_z = r ω_θ, the axial impulse density (the
// centroid of |ω| moves at a different speed: stretching changes |ω| across the core).
double centroid_z(const vtm::Grid& g) {
  double m = 0, mz = 0;
  for (const auto& b : g.block_list())
    for (int c = 0; c < vtm::kB3; ++c) {
      const Vec3 q = g.centre(b, c);
      const double w = q.x() * b.w[1][c] - q.y() * b.w[0][c];
      m += w;
      mz += w * q.z();
    }
  return mz / m;
}
}  // namespace

// Transport in flux form conserves Σ ω h³ to rounding (shared/design/vtm.md §8.1: ≤ 1e-12 Σ|ω|h³ per
// step); no cell is deleted here (deletion 0, large max_distance).
// Both transport forms: the flux form keeps Σ ω h³ by itself; the advective form's stretching step
// changes it by exactly what stretched() reports, which is not zero here (the cells' own velocity
// is not uniform).
class VtmForm : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(TransportForms, VtmForm, ::testing::Values("flux", "advective"));
TEST_P(VtmForm, TransportConservesTotalVorticity) {
  test_support::NullServices ns;
  VorticityTransportWake w(lossless(0.1, {{"transport_form", GetParam()}}), ns);
  Scene scene;
  scene.basis.radius = 1.0;
  w.initialize(scene);
  // An off-centre ring tilted by a crossflow: net zero total, so also add a straight segment pair.
  add_ring(w.grid(), 0.6, 0.2, 1.0, Vec3(0.05, -0.03, 0.0));
  w.grid().deposit(Vec3(-0.5, 0.3, 0.4), Vec3(0.6, 0.3, 0.45), 0.7);
  const Vec3 t0 = w.grid().total();
  double mag = 0;
  for (const auto& b : w.grid().block_list())
    for (int c = 0; c < vtm::kB3; ++c) mag += std::abs(b.w[0][c]) + std::abs(b.w[1][c]) + std::abs(b.w[2][c]);
  mag *= std::pow(0.1, 3);
  const ExternalVelocity uinf = [](PointsIn p, PointsOut out) { out.colwise() += Vec3(0.3, -0.1, 0.2); };
  for (int n = 0; n < 6; ++n) w.transport(0.05, uinf);
  EXPECT_LT((w.grid().total() - w.stretched() - t0).norm(), 6 * 1e-12 * mag) << (w.grid().total() - t0).transpose();
  EXPECT_EQ(w.deleted().norm(), 0.0);
  if (GetParam() == "flux") {
    EXPECT_EQ(w.stretched().norm(), 0.0);
  } else {
    EXPECT_GT(w.stretched().norm(), 1e-9 * mag);
  }
}

// Saffman (1970) / Kelvin: a thin ring of Gaussian core moves at U = Γ/(4πR)(ln(8R/a) − β) with
// β = (1 + ln 2 − γ_E)/2 = 0.557966 (shared/design/vtm.md §8.3). The design note expects
// |U/U_th − 1| < 5 % at a/h = 3. CI: R = 1, a = 0.15, h = 0.05, one radius of travel.
// Full (ROTORLAB_LONG=1): a = 0.1, h = 1/30, 2R of travel. Both transport forms; the ledger (held +
// flushed + out − stretched = initial Σ ω h³) closes in both.
namespace {
double abs_sum(const VorticityTransportWake& w);
}  // namespace
class VtmRing : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(TransportForms, VtmRing, ::testing::Values("flux", "advective"));
TEST_P(VtmRing, GaussianRingMovesAtSaffmansSpeed) {
  const bool full = std::getenv("ROTORLAB_LONG") != nullptr;
  const double R = 1.0, a = full ? 0.1 : 0.15, h = full ? 1.0 / 30.0 : 0.05, gamma = 1.0;
  const double beta = 0.5 * (1.0 + std::log(2.0) - 0.5772156649015329);
  const double U = gamma / (4 * kPi * R) * (std::log(8 * R / a) - beta);
  test_support::NullServices ns;
  VorticityTransportWake w(
      params({{"cell_size", h}, {"max_distance_radii", 100.0}, {"fast_tolerance", 1e-3}, {"transport_form", GetParam()}}), ns);
  Scene scene;
  scene.basis.radius = R;
  w.initialize(scene);
  add_ring(w.grid(), R, a, gamma, Vec3::Zero());
  const double z0 = centroid_z(w.grid()), abs0 = abs_sum(w);
  const Vec3 t0 = w.grid().total();
  if (std::getenv("VTM_TRACE")) std::fprintf(stderr, "z0 %.6f total %.3e %.3e %.3e\n", z0, w.grid().total().x(), w.grid().total().y(), w.grid().total().z());
  const double travel = full ? 2.0 : 1.0, T = travel * R / U;
  const int steps = static_cast<int>(std::ceil(T / (0.8 * h / 1.0)));
  const double dt = T / steps;
  const ExternalVelocity none;
  for (int n = 0; n < steps; ++n) {
    w.transport(dt, none);
    if (std::getenv("VTM_TRACE")) std::fprintf(stderr, "step %d z %.5f cells %zu sub %d\n", n, centroid_z(w.grid()), w.grid().cells(), w.last_subcycles());
  }
  const double speed = std::abs(centroid_z(w.grid()) - z0) / T;
  RecordProperty("ring_speed", std::to_string(speed));
  std::printf("ring: U = %.5f, Saffman %.5f, ratio %.4f (%d steps, %zu cells at the end)\n", speed, U,
              speed / U, steps, w.grid().cells());
  RecordProperty("ring_speed_theory", std::to_string(U));
  EXPECT_NEAR(speed / U, 1.0, 0.05) << "U = " << speed << " vs Saffman " << U;
  std::printf("ring: Sigma omega h^3 made by the stretching step %.2e of Sigma |omega| h^3 %.3f\n",
              w.stretched().norm(), abs0);
  EXPECT_LT((w.grid().total() + w.deleted() + w.outflow() - w.stretched() - t0).norm(), steps * 1e-12 * abs0);
  if (GetParam() == "flux") {
    EXPECT_EQ(w.stretched().norm(), 0.0);
  }
}

namespace {
// A scene with one rotor of radius `radius` at `hub`: with nested levels its finest region is the
// ball of radius level_radius · radius about the hub.
Scene one_rotor_scene(RotorSetup& su, const Vec3& hub, double radius) {
  su.name = "rotor";
  su.hub = hub;
  su.radius = radius;
  Scene scene;
  scene.basis.radius = radius;
  scene.rotors.resize(1);
  scene.rotors[0].setup = &su;
  return scene;
}
double abs_sum(const VorticityTransportWake& w) {
  double mag = 0;
  for (int l = 0; l < w.levels(); ++l) {
    const double h = w.grid(l).h();
    for (const auto& b : w.grid(l).block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        mag += (std::abs(b.w[0][c]) + std::abs(b.w[1][c]) + std::abs(b.w[2][c])) * h * h * h;
  }
  return mag;
}
// Vorticity left in cells their level does not own (after a transfer: none).
double unowned(const VorticityTransportWake& w) {
  double m = 0;
  for (int l = 0; l < w.levels(); ++l)
    for (const auto& b : w.grid(l).block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        if (b.own[c] != 0) m += std::abs(b.w[0][c]) + std::abs(b.w[1][c]) + std::abs(b.w[2][c]);
  return m;
}
}  // namespace

// Nested levels (Brown & Line 2005): the levels tile space as one octree (each point owned by one
// level, cell sizes doubling with distance), and moving vorticity between levels keeps Σ ω h³
// exact (restriction sums 8 cells into one, prolongation splits one into 8). Segments released
// across two interfaces and 6 transport steps in a crossflow through them: Σ ω h³ over all levels
// within 1e-12 of Σ|ω|h³ per step, and no vorticity left in a cell its level does not own.
TEST(VtmLevels, TransferAndTransportConserveTotalVorticityAcrossLevels) {
  test_support::NullServices ns;
  VorticityTransportWake w(lossless(0.05, {{"levels", 3L}, {"level_radius", 1.0}}), ns);
  RotorSetup su;
  w.initialize(one_rotor_scene(su, Vec3::Zero(), 0.3));
  ASSERT_EQ(w.levels(), 3);
  EXPECT_DOUBLE_EQ(w.grid(2).h(), 0.2);
  // Ownership: inside 0.3 of the hub level 0, to 0.6 level 1, beyond level 2.
  EXPECT_EQ(w.owner(Vec3(0.1, 0.0, 0.0)), 0);
  EXPECT_EQ(w.owner(Vec3(0.0, 0.45, 0.0)), 1);
  EXPECT_EQ(w.owner(Vec3(0.0, 0.0, -1.5)), 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  VortexElements rel;
  for (int i = 0; i < 60; ++i) {
    const Vec3 a(U(rng), U(rng), U(rng)), b = a + 0.4 * Vec3(U(rng), U(rng), U(rng));
    rel.add(a, b, U(rng));
  }
  Vec3 expected = Vec3::Zero();
  for (std::size_t i = 0; i < rel.size(); ++i) {
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    expected += rel.gamma(j) * (rel.end.col(j) - rel.start.col(j));
  }
  Scene scene;
  scene.external_velocity = [](PointsIn, PointsOut out) { out.colwise() += Vec3(2.0, -1.0, 1.5); };
  w.advance(Step{0, 0.0, 0.0}, scene, rel);  // deposit (and a step of zero length)
  const double mag0 = abs_sum(w);
  EXPECT_LT((w.total() - expected).norm(), 1e-12 * mag0) << (w.total() - expected).transpose();
  EXPECT_EQ(unowned(w), 0.0);
  for (int l = 0; l < 3; ++l) EXPECT_GT(w.grid(l).total().norm(), 0.0) << "level " << l;
  for (int n = 0; n < 6; ++n) {
    w.transport(0.02, scene.external_velocity);
    EXPECT_LT((w.total() - w.stretched() - expected).norm(), (n + 1) * 1e-12 * mag0) << "step " << n;
    EXPECT_EQ(unowned(w), 0.0);
  }
  EXPECT_EQ(w.deleted().norm(), 0.0);
  std::printf("levels: %.2e relative change of the total over 6 steps; subcycles %d\n",
              (w.total() - expected).norm() / mag0, w.last_subcycles());
}

// No vorticity in a body: a straight vortex carried by a crossflow through a sphere of radius 0.3
// (the scene's interior test) leaves no vortical cell whose centre is inside it, and what the
// transport carried in is removed and counted: Σ ω h³ in the cells + the removed part − what the
// stretching step made = the initial total to 1e-12.
namespace {
// A scene of radius 1 with one body: a sphere of radius rb about c (its interior test only).
Scene sphere_scene(double rb, const Vec3& c) {
  Scene scene;
  scene.basis.radius = 1.0;
  scene.bodies.resize(1);
  scene.body_interior = [rb, c](PointsIn p, std::vector<char>& in) {
    for (Eigen::Index i = 0; i < p.cols(); ++i)
      if ((p.col(i) - c).norm() < rb) in[static_cast<std::size_t>(i)] = 1;
  };
  return scene;
}
}  // namespace

TEST(VtmWake, NoVorticityInsideABody) {
  test_support::NullServices ns;
  VorticityTransportWake w(lossless(0.05), ns);
  const double rb = 0.3;
  Scene scene = sphere_scene(rb, Vec3::Zero());
  w.initialize(scene);
  // A vortex along y at x = −0.5, carried in +x through the sphere.
  VortexElements rel;
  rel.add(Vec3(-0.5, -0.6, 0.02), Vec3(-0.5, 0.6, 0.02), 1.0);
  w.advance(Step{0, 0.0, 0.0}, scene, rel);
  const Vec3 t0 = w.total();
  const ExternalVelocity uinf = [](PointsIn, PointsOut out) { out.colwise() += Vec3(1.0, 0.0, 0.0); };
  for (int n = 0; n < 16; ++n) w.transport(0.04, uinf);
  int inside = 0;
  for (const auto& b : w.grid().block_list())
    for (int c = 0; c < vtm::kB3; ++c)
      if (b.vortical(c) && w.grid().centre(b, c).norm() < rb) ++inside;
  EXPECT_EQ(inside, 0);
  EXPECT_GT(w.clipped_magnitude(), 0.05);  // the vortex line crossed the sphere
  EXPECT_LT((w.total() + w.clipped() - w.stretched() - t0).norm(), 1e-12 * t0.norm());
  WakeDiagnostics diag;
  w.diagnostics(diag);
  std::map<std::string, double> d(diag.begin(), diag.end());
  EXPECT_EQ(d.at("levels"), 1.0);
  EXPECT_EQ(d.at("removed_in_bodies_m3_s"), w.clipped_magnitude());
  EXPECT_EQ(d.at("level0_cell_size_m"), 0.05);
  std::printf("body interior: %.3e of |Gamma l| = %.3e removed\n", w.clipped_magnitude(), t0.norm());
}

// The sub-cycles are sized on the velocity at the start of the wake step. When the velocity grows
// within the step (here the external flow goes from 0.5 to 2.0 after the first evaluation: 2
// sub-cycles of 0.1 at h = 0.1, then Courant 2 in the second), that sub-cycle's sweeps are split
// (into ceil(2/0.8) = 3) instead of running at Courant > 1: the step completes, Σ ω h³ stays exact
// but for what the stretching step made (counted), and the split is counted.
TEST(VtmWake, VelocityGrowingWithinAStepSplitsTheSweeps) {
  test_support::NullServices ns;
  VorticityTransportWake w(lossless(0.1), ns);
  Scene scene;
  scene.basis.radius = 1.0;
  w.initialize(scene);
  w.grid().deposit(Vec3(0.0, -0.4, 0.03), Vec3(0.0, 0.4, 0.03), 1e-3);
  const Vec3 t0 = w.total();
  int calls = 0;
  const ExternalVelocity grows = [&calls](PointsIn, PointsOut out) {
    out.colwise() += Vec3(calls++ == 0 ? 0.5 : 2.0, 0.0, 0.0);
  };
  ASSERT_NO_THROW(w.transport(0.2, grows));
  EXPECT_EQ(w.last_subcycles(), 2);
  WakeDiagnostics diag;
  w.diagnostics(diag);
  const std::map<std::string, double> d(diag.begin(), diag.end());
  EXPECT_EQ(d.at("split_sweeps"), 1.0);
  EXPECT_LT((w.total() - w.stretched() - t0).norm(), 1e-12 * t0.norm());
}

// Checkpoint: a grid restored from another's state (blocks, ω, velocities, classes; the index and
// neighbour links rebuilt) sweeps and adapts bitwise as the original, and a grid of another
// spacing refuses the state.
TEST(VtmGrid, RestoredStateSweepsBitwise) {
  const Vec3 origin(0.013, -0.02, 0.007);
  vtm::Grid a(0.1, origin), b(0.1, origin), coarse(0.2, origin);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Vec3 p(u(rng), u(rng), u(rng));
    a.deposit(p, p + 0.5 * Vec3(u(rng), u(rng), u(rng)), u(rng));
  }
  a.adapt(1e-5, 1e-6, Vec3::Zero(), 100.0);
  for (auto& blk : a.block_list())
    for (int c = 0; c < vtm::kB3; ++c) blk.u[0][c] = 1.0 + 0.1 * std::sin(c);
  StateWriter w;
  a.save_state(w);
  StateReader in(w.bytes(), "grid");
  b.load_state(in);
  EXPECT_TRUE(in.at_end());
  for (vtm::Grid* g : {&a, &b}) {
    g->sweep(0, 0.02, vtm::Limiter::Superbee);
    g->adapt(1e-5, 1e-6, Vec3::Zero(), 100.0);
  }
  ASSERT_EQ(a.blocks(), b.blocks());
  ASSERT_GT(a.blocks(), 8u);
  for (std::size_t k = 0; k < a.blocks(); ++k) {
    EXPECT_EQ(a.block_list()[k].w, b.block_list()[k].w) << k;
    EXPECT_EQ(std::vector<int>(a.block_list()[k].nb, a.block_list()[k].nb + 27),
              std::vector<int>(b.block_list()[k].nb, b.block_list()[k].nb + 27)) << k;
  }
  StateReader in2(w.bytes(), "grid");
  try {
    coarse.load_state(in2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "grid: the grid spacing differs from the case's");
  }
}

// The flux form keeps Σ ω h³ but for what crosses the grid's open faces, and the sweep counts that
// exactly: a vortex segment along y in one row of blocks, carried along +x at Courant 0.5 with a
// shear u_y(x) that tilts it, leaves through the +x faces where no block follows. After every
// sweep, Σ ω h³ held + outflow = the initial Σ ω h³, to 1e-12 of Σ |ω| h³; once it has gone,
// the outflow is what was deposited.
TEST(VtmGrid, OutflowThroughOpenFacesClosesTheBalance) {
  const double h = 0.1, U = 1.0, dt = 0.5 * h / U;
  vtm::Grid g(h, Vec3::Zero());
  g.deposit(Vec3(0.05, -0.35, 0.05), Vec3(0.05, 0.35, 0.05), 1.0);
  const Vec3 t0 = g.total();
  ASSERT_GT(t0.norm(), 0.69);
  for (auto& b : g.block_list())
    for (int c = 0; c < vtm::kB3; ++c) {
      const Vec3 x = g.centre(b, c);
      b.u[0][c] = U;
      b.u[1][c] = 0.2 * U * std::sin(3.0 * x.x());
      b.u[2][c] = 0.0;
    }
  double abs0 = 0.0;
  for (const auto& b : g.block_list())
    for (int c = 0; c < vtm::kB3; ++c) abs0 += Vec3(b.w[0][c], b.w[1][c], b.w[2][c]).norm() * h * h * h;
  for (int n = 0; n < 40; ++n) {
    g.sweep(n % 2 == 0 ? 0 : 1, dt, vtm::Limiter::Superbee);
    EXPECT_LT((g.total() + g.outflow() - t0).norm(), 1e-12 * abs0) << "sweep " << n;
  }
  std::printf("outflow: %.4f of %.4f left (held %.4f %.4f %.4f)\n", g.outflow().y(), t0.y(), g.total().x(),
              g.total().y(), g.total().z());
  EXPECT_GT(g.outflow().y(), 0.5 * t0.y());  // 20 sweeps along x carry it 1 m, past the block's 0.8 m
  EXPECT_GE(g.outflow_abs(), g.outflow().norm());
}

// The vorticity ledger of the whole wake, every step: Σ Γ ℓ taken in = Σ ω h³ held + deleted (far,
// quiet and flushed) + removed inside bodies + out through open faces, to 1e-12 of what came in.
// Random segments released near the origin each step into a crossflow that carries them through a
// sphere (radius 0.3) and beyond max_distance (1 R), where blocks are not kept; coarse deletion,
// activation and flush. The paths are all taken: removal, outflow and flushing are non-zero.
TEST(VtmWake, LedgerBalancesEveryStep) {
  test_support::NullServices ns;
  VorticityTransportWake w(params({{"cell_size", 0.05}, {"max_distance_radii", 1.0}, {"activation", 1e-2}, {"deletion", 1e-3}, {"flush", 1e-4}}),
                           ns);
  Scene scene = sphere_scene(0.3, Vec3(0.4, 0.0, 0.0));
  scene.external_velocity = [](PointsIn, PointsOut out) { out.colwise() += Vec3(2.0, 0.4, -0.3); };
  w.initialize(scene);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> R(-1.0, 1.0);
  double in_abs = 0.0;
  for (int n = 0; n < 30; ++n) {
    VortexElements rel;
    for (int i = 0; i < 6; ++i) {
      const Vec3 a = Vec3(-0.2, 0.0, 0.0) + 0.15 * Vec3(R(rng), R(rng), R(rng));
      const Vec3 b = a + 0.2 * Vec3(R(rng), R(rng), R(rng));
      const double gam = R(rng);
      rel.add(a, b, gam);
      in_abs += std::abs(gam) * (b - a).norm();
    }
    w.advance(Step{n, 0.02 * (n + 1), 0.02}, scene, rel);
    EXPECT_LT(w.ledger_residual().norm(), 1e-12 * in_abs) << "step " << n << ": " << w.ledger_residual().transpose();
  }
  EXPECT_GT(w.clipped_magnitude(), 0.0);
  EXPECT_GT(w.outflow_abs(), 0.0);
  EXPECT_GT(w.deleted().norm(), 0.0);  // flushed below flush · max|ω| (adapt_all adds it to deleted)
  WakeDiagnostics diag;
  w.diagnostics(diag);
  std::map<std::string, double> d(diag.begin(), diag.end());
  EXPECT_EQ(d.at("outflow_abs_m3_s"), w.outflow_abs());
  EXPECT_EQ(d.at("outflow_m3_s"), w.outflow().norm());
  std::printf("ledger: in %.3e; outflow %.3e (|.| %.3e), deleted %.3e (|.| %.3e), removed %.3e, held %.3e, residual %.1e\n",
              w.deposited().norm(), w.outflow().norm(), w.outflow_abs(), w.deleted().norm(), w.deleted_abs(),
              w.clipped_magnitude(), w.total().norm(), w.ledger_residual().norm());
}

namespace {
// Saffman's ring position over all levels: z weighted by the axial impulse density r ω_θ h³.
double centroid_z(const VorticityTransportWake& w) {
  double m = 0, mz = 0;
  for (int l = 0; l < w.levels(); ++l) {
    const double v = std::pow(w.grid(l).h(), 3);
    for (const auto& b : w.grid(l).block_list())
      for (int c = 0; c < vtm::kB3; ++c) {
        const Vec3 q = w.grid(l).centre(b, c);
        const double x = (q.x() * b.w[1][c] - q.y() * b.w[0][c]) * v;
        m += x;
        mz += x * q.z();
      }
  }
  return mz / m;
}
}  // namespace

// A vortex ring crossing a level interface keeps Saffman's speed. The ring of
// VtmWake.GaussianRingMovesAtSaffmansSpeed (R = 1, a = 0.15, Γ = 1) on a coarse level of h = 0.05
// (a/h = 3), with a finer level (h = 0.025) in a ball of radius 0.5 about (1, 0, 0.5): one side of
// the core enters and leaves it during the one radius of travel. The design note's band, 5 %, as on
// one level; Σ ω h³ is kept across the interface to 1e-12 of Σ |ω| h³ per step, counting the flushed
// numerical tails (the far limit, 100 m, deletes nothing).
TEST(VtmLevels, RingCrossingALevelInterfaceKeepsSaffmansSpeed) {
  const double R = 1.0, a = 0.15, gamma = 1.0;
  const double beta = 0.5 * (1.0 + std::log(2.0) - 0.5772156649015329);
  const double U = gamma / (4 * kPi * R) * (std::log(8 * R / a) - beta);
  test_support::NullServices ns;
  VorticityTransportWake w(params({{"cell_size", 0.025}, {"levels", 2L}, {"level_radius", 1.0},
                                   {"max_distance_radii", 200.0}, {"fast_tolerance", 1e-3}}),
                           ns);
  RotorSetup su;
  w.initialize(one_rotor_scene(su, Vec3(1.0, 0.0, 0.5), 0.5));
  ASSERT_EQ(w.levels(), 2);
  ASSERT_DOUBLE_EQ(w.grid(1).h(), 0.05);
  add_ring(w.grid(1), R, a, gamma, Vec3::Zero());
  w.transfer();
  const Vec3 t0 = w.total();
  const double abs0 = abs_sum(w), z0 = centroid_z(w);
  const double T = R / U;
  const int steps = static_cast<int>(std::ceil(T / (0.8 * 0.05)));
  const double dt = T / steps;
  const ExternalVelocity none;
  double fine_max = 0.0;  // the largest share of Σ |ω| h³ on the fine level during the travel
  for (int n = 0; n < steps; ++n) {
    w.transport(dt, none);
    double f = 0.0;
    for (const auto& b : w.grid(0).block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        f += (std::abs(b.w[0][c]) + std::abs(b.w[1][c]) + std::abs(b.w[2][c])) * std::pow(0.025, 3);
    fine_max = std::max(fine_max, f / abs_sum(w));
  }
  const double speed = (centroid_z(w) - z0) / T;
  std::printf("ring across levels: U = %.5f, Saffman %.5f, ratio %.4f; up to %.1f %% of |w| on the fine level\n",
              speed, U, speed / U, 100.0 * fine_max);
  RecordProperty("ring_speed_ratio", std::to_string(speed / U));
  EXPECT_GT(fine_max, 0.05);  // the core did cross into the fine level
  EXPECT_NEAR(speed / U, 1.0, 0.05) << "U = " << speed << " vs Saffman " << U;
  // Σ ω h³ across the interface: held + flushed tails (deleted) + outflow − made by the stretching
  // step (advective form) = the initial total.
  EXPECT_LT((w.total() + w.deleted() + w.outflow() - w.stretched() - t0).norm(), steps * 1e-12 * abs0);
  EXPECT_LT(w.deleted().norm() + w.outflow_abs(), 1e-6 * abs0);
}

// The production diagnostic against closed forms: on 2×2×2 blocks (16³ cells, h = 0.1), ω = (0, 0,
// w0 + γ z) and u = ((β − α/2) x, −α y/2, α z) + U, linear, so that the central differences are
// exact: per cell, stretching ω̂·(ω·∇)u = α ω_z, divergence term (ω̂·u)(∇·ω) = u_z γ, compression
// −|ω| ∇·u = −β ω_z, and h |∇·ω| = h γ. Counted are the 14³ cells whose six neighbours exist.
TEST(VtmGrid, ProductionTermsMatchClosedForms) {
  const double h = 0.1, alpha = 3.0, beta = 0.7, gamma = 2.0, w0 = 5.0;
  const Vec3 U(1.0, -2.0, 0.5);
  vtm::Grid g(h, Vec3::Zero());
  for (int b = 0; b < 8; ++b) g.add(Vec3(0.4 + 0.8 * (b % 2), 0.4 + 0.8 * ((b / 2) % 2), 0.4 + 0.8 * (b / 4)), Vec3::Zero());
  g.link();
  ASSERT_EQ(g.blocks(), 8u);
  double st = 0, dv = 0, cp = 0, ab = 0, dab = 0;
  long n = 0;
  for (auto& b : g.block_list())
    for (int c = 0; c < vtm::kB3; ++c) {
      const Vec3 x = g.centre(b, c);
      const double wz = w0 + gamma * x.z();
      const Vec3 u = U + Vec3((beta - 0.5 * alpha) * x.x(), -0.5 * alpha * x.y(), alpha * x.z());
      b.w[0][c] = b.w[1][c] = 0.0;
      b.w[2][c] = wz;
      for (int a = 0; a < 3; ++a) b.u[a][c] = u(a);
      const bool inner = (x.array() > h).all() && (x.array() < 1.6 - h).all();
      if (!inner) continue;
      ++n;
      st += alpha * wz * h * h * h;
      dv += u.z() * gamma * h * h * h;
      cp -= beta * wz * h * h * h;
      ab += wz * h * h * h;
      dab += h * gamma * h * h * h;
    }
  ASSERT_EQ(n, 14 * 14 * 14);
  const vtm::Grid::Production P = g.production();
  EXPECT_EQ(P.cells, n);
  EXPECT_NEAR(P.stretching, st, 1e-10 * std::abs(st));
  EXPECT_NEAR(P.divergence, dv, 1e-10 * std::abs(dv));
  EXPECT_NEAR(P.compression, cp, 1e-10 * std::abs(cp));
  EXPECT_NEAR(P.abs, ab, 1e-10 * ab);
  EXPECT_NEAR(P.divergence_abs, dab, 1e-10 * dab);
}

// A uniform stream only carries vorticity; with a TVD limiter at |c| ≤ 1 no component's Σ |ω_i| h³
// can grow. A closed vortex loop of straight segments in general orientation, deposited cell by
// cell (solenoidal as a line, not as cell values), carried by U = (1, 0.4, −0.3) for 30 sweep
// triples at Courant ≤ 0.6: the advective form (every component by WAF) keeps Σ_i Σ |ω_i| h³ ≤ its
// start to 1e-12; the flux form advects each component along its own axis only through the
// tilting terms, which are central differences, and is reported beside it.
TEST(VtmGrid, UniformStreamGrowsNoVorticityInTheAdvectiveForm) {
  const double h = 0.1;
  const Vec3 U(1.0, 0.4, -0.3);
  const double dt = 0.6 * h / U.cwiseAbs().maxCoeff();
  auto l1 = [&](const vtm::Grid& g) {
    double m = 0.0;
    for (const auto& b : g.block_list())
      for (int c = 0; c < vtm::kB3; ++c) m += (std::abs(b.w[0][c]) + std::abs(b.w[1][c]) + std::abs(b.w[2][c])) * h * h * h;
    return m;
  };
  double grown[2] = {0.0, 0.0};
  for (int form = 0; form < 2; ++form) {
    vtm::Grid g(h, Vec3(0.013, -0.02, 0.007));
    const Vec3 p[5] = {Vec3(-0.61, -0.43, -0.2), Vec3(0.52, -0.37, 0.31), Vec3(0.44, 0.58, -0.12), Vec3(-0.3, 0.66, 0.4),
                       Vec3(-0.71, 0.1, 0.05)};
    for (int k = 0; k < 5; ++k) g.deposit(p[k], p[(k + 1) % 5], 1.0);
    const double m0 = l1(g);
    double worst = 0.0;
    for (int n = 0; n < 30; ++n) {
      g.adapt(1e-9, 0.0, Vec3::Zero(), 1e9);
      for (auto& b : g.block_list())
        for (int c = 0; c < vtm::kB3; ++c)
          for (int a = 0; a < 3; ++a) b.u[a][c] = U(a);
      for (int s = 0; s < 3; ++s) g.sweep(n % 2 == 0 ? s : 2 - s, dt, vtm::Limiter::Superbee, form == 0);
      worst = std::max(worst, l1(g) / m0 - 1.0);
    }
    grown[form] = worst;
  }
  std::printf("uniform stream: largest growth of sum |omega_i| h^3 over 30 steps: flux form %+.3e, advective %+.3e\n",
              grown[0], grown[1]);
  RecordProperty("flux_form_growth", std::to_string(grown[0]));
  EXPECT_LE(grown[1], 1e-12);
}

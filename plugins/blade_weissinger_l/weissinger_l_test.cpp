// weissinger_l_test.cpp — the Weissinger-L rotor blade model: kinematics, lattice bookkeeping,
// vorticity conservation, velocity source, and Caradonna–Tung hover with momentum inflow.
#include "weissinger_l.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/testing/null_services.hpp>

#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <tuple>

using namespace rotorlab;

namespace {

using QuietServices = test_support::NullServices;

Params make_params(const std::map<std::string, ParamValue>& over) {
  Params p("blade", SourceLocation{"test.yaml", 1, 1});
  const ParamSchema schema = WeissingerL::schema();
  for (const ParamSpec& s : schema.specs())
    if (s.default_value) p.set(s.name, *s.default_value, {});
  for (const auto& [k, v] : over) p.set(k, v, {});
  // keys ending in _deg arrive in radians
  p.set("near_wake_deg", deg2rad(p.get<double>("near_wake_deg")), {});
  return p;
}

// Caradonna & Tung (1981) model rotor: 2 blades, R = 1.143 m, c = 0.1905 m, NACA 0012, untwisted,
// lifting from r = 0.1905 m, 1250 rpm (M_tip 0.439), collective 8° (shared/data/README.md §1).
RotorSetup caradonna_tung() {
  RotorSetup r;
  r.name = "rotor";
  r.blades = 2;
  r.radius = 1.143;
  r.root_cutout = 0.1905;
  r.chord_root = r.chord_tip = 0.1905;
  r.omega = 1250.0 * 2.0 * kPi / 60.0;
  r.airfoil = std::make_shared<AirfoilTable>(
      AirfoilTable::read(std::string(ROTORLAB_SOURCE_DIR) + "/data/airfoils/naca0012.csv"));
  return r;
}

struct HoverRun {
  double ct = 0.0, lambda = 0.0, lambda_used = 0.0;
  BladeSolution sol;
  long released = 0;
};

// Hover with Glauert momentum inflow λ = (C_T/2)^½ (κ = 1), applied as a uniform −λΩR e3 at the
// control points and relaxed in time like the uniform_inflow plugin; C_T averaged over the last
// revolution.
HoverRun run_hover(WeissingerL& blade, const RotorSetup& rotor, double collective, double dpsi_deg,
                   int revs, int substeps = 1, FlightCondition flight = {}) {
  blade.initialize(rotor, flight);
  const double dt = deg2rad(dpsi_deg) / rotor.omega;
  const int steps = static_cast<int>(std::lround(revs * 360.0 / dpsi_deg));
  const int last = static_cast<int>(std::lround(360.0 / dpsi_deg));
  const double scale = flight.density * kPi * std::pow(rotor.radius, 2) * std::pow(rotor.tip_speed(), 2);
  HoverRun run;
  run.lambda = 0.05;
  double sum = 0.0;
  for (int n = 0; n < steps; ++n) {
    double thrust = 0.0;
    for (int k = 1; k <= substeps; ++k) {
      SubStep s;
      s.step.index = n;
      s.step.dt = dt;
      s.k = k;
      s.m = substeps;
      s.dt = dt / substeps;
      s.time = n * dt + k * s.dt;
      RotorState st;
      st.time = s.time;
      st.psi = rotor.omega * s.time;
      st.theta0 = collective;
      blade.set_kinematics(s, st);
      const Points& cp = blade.control_points();
      Points onset = (-run.lambda * rotor.tip_speed() * rotor.e3).replicate(1, cp.cols());
      run.lambda_used = run.lambda;
      blade.solve(s, onset, Points::Zero(3, cp.cols()), run.sol);
      VortexElements rel;
      blade.release(rel);
      run.released += static_cast<long>(rel.size());
      thrust = (rotor.e3.transpose() * run.sol.force).sum();
    }
    const double ct = thrust / scale;
    run.lambda += 0.5 * (std::sqrt(std::max(ct, 0.0) / 2.0) - run.lambda);
    if (n >= steps - last) sum += ct;
  }
  run.ct = sum / last;
  return run;
}

TEST(WeissingerL, SchemaDocumentsEveryParameter) {
  const ParamSchema s = WeissingerL::schema();
  EXPECT_GE(s.specs().size(), 12u);
  for (const ParamSpec& p : s.specs()) {
    EXPECT_FALSE(p.doc.empty()) << p.name;
    EXPECT_TRUE(p.default_value.has_value()) << p.name;
  }
}

// Section frame: with no onset and no inflow the blade sees α = θ at every station (8° here),
// and the collocation point lies 0.5 c behind the quarter-chord node along the chord.
TEST(WeissingerL, BladeKinematicsGiveAlphaEqualPitchWithoutInflow) {
  QuietServices sv;
  WeissingerL blade(make_params({{"panels", 10L}}), sv);
  const RotorSetup rotor = caradonna_tung();
  blade.initialize(rotor, FlightCondition{});
  RotorState st;
  st.theta0 = deg2rad(8.0);
  st.psi = 0.3;
  const wl::SurfacePose p = blade.pose_at(st.psi, st);
  ASSERT_EQ(p.count(), 20);
  for (int i = 0; i < p.count(); ++i) {
    const Vec3 rel = -p.motion.col(i);  // air relative to a blade in still air
    EXPECT_NEAR(std::atan2(rel.dot(p.normal.col(i)), rel.dot(p.chord_dir.col(i))), deg2rad(8.0), 1e-12);
  }
  const int b = 1, j = 4;
  const Vec3 mid = 0.5 * (p.bound.col(p.node(b, j)) + p.bound.col(p.node(b, j + 1)));
  EXPECT_NEAR((Vec3(p.colloc.col(b * 10 + j)) - mid).norm(), 0.5 * 0.1905, 1e-12);
}

// Acceptance of issue 3: Caradonna–Tung hover, θ = 8°, with uniform (momentum) inflow:
// C_T within 10 % of the measured 0.00459 (uniform inflow is not expected to get the spanwise
// distribution right). Settings as in configs/validation/caradonna_tung_hover_weissinger_l.yaml:
// 20 cosine panels, 5° steps, 30° of near wake, open closure (the momentum inflow is the far wake).
TEST(WeissingerL, CaradonnaTungHoverWithUniformInflow) {
  QuietServices sv;
  WeissingerL blade(make_params({{"near_wake_closure", std::string("open")}}), sv);
  const HoverRun run = run_hover(blade, caradonna_tung(), deg2rad(8.0), 5.0, 6);
  RecordProperty("CT", std::to_string(run.ct));
  EXPECT_NEAR(run.ct, 0.00459, 0.10 * 0.00459) << "C_T = " << run.ct;
  // Tip loss from the near lattice: the outermost panel (r/R = 0.9986) carries less than half the
  // peak circulation (measured 1.1 vs 3.75 m²/s with the default core of 0.01 c).
  double peak = 0.0;
  for (int j = 0; j < run.sol.stations; ++j) peak = std::max(peak, run.sol.gamma(j));
  EXPECT_LT(run.sol.gamma(run.sol.stations - 1), 0.5 * peak);
  EXPECT_GT(run.released, 0);
}

}  // namespace

namespace {

// The acceptance run of issue 3 through the command line: the sibling of the lead's Caradonna–Tung
// case with blade: weissinger_l and uniform_inflow must give C_T within 10 % of 0.00459 (measured
// 0.00478, +4 %; strip theory with Prandtl tip loss and κ = 1.15 gives 0.00498 on the same case).
TEST(WeissingerL, CaradonnaTungCaseThroughTheCommandLine) {
  const std::string bin = std::string(ROTORLAB_BINARY_DIR) + "/bin/rotorlab";
  const std::string out = std::string(ROTORLAB_BINARY_DIR) + "/test_out/weissinger_l_ct";
  const std::string cmd = bin + " run " + std::string(ROTORLAB_SOURCE_DIR) +
                          "/configs/validation/caradonna_tung_hover_weissinger_l.yaml -o " + out +
                          " --quiet --force";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out + "/summary.json");
  ASSERT_TRUE(in.good());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"CT\":");
  ASSERT_NE(at, std::string::npos);
  const double ct = std::stod(text.substr(at + 5));
  RecordProperty("CT_cli", std::to_string(ct));
  EXPECT_NEAR(ct, 0.00459, 0.10 * 0.00459) << "C_T = " << ct;
}

}  // namespace

namespace {

using NodeKey = std::tuple<double, double, double>;

/// Largest |Σ Γ_in − Σ Γ_out| over the end points of a set of segments.
double node_imbalance(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                      const std::vector<double>& g) {
  std::map<NodeKey, double> net;
  for (std::size_t s = 0; s < g.size(); ++s) {
    net[{a[s].x(), a[s].y(), a[s].z()}] -= g[s];
    net[{b[s].x(), b[s].y(), b[s].z()}] += g[s];
  }
  double worst = 0.0;
  for (const auto& [k, v] : net) worst = std::max(worst, std::abs(v));
  return worst;
}

// Kelvin/Helmholtz at the lattice level (vtm.md §3.2): with the closed end, the kept lattice and
// every released batch are sets of closed rings, so the circulation entering every node equals the
// circulation leaving it (to round-off, 1e-12 of Γ_max).
TEST(WeissingerL, LatticeAndReleasedVorticityAreDivergenceFree) {
  QuietServices sv;
  WeissingerL blade(make_params({{"panels", 8L}, {"near_wake_deg", 20.0}}), sv);
  const RotorSetup rotor = caradonna_tung();
  blade.initialize(rotor, FlightCondition{});
  const double dt = deg2rad(5.0) / rotor.omega;
  double worst_kept = 0.0, worst_released = 0.0, gmax = 0.0;
  for (int n = 0; n < 12; ++n) {
    SubStep s;
    s.dt = s.step.dt = dt;
    s.time = (n + 1) * dt;
    RotorState st;
    st.psi = rotor.omega * s.time;
    st.theta0 = deg2rad(8.0) + 0.02 * std::sin(n);  // unsteady: non-zero shed vorticity
    blade.set_kinematics(s, st);
    BladeSolution sol;
    const Eigen::Index nc = blade.control_points().cols();
    blade.solve(s, Points::Constant(3, nc, -3.0).cwiseProduct(rotor.e3.replicate(1, nc)), Points::Zero(3, nc), sol);
    gmax = std::max(gmax, sol.gamma.cwiseAbs().maxCoeff());
    const wl::SegmentSet& kept = blade.lattice().segments();
    worst_kept = std::max(worst_kept, node_imbalance(kept.a, kept.b, kept.g));
    VortexElements rel;
    blade.release(rel);
    std::vector<Vec3> a, b;
    std::vector<double> g;
    for (std::size_t k = 0; k < rel.size(); ++k) {
      a.push_back(rel.start.col(k));
      b.push_back(rel.end.col(k));
      g.push_back(rel.gamma(k));
    }
    worst_released = std::max(worst_released, node_imbalance(a, b, g));
    if (n >= 5) {  // 4 rows kept, then one released a step
      EXPECT_GT(rel.size(), 0u) << "step " << n;
    }
  }
  EXPECT_EQ(blade.rows(), 4);
  EXPECT_LT(worst_kept, 1e-12 * gmax);
  EXPECT_LT(worst_released, 1e-12 * gmax);
}

// The velocity source is the lattice the solver used: with a thin-airfoil section (and no
// compressibility) the non-linear condition reduces to Weissinger's tangency, so onset − blade
// motion + add_induced_velocity has no normal component at any control point (1e-9 of ΩR);
// add_induced_velocity adds into its output.
TEST(WeissingerL, InducedVelocityIsTheSolvedLatticeAndAdds) {
  QuietServices sv;
  WeissingerL blade(make_params({{"section", std::string("thin_airfoil")}, {"panels", 12L}}), sv);
  const RotorSetup rotor = caradonna_tung();
  FlightCondition flight;
  flight.speed_of_sound = 1e9;  // β = 1: no Prandtl–Glauert in the thin-airfoil section
  const HoverRun run = run_hover(blade, rotor, deg2rad(6.0), 5.0, 1, 1, flight);
  const Points& cp = blade.control_points();
  Points v = Points::Constant(3, cp.cols(), 1.0);
  blade.add_induced_velocity(cp, v);
  v.array() -= 1.0;
  const wl::SurfacePose& q = blade.lattice().pose();
  const Vec3 onset = -run.lambda_used * rotor.tip_speed() * rotor.e3;
  double worst = 0.0, induced = 0.0;
  for (int i = 0; i < cp.cols(); ++i) {
    worst = std::max(worst, std::abs((onset - Vec3(q.motion.col(i)) + Vec3(v.col(i))).dot(Vec3(q.normal.col(i)))));
    induced = std::max(induced, v.col(i).norm());
  }
  EXPECT_LT(worst, 1e-9 * rotor.tip_speed());
  EXPECT_GT(induced, 1.0);  // the lattice does induce (m/s), and it was added onto 1
}

// Sub-stepping: 4 sub-steps of 2.5° per 10° wake step keep 30°/2.5° = 12 rows and give the C_T of
// plain 2.5° steps (the inflow is updated once per wake step instead of each step): within 1 %.
TEST(WeissingerL, SubStepsKeepRowsByBladeStep) {
  QuietServices sv;
  const auto params = make_params({{"near_wake_closure", std::string("open")}});
  WeissingerL a(params, sv), b(params, sv);
  const HoverRun sub = run_hover(a, caradonna_tung(), deg2rad(8.0), 10.0, 6, 4);
  const HoverRun plain = run_hover(b, caradonna_tung(), deg2rad(8.0), 2.5, 6, 1);
  EXPECT_EQ(a.rows(), 12);
  EXPECT_EQ(b.rows(), 12);
  EXPECT_NEAR(sub.ct / plain.ct, 1.0, 0.01) << sub.ct << " vs " << plain.ct;
}

// Forward flight at μ = 0.3 (reverse flow over r < 0.3R around ψ = 270°, outboard of the root cut-out
// at 0.167R) with the shipped NACA 0012 table. Newton converges (1e-6) at most steps; where a root
// panel sits on a kink of the linearly interpolated table (the mirrored stall peak at α ≈ 166° or
// the XFOIL/Viterna junction at 20°) the solution is not unique and the residual stalls at ≈ 1e-2
// of Γ_max on that panel (measured: 16 of 144 steps). Assert: ≤ 20 % of the steps unconverged,
// every residual < 0.1, reverse-flow stations seen, thrust positive, and the mean thrust the same
// (0.5 %) with 4× the iterations, i.e. the unconverged panels do not matter for the rotor loads.
double forward_flight_thrust(int max_iterations, int& unconverged, int& reverse, double& worst) {
  QuietServices sv;
  WeissingerL blade(make_params({{"panels", 16L}, {"near_wake_closure", std::string("open")},
                                 {"max_iterations", long(max_iterations)}}), sv);
  const RotorSetup rotor = caradonna_tung();
  blade.initialize(rotor, FlightCondition{});
  const double mu = 0.3, lambda = 0.02, dt = deg2rad(5.0) / rotor.omega;
  unconverged = reverse = 0;
  worst = 0.0;
  double thrust = 0.0;
  for (int n = 0; n < 144; ++n) {
    SubStep s;
    s.dt = s.step.dt = dt;
    s.time = (n + 1) * dt;
    RotorState st;
    st.psi = rotor.omega * s.time;
    st.theta0 = deg2rad(8.0);
    st.theta1s = deg2rad(-4.0);
    blade.set_kinematics(s, st);
    const Points& cp = blade.control_points();
    const Vec3 u = rotor.tip_speed() * Vec3(mu, 0.0, -lambda);
    BladeSolution sol;
    blade.solve(s, u.replicate(1, cp.cols()), Points::Zero(3, cp.cols()), sol);
    if (!blade.lattice().state().converged) ++unconverged;
    worst = std::max(worst, blade.lattice().state().residual);
    for (int i = 0; i < sol.alpha.size(); ++i)
      if (std::abs(sol.alpha(i)) > 0.5 * kPi) ++reverse;
    if (n >= 72) thrust += (rotor.e3.transpose() * sol.force).sum() / 72.0;
  }
  return thrust;
}

TEST(WeissingerL, ForwardFlightWithReverseFlowIsRobust) {
  int unconverged = 0, reverse = 0;
  double worst = 0.0;
  const double t50 = forward_flight_thrust(50, unconverged, reverse, worst);
  EXPECT_LE(unconverged, 144 / 5);
  EXPECT_LT(worst, 0.1);
  EXPECT_GT(reverse, 10);
  EXPECT_GT(t50, 0.0);
  int u2 = 0, r2 = 0;
  double w2 = 0.0;
  const double t200 = forward_flight_thrust(200, u2, r2, w2);
  EXPECT_NEAR(t200 / t50, 1.0, 0.005) << t50 << " vs " << t200;
}

}  // namespace

namespace {

// Frame invariance: a clockwise rotor (sense −1, as the lower rotor of the coaxial pair) and a rotor
// whose shaft is tilted (e3 along y, as a propulsor's shaft is along x) give the hover C_T of the
// reference rotor to round-off (1e-9 relative).
TEST(WeissingerL, HoverThrustIsIndependentOfSenseAndShaftDirection) {
  QuietServices sv;
  const auto params = make_params({{"panels", 10L}, {"near_wake_closure", std::string("open")}});
  RotorSetup ref = caradonna_tung(), cw = ref, tilted = ref;
  cw.sense = -1;
  tilted.e3 = Vec3::UnitY();
  tilted.e1 = Vec3::UnitX();
  tilted.hub = Vec3(1.0, -2.0, 3.0);
  WeissingerL a(params, sv), b(params, sv), c(params, sv);
  const double ct = run_hover(a, ref, deg2rad(8.0), 10.0, 2).ct;
  EXPECT_NEAR(run_hover(b, cw, deg2rad(8.0), 10.0, 2).ct / ct, 1.0, 1e-9);
  EXPECT_NEAR(run_hover(c, tilted, deg2rad(8.0), 10.0, 2).ct / ct, 1.0, 1e-9);
}

}  // namespace

// Checkpoint: a blade model restored from the state of one that ran half a revolution (closed
// lattice, Gormont stall, fixed inflow) continues bitwise: the same forces, circulation and
// released rows over the next half revolution. Before its first sub-step a model has no lattice,
// and its state restores that too.
TEST(WeissingerL, RestoredStateContinuesBitwise) {
  QuietServices sv;
  const auto params = make_params({{"near_wake_closure", std::string("closed")},
                                   {"dynamic_stall", std::string("gormont")}});
  const RotorSetup rotor = caradonna_tung();
  WeissingerL a(params, sv), b(params, sv), fresh(params, sv);
  for (WeissingerL* w : {&a, &b, &fresh}) w->initialize(rotor, FlightCondition{});
  const double dt = deg2rad(10.0) / rotor.omega;
  auto step = [&](WeissingerL& w, int n, BladeSolution& sol, VortexElements& rel) {
    SubStep s;
    s.step.index = n;
    s.step.dt = s.dt = dt;
    s.k = s.m = 1;
    s.time = (n + 1) * dt;
    RotorState st;
    st.time = s.time;
    st.psi = rotor.omega * s.time;
    st.theta0 = deg2rad(8.0 + 4.0 * std::sin(st.psi));  // a pitching section for the stall model
    w.set_kinematics(s, st);
    const Points onset = (-0.05 * rotor.tip_speed() * rotor.e3).replicate(1, w.control_points().cols());
    w.solve(s, onset, Points::Zero(3, onset.cols()), sol);
    w.release(rel);
  };
  BladeSolution sa, sb;
  VortexElements ra, rb;
  for (int n = 0; n < 18; ++n) step(a, n, sa, ra);
  StateWriter w;
  a.save_state(w);
  StateReader in(w.bytes(), "blade");
  b.load_state(in);
  EXPECT_TRUE(in.at_end());
  ra = VortexElements();
  for (int n = 18; n < 36; ++n) {
    step(a, n, sa, ra);
    step(b, n, sb, rb);
    ASSERT_TRUE(sa.force == sb.force) << "step " << n;
    ASSERT_TRUE(sa.gamma == sb.gamma) << "step " << n;
  }
  EXPECT_GT(ra.size(), 0u);
  EXPECT_TRUE(ra.start == rb.start && ra.gamma == rb.gamma);
  StateWriter none;
  fresh.save_state(none);
  StateReader in2(none.bytes(), "blade");
  b.load_state(in2);
  EXPECT_EQ(b.rows(), 0);
}

// blade_element_test.cpp — strip theory: Prandtl's tip loss acts on the rotor's own momentum
// inflow (the wake model's share of the onset) and on nothing else.
#include "blade_element.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/testing/null_services.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace rotorlab;

namespace {

using QuietServices = test_support::NullServices;

BladeElement make_blade(const std::string& tip_loss) {
  Params p("blade", SourceLocation{"test.yaml", 1, 1});
  const ParamSchema schema = BladeElement::schema();
  for (const ParamSpec& s : schema.specs())
    if (s.default_value) p.set(s.name, *s.default_value, {});
  p.set("tip_loss", std::string(tip_loss), {});
  p.set("lift_model", std::string("linear"), {});
  return BladeElement(p, QuietServices());
}

// Caradonna–Tung geometry (2 blades, R = 1.143 m, c = 0.1905 m, untwisted), 8° collective.
RotorSetup rotor() {
  RotorSetup r;
  r.name = "rotor";
  r.blades = 2;
  r.radius = 1.143;
  r.root_cutout = 0.1905;
  r.chord_root = r.chord_tip = 0.1905;
  r.omega = 1250.0 * 2.0 * kPi / 60.0;
  return r;
}

struct Solved {
  BladeSolution sol;
  Points points;
};

// One solve in hover: onset = wake + other (both along −e3, [m/s]), the wake share given apart.
Solved solve(const std::string& tip_loss, double wake_down, double other_down) {
  BladeElement blade = make_blade(tip_loss);
  const RotorSetup r = rotor();
  blade.initialize(r, FlightCondition{});
  SubStep s;
  RotorState st;
  st.theta0 = deg2rad(8.0);
  blade.set_kinematics(s, st);
  const Eigen::Index n = blade.control_points().cols();
  const Points wake = (-wake_down * r.e3).replicate(1, n);
  const Points onset = wake + (-other_down * r.e3).replicate(1, n);
  Solved out;
  blade.solve(s, onset, wake, out.sol);
  out.points = blade.control_points();
  return out;
}

}  // namespace

// With no wake share (say, a body's downwash only) Prandtl's F has nothing to act on: the loads
// are those without tip loss, bit for bit.
TEST(BladeElementTipLoss, LeavesVelocityInducedByOthersUndivided) {
  const Solved with = solve("prandtl", 0.0, 6.0), without = solve("none", 0.0, 6.0);
  ASSERT_EQ(with.sol.force.cols(), without.sol.force.cols());
  for (Eigen::Index k = 0; k < with.sol.force.cols(); ++k) {
    EXPECT_EQ(with.sol.force.col(k), without.sol.force.col(k)) << "strip " << k;
    EXPECT_EQ(with.sol.inflow(k), without.sol.inflow(k)) << "strip " << k;
  }
}

// With a wake share w and another velocity b (both down the shaft), each strip sees
// λ = (b + w/F)/ΩR, F = (2/π) acos(exp(−N_b(1 − r/R)/(2 (r/R) φ))) at its own inflow angle
// φ = θ − α (Glauert's reading of Prandtl's function). The fixed point in (φ, F) stops at
// |ΔF| < 1e-10, so λ agrees to 1e-8 relative; strips where the zero-lift cap acts are left out.
TEST(BladeElementTipLoss, DividesOnlyTheWakeShareByPrandtlsFunction) {
  const double w = 2.0, b = 1.0;  // [m/s]: λ_w ≈ 0.013, λ_b ≈ 0.007 at ΩR = 149.6 m/s (φ < θ at the root)
  const RotorSetup r = rotor();
  const Solved s = solve("prandtl", w, b);
  int checked = 0;
  for (Eigen::Index k = 0; k < s.sol.stations; ++k) {
    const double x = s.sol.r(k) / r.radius, phi = deg2rad(8.0) - s.sol.alpha(k);
    if (s.sol.alpha(k) < 1e-3) continue;  // capped at zero lift
    const double F = 2.0 / kPi * std::acos(std::exp(-0.5 * r.blades * (1.0 - x) / (x * phi)));
    if (F < 0.05) continue;  // the floor of F
    const double expected = (b + w / F) / r.tip_speed();
    EXPECT_NEAR(s.sol.inflow(k) / expected, 1.0, 1e-8) << "r/R " << x << " F " << F;
    ++checked;
  }
  EXPECT_GE(checked, s.sol.stations - 2);  // all but the outermost strips
}

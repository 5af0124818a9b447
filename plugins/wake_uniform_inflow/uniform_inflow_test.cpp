// Momentum-theory checks of the uniform-inflow wake.
#include "uniform_inflow.hpp"

#include <rotorlab/momentum_theory.hpp>

#include <rotorlab/testing/null_services.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace rotorlab;

namespace {
using rotorlab::test_support::NullServices;

Params params(double relaxation, const std::string& coaxial = "combined") {
  Params p("wake", {});
  p.set("coaxial", coaxial, {});
  p.set("induced_power_factor", 1.0, {});
  p.set("relaxation", relaxation, {});
  // These tests hold C_T fixed (no blades answer the inflow), so the Newton cap of the
  // blade-inflow coupling does not apply: the relaxation is exactly the one given.
  p.set("newton_cap", false, {});
  p.set("axial_extent", 0.5, {});
  p.set("radial_extent", 1.05, {});
  return p;
}

struct OneRotor {
  RotorSetup setup;
  Scene scene;
  OneRotor(double ct) {
    setup.radius = 2.0;
    setup.omega = 100.0;
    scene.rotors.resize(1);
    scene.rotors[0].setup = &setup;
    scene.rotors[0].own_ct = ct;
  }
};
}  // namespace

TEST(UniformInflow, MatchesMomentumTheoryInHover) {
  NullServices s;
  for (double ct : {0.002, 0.00459, 0.008, 0.012}) {
    OneRotor r(ct);
    UniformInflow w(params(1.0), s);
    w.initialize(r.scene);
    w.advance(Step{}, r.scene, VortexElements{});
    const double lambda = std::sqrt(ct / 2.0);
    EXPECT_NEAR(w.inflow_ratio(0), lambda, 1e-6 * lambda);
    // induced power C_Pi = C_T λ_i = C_T^1.5/√2
    EXPECT_NEAR(ct * w.inflow_ratio(0), std::pow(ct, 1.5) / std::sqrt(2.0), 1e-6 * std::pow(ct, 1.5));
    // the velocity on the disk is −λ ΩR e3
    Points x(3, 1);
    x.col(0) = Vec3(1.0, 0.5, 0.0);
    Points u = Points::Zero(3, 1);
    w.add_induced_velocity(x, u);
    EXPECT_NEAR(u(2, 0), -lambda * 200.0, 1e-6 * lambda * 200.0);
    // off the disk: nothing
    x.col(0) = Vec3(3.0, 0.0, 0.0);
    u.setZero();
    w.add_induced_velocity(x, u);
    EXPECT_EQ(u.norm(), 0.0);
  }
}

TEST(UniformInflow, GlauertForwardFlightLimits) {
  // α = 0 closed form: λ_i = sqrt((−μ² + sqrt(μ⁴ + C_T²))/2) (shared/data/README.md §5.7)
  const double ct = 0.012;
  for (double mu : {0.05, 0.15, 0.3}) {
    const double exact = std::sqrt((-mu * mu + std::sqrt(mu * mu * mu * mu + ct * ct)) / 2.0);
    EXPECT_NEAR(rotorlab::glauert_inflow(ct, mu, 0.0), exact, 1e-12);
  }
  // high speed: λ_i → C_T/(2μ), within 0.1 % at μ = 1
  EXPECT_NEAR(rotorlab::glauert_inflow(ct, 1.0, 0.0) / (ct / 2.0), 1.0, 1e-3);
  // axial climb: λ_i = −λ_c/2 + sqrt((λ_c/2)² + C_T/2)
  const double lc = 0.05;
  EXPECT_NEAR(rotorlab::glauert_inflow(ct, 0.0, lc), -lc / 2 + std::sqrt(lc * lc / 4 + ct / 2), 1e-12);
}

TEST(UniformInflow, CoaxialRotorsShareTheCombinedThrust) {
  NullServices s;
  RotorSetup up, lo;
  up.radius = lo.radius = 1.0;
  up.omega = lo.omega = 100.0;
  up.hub = Vec3(0, 0, 0.2);
  Scene scene;
  scene.rotors.resize(2);
  scene.rotors[0].setup = &up;
  scene.rotors[1].setup = &lo;
  scene.rotors[0].own_ct = 0.004;
  scene.rotors[1].own_ct = 0.006;
  UniformInflow comb(params(1.0), s), ind(params(1.0, "independent"), s);
  comb.initialize(scene);
  ind.initialize(scene);
  comb.advance(Step{}, scene, VortexElements{});
  ind.advance(Step{}, scene, VortexElements{});
  EXPECT_NEAR(comb.inflow_ratio(0), std::sqrt(0.01 / 2), 1e-12);
  EXPECT_NEAR(comb.inflow_ratio(1), std::sqrt(0.01 / 2), 1e-12);
  EXPECT_NEAR(ind.inflow_ratio(0), std::sqrt(0.004 / 2), 1e-12);
  EXPECT_NEAR(ind.inflow_ratio(1), std::sqrt(0.006 / 2), 1e-12);
}

// The ABC pair: shafts tilted 4° forward, the upper hub 0.068ℓ = 0.76296 m up the shaft with its
// coordinates rounded to 5 digits (1.6e-4 m = 3e-5 R off the axis). Both rotors must still share
// the pair's thrust (the test before the fix used 1e-6 R, and the ABC rotors each saw only their
// own thrust: half the induced inflow). A real lateral offset of 0.01 R is not a coaxial pair.
TEST(UniformInflow, TiltedCoaxialPairWithRoundedHubsIsOnePair) {
  NullServices s;
  RotorSetup up, lo, off;
  const double tilt = 4.0 * M_PI / 180.0;
  for (RotorSetup* r : {&up, &lo, &off}) {
    r->radius = 5.5;
    r->omega = 36.13;
    r->e3 = Vec3(-std::sin(tilt), 0.0, std::cos(tilt));
  }
  up.hub = Vec3(-0.05322, 0.0, 0.76296);  // the rounded hub of configs/abc before the fix
  off.hub = up.hub + Vec3(0.0, 0.055, 0.0);
  for (RotorSetup* other : {&up, &off}) {
    Scene scene;
    scene.rotors.resize(2);
    scene.rotors[0].setup = other;
    scene.rotors[1].setup = &lo;
    scene.rotors[0].own_ct = 0.006;
    scene.rotors[1].own_ct = 0.006;
    UniformInflow comb(params(1.0), s);
    comb.initialize(scene);
    comb.advance(Step{}, scene, VortexElements{});
    const double ct = other == &up ? 0.012 : 0.006;
    EXPECT_NEAR(comb.inflow_ratio(1), std::sqrt(ct / 2), 1e-12) << (other == &up ? "pair" : "offset");
  }
}

TEST(UniformInflow, RelaxationApproachesTheTargetGeometrically) {
  NullServices s;
  OneRotor r(0.008);
  UniformInflow w(params(0.5), s);
  w.initialize(r.scene);
  for (int i = 0; i < 3; ++i) w.advance(Step{}, r.scene, VortexElements{});
  EXPECT_NEAR(w.inflow_ratio(0), (1 - 0.125) * std::sqrt(0.004), 1e-12);  // 1 − (1−ω)³
}

// Checkpoint: a wake restored from the state of one that took three steps continues bitwise as
// the original (λ after a fourth step), and a state of another rotor count is refused.
TEST(UniformInflow, RestoredStateContinuesBitwise) {
  NullServices s;
  OneRotor r(0.006);
  UniformInflow a(params(0.5), s), b(params(0.5), s);
  a.initialize(r.scene);
  b.initialize(r.scene);
  for (int k = 0; k < 3; ++k) a.advance(Step{}, r.scene, VortexElements{});
  StateWriter w;
  a.save_state(w);
  StateReader in(w.bytes(), "state");
  b.load_state(in);
  EXPECT_TRUE(in.at_end());
  a.advance(Step{}, r.scene, VortexElements{});
  b.advance(Step{}, r.scene, VortexElements{});
  EXPECT_EQ(a.inflow_ratio(0), b.inflow_ratio(0));
  EXPECT_NE(a.inflow_ratio(0), 0.0);
  OneRotor two(0.006);
  two.scene.rotors.resize(2);
  two.scene.rotors[1] = two.scene.rotors[0];
  UniformInflow c(params(0.5), s);
  c.initialize(two.scene);
  StateReader in2(w.bytes(), "state");
  try {
    c.load_state(in2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "state: 'disks' is 1 in the checkpoint, 2 in this case");
  }
}

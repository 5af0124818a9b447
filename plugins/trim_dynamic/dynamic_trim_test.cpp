// The dynamic trim law on plants with a known linear response C = C0 + J θ (+ a 3/rev ripple).
#include "dynamic_trim.hpp"

#include <rotorlab/error.hpp>

#include <rotorlab/testing/null_services.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace rotorlab;

namespace {

using rotorlab::test_support::NullServices;

// Three vehicle targets (CFx, CFz, CMy) driven by three controls; one revolution per second.
struct LinearPlant {
  Scene scene;
  ControlSet controls;
  Eigen::Matrix3d J;
  Eigen::Vector3d c0, target;
  double ripple = 0.0;  // amplitude of a 3/rev disturbance on every target
  static constexpr int kStepsPerRev = 72;
  double dt = 1.0 / kStepsPerRev;
  long n = 0;

  LinearPlant() {
    scene.reference_omega = 2.0 * kPi;
    controls.names = {"collective", "cyclic", "prop"};
    controls.values = Eigen::Vector3d(deg2rad(8.0), 0.0, deg2rad(10.0));
    // coupled, non-symmetric, well conditioned (per rad), magnitudes of a rotor's sensitivities
    J << -0.002, -0.010, -0.004,
          0.040,  0.003,  0.000,
          0.001,  0.004,  0.0008;
    c0 << 0.0005, 0.002, -0.0003;
    target << -0.00072, 0.012, 0.0;
  }
  void evaluate() {
    const double psi = 2.0 * kPi * n * dt;
    const Eigen::Vector3d c = c0 + J * controls.values + Eigen::Vector3d::Constant(ripple * std::sin(3 * psi));
    scene.vehicle.setZero();
    scene.vehicle(0) = c(0);
    scene.vehicle(2) = c(1);
    scene.vehicle(4) = c(2);
  }
  void run(DynamicTrim& law, long steps) {
    for (long k = 0; k < steps; ++k, ++n) {
      evaluate();
      law.update(Step{n, (n + 1) * dt, dt}, scene, controls);
    }
  }
  Eigen::Vector3d theta_star() const { return J.lu().solve(target - c0); }
};

Params params(const LinearPlant& p) {
  Params q("trim", {});
  q.set("targets", std::vector<std::string>{"vehicle.CFx", "vehicle.CFz", "vehicle.CMy"}, {});
  q.set("target", std::vector<double>{p.target(0), p.target(1), p.target(2)}, {});
  q.set("controls", std::vector<std::string>{}, {});
  q.set("time_constant_revs", 1.0, {});
  q.set("tolerance", 1e-8, {});
  q.set("average_revs", 1L, {});
  q.set("perturbation_deg", deg2rad(0.5), {});  // validated values are radians
  q.set("settle_revs", 0.25, {});
  q.set("warmup_revs", 0.0, {});
  q.set("measure_revs", 1L, {});
  q.set("newton_start", true, {});
  q.set("max_jump_deg", deg2rad(20.0), {});
  q.set("max_rate_deg_per_rev", 50.0, {});
  return q;
}

}  // namespace

// Finite differences on a linear plant are exact: the estimated J equals the plant's to round-off
// (relative 1e-9: the perturbation is 0.5 rad here and the loads are O(1e-2), so cancellation
// leaves ~1e-13 absolute), and the Newton jump lands on θ* at once.
TEST(DynamicTrim, EstimatesTheExactSensitivityOfALinearPlant) {
  NullServices s;
  LinearPlant plant;
  DynamicTrim law(params(plant), s);
  law.initialize(plant.scene, plant.controls);
  EXPECT_TRUE(law.estimating());
  // baseline + 3 perturbed controls, each settle 18 + measure 72 steps
  plant.run(law, 4 * (18 + 72));
  ASSERT_FALSE(law.estimating());
  EXPECT_LT((law.sensitivity() - plant.J).norm(), 1e-9 * plant.J.norm());
  EXPECT_LT((plant.controls.values - plant.theta_star()).cwiseAbs().maxCoeff(), 1e-9);
}

// A warm-up lengthens only the baseline's hold: with warmup_revs 1 (72 steps) the estimate is still
// running one step before 4 × (18 + 72) + 72 steps and done, exact, at that step.
TEST(DynamicTrim, WarmupDelaysOnlyTheBaseline) {
  NullServices s;
  LinearPlant plant;
  Params q = params(plant);
  q.set("warmup_revs", 1.0, {});
  DynamicTrim law(q, s);
  law.initialize(plant.scene, plant.controls);
  plant.run(law, 4 * (18 + 72) + 72 - 1);
  EXPECT_TRUE(law.estimating());
  plant.run(law, 1);
  ASSERT_FALSE(law.estimating());
  EXPECT_LT((law.sensitivity() - plant.J).norm(), 1e-9 * plant.J.norm());
}

// With the given gain K = J⁻¹ per revolution (τ = 1 rev) the error obeys e_{n+1} = (1 − Δt/T) e_n
// exactly: after one revolution of 72 steps it is (1 − 1/72)^72 = 0.365310 of the start.
TEST(DynamicTrim, GivenGainRelaxesWithTheDiscreteFirstOrderRate) {
  NullServices s;
  LinearPlant plant;
  Params p = params(plant);
  const Eigen::Matrix3d K = plant.J.inverse();
  std::vector<std::vector<double>> rows(3, std::vector<double>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rows[i][j] = K(i, j);
  p.set("gain", rows, {});
  DynamicTrim law(p, s);
  law.initialize(plant.scene, plant.controls);
  EXPECT_FALSE(law.estimating());
  const Eigen::Vector3d e0 = plant.controls.values - plant.theta_star();
  plant.run(law, LinearPlant::kStepsPerRev);
  const Eigen::Vector3d e1 = plant.controls.values - plant.theta_star();
  const double ratio = std::pow(1.0 - 1.0 / 72.0, 72);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e1(k), ratio * e0(k), 1e-12);
  EXPECT_NEAR(ratio, 0.365310, 1e-6);
}

// A 3/rev ripple of 1e-3 (10% of C_W) on every target: whole-revolution averages still converge
// to the targets (the ripple averages to zero over a revolution) and the flag is raised.
TEST(DynamicTrim, ConvergesOnRevolutionAveragesDespiteARipple) {
  NullServices s;
  LinearPlant plant;
  plant.ripple = 1e-3;
  DynamicTrim law(params(plant), s);
  law.initialize(plant.scene, plant.controls);
  plant.run(law, 30 * LinearPlant::kStepsPerRev);
  const TrimStatus st = law.status();
  ASSERT_EQ(st.targets.size(), 3);
  EXPECT_LT(st.residual, 1e-8);
  EXPECT_TRUE(st.converged);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(st.averages(k), plant.target(k), 1e-8);
  // the ripple in the estimate is one-sided-averaged out: J still within 1e-3 relative
  EXPECT_LT((law.sensitivity() - plant.J).norm(), 1e-3 * plant.J.norm());
}

TEST(DynamicTrim, UnknownTargetComponentIsAConfigErrorWithTheComponents) {
  NullServices s;
  LinearPlant plant;
  Params p = params(plant);
  p.set("targets", std::vector<std::string>{"vehicle.CFx", "fuselage.CFz", "vehicle.CMy"}, {});
  DynamicTrim law(p, s);
  try {
    law.initialize(plant.scene, plant.controls);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no component named 'fuselage'"), std::string::npos) << e.what();
  }
}

// Checkpoint: a law restored in the middle of its finite-difference estimate (1.5 revolutions in)
// continues bitwise as the original: the same controls after 8 more revolutions, through the end of
// the estimate and the Newton jump into the dynamic phase, with the same status.
TEST(DynamicTrim, RestoredStateContinuesBitwise) {
  NullServices s;
  LinearPlant p;
  p.ripple = 1e-4;
  DynamicTrim a(params(p), s);
  a.initialize(p.scene, p.controls);
  p.run(a, LinearPlant::kStepsPerRev * 3 / 2);
  ASSERT_TRUE(a.estimating());
  StateWriter w;
  a.save_state(w);
  LinearPlant q = p;
  DynamicTrim b(params(q), s);
  b.initialize(q.scene, q.controls);
  StateReader in(w.bytes(), "state");
  b.load_state(in);
  EXPECT_TRUE(in.at_end());
  p.run(a, LinearPlant::kStepsPerRev * 8);
  q.run(b, LinearPlant::kStepsPerRev * 8);
  EXPECT_FALSE(b.estimating());
  for (int k = 0; k < 3; ++k) EXPECT_EQ(p.controls.values(k), q.controls.values(k)) << k;
  EXPECT_EQ(a.status().residual, b.status().residual);
  EXPECT_EQ(a.status().converged, b.status().converged);
}

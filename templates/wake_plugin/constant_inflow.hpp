// constant_inflow.hpp — a wake model that induces one constant velocity everywhere: the
// "prescribed inflow" of a wind-tunnel comparison, and the smallest complete rotorlab plugin.
// With it, an untwisted rotor of linear lift a in hover has the closed-form thrust
//   C_T = (σ a / 2)(θ/3 − λ/2),  λ = −v_z / (ΩR)   (Leishman, Principles of Helicopter
// Aerodynamics, 2nd ed., §3.1), which tests/sdk/out_of_tree_plugin.sh checks.
#pragma once
#include <rotorlab/params.hpp>
#include <rotorlab/services.hpp>
#include <rotorlab/wake_model.hpp>

class ConstantInflow final : public rotorlab::WakeModel {
 public:
  static rotorlab::ParamSchema schema() {
    rotorlab::ParamSchema s("A constant induced velocity, for wind-tunnel comparisons.");
    s.required<rotorlab::Vec3>("velocity", "Induced velocity, global frame", "m/s");
    return s;
  }
  ConstantInflow(const rotorlab::Params& p, const rotorlab::Services&) : v_(p.get<rotorlab::Vec3>("velocity")) {}
  void initialize(const rotorlab::Scene&) override {}
  void advance(const rotorlab::Step&, const rotorlab::Scene&, const rotorlab::VortexElements&) override {}
  // Checkpoint and restart: the state a restart needs (none here: v_ comes from the parameters).
  void save_state(rotorlab::StateWriter&) const override {}
  void load_state(rotorlab::StateReader&) override {}
  void add_induced_velocity(rotorlab::PointsIn, rotorlab::PointsOut out) const override {
    out.colwise() += v_;  // ADD into out; const and thread-safe
  }

 private:
  rotorlab::Vec3 v_;
};

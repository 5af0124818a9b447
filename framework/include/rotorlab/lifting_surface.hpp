// rotorlab/lifting_surface.hpp — the interface of blade models (strip theory, Weissinger-L).
//
// One LiftingSurface object represents all blades of one rotor. Each blade sub-step the kernel
//  1. sets the kinematics (azimuth, pitch inputs) — set_kinematics();
//  2. evaluates the onset velocity at control_points(): V∞ + wake + bodies + other surfaces;
//  3. calls solve(), which includes the surface's own self-influence and fills a BladeSolution;
//     it also gets the wake model's share of the onset, so that a correction meant for the rotor's
//     own momentum inflow (Prandtl's tip loss in strip theory) acts on that share only and not on
//     the velocity the bodies or the other rotors' blades induce;
//  4. collects release(): the shed and trailed vorticity that leaves the surface's near lattice.
// As a VelocitySource it induces the velocity of its bound vortices and unreleased near lattice,
// so the other rotor of a coaxial pair and the bodies feel the blades passing.
#pragma once
#include <rotorlab/conventions.hpp>
#include <rotorlab/rotor.hpp>
#include <rotorlab/state.hpp>
#include <rotorlab/types.hpp>
#include <rotorlab/velocity_source.hpp>

namespace rotorlab {

class ROTORLAB_VISIBLE LiftingSurface : public VelocitySource {
 public:
  /// Called once with the rotor this surface models and the flight condition.
  virtual void initialize(const RotorSetup& rotor, const FlightCondition& flight) = 0;
  /// Positions the blades at the end of sub-step s.
  virtual void set_kinematics(const SubStep& s, const RotorState& state) = 0;
  /// Where the onset velocity is needed (3×N, global [m]); valid after set_kinematics().
  virtual const Points& control_points() const = 0;
  /// Solves the blade loads for the onset velocity (external only) at control_points(). `wake` is
  /// the part of `onset` the wake model induces (3×N, zero without a wake): under a momentum-theory
  /// wake (uniform_inflow) the rotor's own inflow, or its coaxial group's.
  virtual void solve(const SubStep& s, PointsIn onset, PointsIn wake, BladeSolution& out) = 0;
  /// Appends vorticity leaving the surface since the last call (empty for strip theory).
  virtual void release(VortexElements& out) {}
  /// The near wake this surface keeps (valid after initialize); none for strip theory. The kernel
  /// copies it into RotorSetup::near_wake for the wake model and refuses a closure the wake model
  /// cannot continue (WakeModel::required_closure).
  virtual NearWake near_wake() const { return {}; }
  /// Checkpoint and restart (rotorlab/state.hpp, docs/design.md §Checkpoint and restart):
  /// save_state writes every value a restart needs to continue bitwise identically (lattice rows,
  /// section history), after a wake step; caches are not written but rebuilt from the state.
  /// load_state reads the same entries back into an object built and initialized from the same case
  /// (it replaces what initialize set).
  virtual void save_state(StateWriter& out) const = 0;
  virtual void load_state(StateReader& in) = 0;
  /// Default: a strip-theory surface induces nothing on others.
  void add_induced_velocity(PointsIn, PointsOut) const override {}
};

}  // namespace rotorlab

// rotorlab/body.hpp — the interface of non-rotating bodies (panel fuselage, tailplane).
//
// A body is solved once per wake step for the onset velocity at its control points (freestream +
// wake + lifting surfaces + other bodies), reports its loads, may release wake vorticity (a Kutta
// edge) and, as a VelocitySource, induces velocity on everything else.
#pragma once
#include <rotorlab/conventions.hpp>
#include <rotorlab/state.hpp>
#include <rotorlab/types.hpp>
#include <rotorlab/velocity_source.hpp>
#include <rotorlab/vtk_xml.hpp>

#include <string>
#include <vector>

namespace rotorlab {

/// What the kernel tells a body when it is built.
struct BodySetup {
  std::string name;               ///< YAML key
  CoefficientBasis basis;         ///< main-rotor basis (for C'_p)
  Vec3 reference_point = Vec3::Zero();  ///< moment reference point [m]
  double reference_omega = 0.0;   ///< main-rotor Ω [rad/s] (for azimuth-resolved output)
};

class ROTORLAB_VISIBLE Body : public VelocitySource {
 public:
  virtual void initialize(const BodySetup& setup, const FlightCondition& flight) = 0;
  /// Points where the onset velocity is needed (3×N, global [m]).
  virtual const Points& control_points() const = 0;
  /// Solves for the onset velocity (external only) at control_points().
  virtual void solve(const Step& step, PointsIn onset) = 0;
  /// Appends vorticity shed since the last call (Kutta edge), if any.
  virtual void release(VortexElements& out) {}
  /// Loads of the last solve: force [N], moment [N m] about loads().point, global frame.
  virtual Loads loads() const = 0;
  /// Writes surface output (C'_p, strengths) into `dir` (the run's body/ folder); called at the end.
  virtual void write_output(const std::string& dir) const {}
  /// Describes the surface and its present results (C_p, C'_p means and last values, strengths)
  /// as a dataset for a VTK snapshot (docs/output.md: DIR/vtk/body_<name>_<step>.vtp, listed in
  /// DIR/vtk/body_<name>.pvd): fills `out` and returns true; false when it has none. Called after
  /// the step's solve every output.vtk_every_steps steps and after the last one.
  virtual bool snapshot(VtkDataset& out) const { return false; }
  /// Sets inside[i] = 1 for each point (3×N, global [m]) inside the body's closed surfaces and leaves
  /// the other entries alone (a wake keeps its vorticity out of there). Default: no interior.
  virtual void mark_interior(PointsIn points, std::vector<char>& inside) const {}
  /// Checkpoint and restart (rotorlab/state.hpp, docs/design.md §Checkpoint and restart):
  /// save_state writes every value a restart needs to continue bitwise identically (strengths and
  /// their history, statistics), after a wake step; caches are not written but rebuilt from the
  /// state. load_state reads the same entries back into an object built and initialized from the
  /// same case (it replaces what initialize set).
  virtual void save_state(StateWriter& out) const = 0;
  virtual void load_state(StateReader& in) = 0;
};

}  // namespace rotorlab

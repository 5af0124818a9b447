// rotorlab/wake_model.hpp — the interface of wake models (uniform inflow, prescribed wake, VTM).
//
// A wake model owns the vorticity that has left the lifting surfaces and bodies. Each wake step
// the kernel hands it the vortex elements released during the step's blade sub-steps
// (reference study §2.7: the wake receives the sum of the m sub-steps) and the current Scene;
// between steps it is a VelocitySource evaluated at blade control points, panel centroids and
// probes. Models that do not transport vorticity (uniform inflow) ignore the released elements.
#pragma once
#include <rotorlab/scene.hpp>
#include <rotorlab/state.hpp>
#include <rotorlab/types.hpp>
#include <rotorlab/velocity_source.hpp>
#include <rotorlab/vtk_xml.hpp>

#include <string>
#include <utility>
#include <vector>

namespace rotorlab {

/// Named scalars that describe a wake's state at the end of a run (cell counts, deleted vorticity),
/// written to summary.json under "wake"; names carry their unit as a suffix where they have one.
using WakeDiagnostics = std::vector<std::pair<std::string, double>>;

class ROTORLAB_VISIBLE WakeModel : public VelocitySource {
 public:
  /// Called once, after every rotor and body exists, before the first step.
  virtual void initialize(const Scene& scene) = 0;
  /// Advances the wake over `step` (released: elements shed/trailed during the step).
  virtual void advance(const Step& step, const Scene& scene, const VortexElements& released) = 0;
  /// true when the wake itself carries each blade's tip vortex (prescribed wake, VTM): blade models
  /// must then not add a tip-loss correction, which would count the tip vortices twice. The kernel
  /// passes it to the blade models as RotorSetup::wake_resolves_tip_vortices.
  virtual bool resolves_tip_vortices() const { return false; }
  /// true when the wake makes the released elements its own vorticity (VTM). Between their release
  /// by a surface (in LiftingSurface::set_kinematics) and advance() at the end of the wake step the
  /// kernel then holds them "in transit" and adds their velocity (straight segments, Vatistas
  /// core) to every onset evaluation, so that a released row is always in exactly one place; at
  /// advance() it hands them over and stops counting them. false: the wake represents the vorticity
  /// behind the near lattice its own way (prescribed filaments from the start age) or not at all.
  virtual bool takes_released() const { return false; }
  /// How a blade model's near lattice must end for this wake to continue it (RotorSetup::near_wake):
  /// kOpen when the wake starts its own trailed filaments at the lattice's end (prescribed wake: a
  /// kept shed side would be a spurious spanwise vortex), kClosed when it takes the released rows
  /// (VTM: an open end would drop each row's last shed vortex), kAny when it ignores them.
  enum class Closure { kAny, kOpen, kClosed };
  virtual Closure required_closure() const { return Closure::kAny; }
  /// Writes model-specific output files (geometry, fields) into `dir` (the run's wake/ folder);
  /// called at the end.
  virtual void write_output(const std::string& dir, const Scene& scene) const {}
  /// Describes the wake's present state as a dataset for a VTK snapshot (docs/output.md, the
  /// kernel writes it as DIR/vtk/wake_<step>.vtp|.vtu and lists it in DIR/vtk/wake.pvd): fills
  /// `out`, which may be set to either kind, and returns true; false when the model has no
  /// geometry to show (uniform inflow). Called after advance() every output.vtk_every_steps steps
  /// and after the last one.
  virtual bool snapshot(const Scene& scene, VtkDataset& out) const { return false; }
  /// Appends the wake's diagnostics (see WakeDiagnostics); called at the end.
  virtual void diagnostics(WakeDiagnostics& out) const {}
  /// Checkpoint and restart (rotorlab/state.hpp, docs/design.md §Checkpoint and restart):
  /// save_state writes every value a restart needs to continue bitwise identically (filaments,
  /// cells, inflow and relaxation history), after a wake step; caches are not written but rebuilt
  /// from the state. load_state reads the same entries back into an object built and initialized
  /// from the same case (it replaces what initialize set).
  virtual void save_state(StateWriter& out) const = 0;
  virtual void load_state(StateReader& in) = 0;
};

}  // namespace rotorlab

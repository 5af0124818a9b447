// rotorlab/trim_law.hpp — the interface of trim laws (fixed controls, thrust, whole-vehicle).
//
// Trim acts on the vehicle's named control vector (e.g. "upper.theta0", or "collective_mean"
// mixed into rotor inputs by the `vehicle.mixing` block). After every wake step the kernel passes
// the Scene (component and vehicle coefficients of that step) and the controls; the law moves
// them (reference study eqs. 2.24–2.29: dθ/dt = K (C_F* − C_F)). The law reports its residual,
// judged on averages over whole revolutions, and whether it has converged.
#pragma once
#include <rotorlab/scene.hpp>
#include <rotorlab/state.hpp>
#include <rotorlab/types.hpp>

#include <string>
#include <vector>

namespace rotorlab {

/// Named controls, values in radians.
struct ControlSet {
  std::vector<std::string> names;
  Eigen::VectorXd values;
  int index(const std::string& n) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    return -1;
  }
};

struct TrimStatus {
  bool has_targets = false;          ///< false for fixed controls
  bool converged = false;
  double residual = 0.0;             ///< max |target − average| over trimmed components [-]
  double tolerance = 0.0;            ///< the law's convergence tolerance on `residual` [-]
  std::vector<std::string> target_names;
  Eigen::VectorXd targets, averages; ///< per trimmed quantity
};

class ROTORLAB_VISIBLE TrimLaw {
 public:
  virtual ~TrimLaw() = default;
  /// Called once before the first step with the initial controls.
  virtual void initialize(const Scene& scene, const ControlSet& controls) {}
  /// Updates `controls` after `step` from the loads in `scene`.
  virtual void update(const Step& step, const Scene& scene, ControlSet& controls) = 0;
  virtual TrimStatus status() const = 0;
  /// Checkpoint and restart (rotorlab/state.hpp, docs/design.md §Checkpoint and restart):
  /// save_state writes every value a restart needs to continue bitwise identically (integrators,
  /// averaging windows), after a wake step; caches are not written but rebuilt from the state.
  /// load_state reads the same entries back into an object built and initialized from the same case
  /// (it replaces what initialize set).
  virtual void save_state(StateWriter& out) const = 0;
  virtual void load_state(StateReader& in) = 0;
};

}  // namespace rotorlab

// dynamic_trim.hpp — whole-vehicle dynamic trim on named controls and named targets.
//
// The reference study's trim (§2.8, eqs. 2.24–2.29) is a first-order dynamic system on the pitch
// controls θ,
//   dθ/dt = f(θ) = K (C_F* − C_F),                                              (2.24, 2.26)
// with C_F the instantaneous load coefficients (eq. 2.28; here any named coefficients of the
// Scene, e.g. `vehicle.CMy`, `upper.CT`) and C_F* the prescribed targets (eq. 2.27, e.g.
// [−C_D, C_W, 0, 0, 0] for CFx, CFz, CMx, CMy, CMz with the lateral force untrimmed). The aircraft
// is trimmed when the long-term averages satisfy C_F* − C_F^av = 0 (eq. 2.29); convergence is
// judged on the average over the last `average_revs` whole reference-rotor revolutions.
//
// The controls are the vehicle's named controls (`vehicle.controls`, mixed into rotor inputs by
// `vehicle.mixing`, e.g. mean and differential collective θ̄0 = (θ0ᵘ + θ0ˡ)/2, Δθ0 = (θ0ᵘ − θ0ˡ)/2,
// shared cyclic, propulsor collective), so the control set, targets and K are all YAML.
//
// Gain matrix K (controls × targets), one of:
//  - `gain`: K given directly, in rad per revolution per unit coefficient (dθ/dt = K ΔC / T_rev);
//  - `sensitivity`: J = ∂C/∂θ (targets × controls, per rad); K = J⁺ / τ;
//  - neither: J estimated at start by forward finite differences — hold the controls for
//    `settle_revs` (the baseline `warmup_revs` longer, for a wake's start-up), average over
//    `measure_revs`, then perturb each control in turn by
//    `perturbation_deg` (J_:k = (C_k − C_0)/δ) — then K = J⁺ / τ,
// where J⁺ is the Moore–Penrose pseudo-inverse (least squares when there are more targets than
// controls, minimum norm when fewer) and τ = `time_constant_revs` revolutions. For a linear
// plant C = C0 + J θ the closed loop is dC/dt = (C* − C)/τ: each target relaxes exponentially
// with time constant τ, decoupled. With an estimated J an optional Newton jump
// θ ← θ + J⁺ (C* − C_0) (clipped to `max_jump_deg`) starts the dynamic phase near trim; the
// control rate is clipped to `max_rate_deg_per_rev` per revolution in every case.
#pragma once
#include <rotorlab/params.hpp>
#include <rotorlab/services.hpp>
#include <rotorlab/trim_law.hpp>

#include "trim_quantity.hpp"

#include <deque>
#include <string>
#include <vector>

class DynamicTrim final : public rotorlab::TrimLaw {
 public:
  static rotorlab::ParamSchema schema();
  DynamicTrim(const rotorlab::Params& p, const rotorlab::Services& s);

  void initialize(const rotorlab::Scene& scene, const rotorlab::ControlSet& controls) override;
  void update(const rotorlab::Step& step, const rotorlab::Scene& scene, rotorlab::ControlSet& controls) override;
  rotorlab::TrimStatus status() const override;
  void save_state(rotorlab::StateWriter& out) const override;
  void load_state(rotorlab::StateReader& in) override;

  /// Sensitivity J = ∂C/∂θ (targets × controls, per rad): given, estimated, or empty until known.
  const Eigen::MatrixXd& sensitivity() const { return sens_; }
  /// Gain K (controls × targets) in rad/s per unit coefficient, once known.
  const Eigen::MatrixXd& gain() const { return gain_; }
  bool estimating() const { return phase_ >= 0; }

 private:
  void finish_estimate(rotorlab::ControlSet& controls);
  Eigen::VectorXd measure(const rotorlab::Scene& scene) const;
  template <class A, class S>
  static void state_io(A& a, S& s);

  const rotorlab::Services& services_;
  rotorlab::Params loc_;  // for errors pointing at the YAML
  std::vector<std::string> target_names_, control_names_;
  Eigen::VectorXd target_;
  std::vector<std::vector<double>> gain_yaml_, sens_yaml_;
  double tau_revs_, tol_, delta_, settle_revs_, warmup_revs_, max_rate_rev_, max_jump_;
  int measure_revs_, average_revs_;
  bool newton_;

  std::vector<TrimQuantity> q_;
  std::vector<int> ctrl_;          // indices of the trimmed controls in the ControlSet
  Eigen::MatrixXd sens_, gain_;    // J (per rad), K (rad/s per unit coefficient)
  long steps_per_rev_ = 0;         // of the reference rotor (set at the first update)
  double t_rev_ = 0.0;             // reference revolution period [s]
  // finite-difference estimate: phase −1 done, 0 baseline, k ≥ 1 control k−1 perturbed
  int phase_ = -1;
  long phase_step_ = 0;
  Eigen::VectorXd acc_, base_, theta_start_, last_;
  long n_acc_ = 0;
  std::deque<Eigen::VectorXd> window_;  // target quantities over the convergence window
};

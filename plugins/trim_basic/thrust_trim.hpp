// thrust_trim.hpp — collective trim to a thrust target, with torque balance for coaxial rotors.
//
// Controls: `<rotor>.theta0` of each trimmed rotor (the default vehicle controls). Written with
// the mean collective θ̄0 and, for a coaxial pair, the differential collective Δθ0
// (θ0ᵘ = θ̄0 + Δθ0, θ0ˡ = θ̄0 − Δθ0), the law is the first-order dynamic system of the reference
// study's trim (eqs. 2.24–2.26) restricted to two targets:
//   dθ̄0/dt = (C_T* − C_T) / (J_T τ),   dΔθ0/dt = (0 − C_Mz) / (J_Q τ),
// with C_T the sum of the trimmed rotors' thrust coefficients, C_Mz the vehicle yawing moment
// coefficient, τ = time_constant_revs reference-rotor revolutions, and the sensitivities estimated
// from blade-element momentum theory (Leishman, Principles of Helicopter Aerodynamics, §3.1–3.3):
//   J_T = ∂C_T/∂θ̄0 = Σ_rotors (σa/6)/(1 + σa/(16 λ)),  λ = sqrt(C_T*/2) per disk (combined thrust),
//   J_Q = ∂C_Mz/∂Δθ0 = −Σ_r s_r (e3·z) (3/2) λ ∂C_T,r/∂θ0,   s_r = rotor sense (±1)
// (∂C_Q/∂θ0 ≈ (3/2) λ ∂C_T/∂θ0 from C_Q ≈ κ C_T^{3/2}/√2 + σC_d0/8). Their errors only change the
// convergence rate. Convergence is judged on averages over the last whole revolution:
// |C_T* − C_T| ≤ tolerance and |C_Mz| ≤ tolerance.
#pragma once
#include <rotorlab/params.hpp>
#include <rotorlab/services.hpp>
#include <rotorlab/trim_law.hpp>

#include <deque>

class ThrustTrim final : public rotorlab::TrimLaw {
 public:
  static rotorlab::ParamSchema schema();
  ThrustTrim(const rotorlab::Params& p, const rotorlab::Services& s);
  void initialize(const rotorlab::Scene& scene, const rotorlab::ControlSet& controls) override;
  void update(const rotorlab::Step& step, const rotorlab::Scene& scene, rotorlab::ControlSet& controls) override;
  rotorlab::TrimStatus status() const override;
  void save_state(rotorlab::StateWriter& out) const override;
  void load_state(rotorlab::StateReader& in) override;

 private:
  template <class A, class S>
  static void state_io(A& a, S& s);
  double target_, tau_revs_, tol_, lift_slope_;
  std::vector<std::string> names_;
  bool torque_ = true;
  std::vector<int> rotor_idx_, ctrl_idx_;
  std::vector<int> sense_;  // s_r (e3·z) of each trimmed rotor
  double jt_ = 0, jq_ = 0, tau_ = 1;
  long steps_per_rev_ = 1;
  std::deque<std::pair<double, double>> window_;  // (C_T, C_Mz) over the last revolution
  rotorlab::Params loc_;  // for error messages pointing at the YAML
};

// dynamic_stall.hpp — Gormont's dynamic-stall model (Boeing-Vertol), optional for weissinger_l.
//
// Gormont (1973, "A mathematical model of unsteady aerodynamics and radial flow for application
// to helicopter rotors", USAAMRDL TR 72-67), as summarised by Leishman (Principles of Helicopter
// Aerodynamics, 2nd ed., §9.14) and Johnson (Rotorcraft Aeromechanics, 2013, §16.x) [L, to check
// against the originals]: a pitching section stalls late on the up-stroke and re-attaches late on
// the down-stroke. The static table is read at a reference angle that lags the actual angle:
//   S = (|c α̇ / (2U)|)^½,  Δα = K1 γ S,  K1 = 1 (α̇ ≥ 0), −½ (α̇ < 0),  α_ref = α − Δα,
//   C_l = C_l,static(α_ref) (α − α0)/(α_ref − α0),  C_d = C_d,static(α_ref,M),  C_m = C_m,static(α_ref,M),
// with γ_L = 1.4 − 6 (0.06 − t/c) for lift and γ_M = 1 − 2.5 (0.06 − t/c) for drag and moment
// (low-Mach constants). In the linear range C_l = a(α − α0) is returned unchanged (exactly); past
// stall the up-stroke lift overshoots the static maximum and the loop C_l(α) runs clockwise, the
// published behaviour of oscillating NACA 0012 sections in deep stall (McAlister, Pucci, McCroskey
// & Carr 1982, NASA TM-84245). Applied only for |α| ≤ 45° (forward flow); α̇ comes from the
// committed α of the previous sub-step.
#pragma once
#include <rotorlab/airfoil.hpp>
#include <rotorlab/state.hpp>

#include <Eigen/Core>
#include <functional>

namespace rotorlab::wl {

class GormontStall {
 public:
  using Static = std::function<AirfoilCoefficients(double alpha, double mach)>;
  /// panels: number of sections; thickness t/c; alpha0: zero-lift angle of the section [rad].
  void configure(int panels, double thickness, double alpha0);
  bool enabled() const { return enabled_; }
  /// Dynamic coefficients of panel p at α [rad], M, speed U [m/s], chord c [m].
  AirfoilCoefficients at(int p, double alpha, double mach, double speed, double chord,
                         const Static& table) const;
  /// Stores the converged α of all panels at time t [s] (for α̇ at the next step).
  void commit(const Eigen::VectorXd& alpha, double time);
  /// Checkpoint: the committed α, its time and step.
  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

 private:
  bool enabled_ = false;
  double gamma_l_ = 1.76, gamma_m_ = 1.15, alpha0_ = 0.0;
  Eigen::VectorXd alpha_prev_;
  double time_prev_ = 0.0, dt_ = 0.0;
  bool has_prev_ = false;
};

/// Zero-lift angle of a table near α = 0 at Mach M (bisection in −10…10°; 0 if no sign change).
double zero_lift_angle(const AirfoilTable& t, double mach);

}  // namespace rotorlab::wl

// uniform_inflow.hpp — momentum-theory uniform inflow over each rotor disk.
//
// Each rotor (or coaxial group) induces a uniform velocity v_i = −κ λ_i ΩR e3 at points on its
// disk, with λ_i solved from the rotor's current thrust by Glauert's momentum theory
// (Glauert 1926, ARC R&M 1026; Leishman, Principles of Helicopter Aerodynamics, 2nd ed., §2.14):
//   λ_i = C_T / (2 sqrt(μ² + (λ_c + λ_i)²)),
//   μ = |V∞ − (V∞·e3)e3| / (ΩR),  λ_c = −V∞·e3 / (ΩR),  C_T = T/(ρπR²(ΩR)²) on the rotor's basis.
// Hover: λ_i = sqrt(C_T/2), induced power C_Pi = C_T λ_i = C_T^{3/2}/√2. The equation is solved
// by Newton iteration each wake step from the thrust of the last step, and under-relaxed in time
// (λ ← λ + ω (λ_new − λ)) so that the rotor–inflow coupling converges.
//
// Coaxial rotors (parallel shafts on one axis): with `coaxial: combined` (default) both rotors
// see the momentum inflow of their combined thrust, C_T = C_Tu + C_Tl, as if one rotor of the
// combined solidity (Harrington 1951, NACA TN 2318, whose own theory treats the coaxial rotor as
// one rotor of the combined solidity; Leishman & Syal 2008, J. AHS 53(1), "Figure of merit
// definition for coaxial rotors", eq. for the coaxial as an equivalent single rotor). With
// `independent` each rotor sees only its own thrust.
//
// Which disk a point belongs to: the rotor whose disk plane is nearest among those with
// |axial distance| ≤ axial_extent·R and radial distance ≤ radial_extent·R; other points get no
// induced velocity. Released vorticity is ignored (this wake transports nothing).
#pragma once
#include <rotorlab/params.hpp>
#include <rotorlab/services.hpp>
#include <rotorlab/wake_model.hpp>

#include <vector>

class UniformInflow final : public rotorlab::WakeModel {
 public:
  static rotorlab::ParamSchema schema();
  UniformInflow(const rotorlab::Params& p, const rotorlab::Services& s);

  void initialize(const rotorlab::Scene& scene) override;
  void advance(const rotorlab::Step& step, const rotorlab::Scene& scene,
               const rotorlab::VortexElements& released) override;
  void add_induced_velocity(rotorlab::PointsIn points, rotorlab::PointsOut out) const override;
  void save_state(rotorlab::StateWriter& out) const override;
  void load_state(rotorlab::StateReader& in) override;

  /// Current induced inflow ratio λ_i of rotor i (before κ).
  double inflow_ratio(std::size_t i) const { return disks_[i].lambda_i; }

 private:
  struct Disk {
    rotorlab::Vec3 hub, e3;
    double radius = 1, tip_speed = 1;
    int group = 0;
    double lambda_i = 0;
    double residual = 0;  ///< target − λ of the previous step
    double omega = 0;     ///< relaxation of the previous step (0: none yet)
  };
  template <class A, class S>
  static void state_io(A& a, S& s);
  std::vector<Disk> disks_;
  bool combined_ = true;
  double kappa_ = 1.0, relaxation_ = 0.5, axial_extent_ = 0.5, radial_extent_ = 1.05;
  bool newton_cap_ = true;  // cap the relaxation at the coupling's Newton step
};

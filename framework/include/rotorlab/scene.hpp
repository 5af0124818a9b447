// rotorlab/scene.hpp — the kernel's read-only view of the simulation, given to wake models and
// trim laws: flight condition, coefficient basis, rotors with their current state and last loads,
// other components' loads, and the vehicle's force and moment coefficients.
#pragma once
#include <rotorlab/conventions.hpp>
#include <rotorlab/rotor.hpp>
#include <rotorlab/types.hpp>

#include <functional>
#include <string>
#include <vector>

namespace rotorlab {

/// Loads of one component at the last completed step, dimensional and as coefficients.
struct ComponentLoads {
  std::string name;          ///< component name ("upper", "fuselage", ...)
  std::string kind;          ///< "rotor" or "body"
  Loads loads;               ///< [N], [N m] about the scene reference point, power [W]
  double ct = 0.0;           ///< rotors: thrust along e3 / (ρA(ΩR)²), reference basis [-]
  double cp = 0.0;           ///< rotors: power coefficient, reference basis [-]
  Coeff6 cf = Coeff6::Zero();  ///< [CFx, CFy, CFz, CMx, CMy, CMz] about the reference point
};

struct RotorView {
  const RotorSetup* setup = nullptr;
  RotorState state;          ///< at the end of the last step
  ComponentLoads loads;      ///< last step's loads (zero before the first solve)
  double own_ct = 0.0;       ///< thrust coefficient on the rotor's OWN basis ρπR²(ΩR)² [-]
  /// The blade solution of the last sub-step (sectional Γ, loads, inflow), or nullptr before the
  /// first solve. Valid during WakeModel::advance and TrimLaw::update.
  const BladeSolution* solution = nullptr;
};

/// Velocity of everything except the wake model: freestream + lifting surfaces (bound vortices and
/// near lattices) + bodies, added at the given points [m/s]. Set by the kernel before
/// WakeModel::initialize; a free wake (VTM) convects its vorticity with this plus its own
/// induced velocity.
using ExternalVelocity = std::function<void(PointsIn points, PointsOut out)>;

/// Marks the points (3×N) that lie inside any body: inside[i] = 1 (others left alone). Set by the
/// kernel from Body::mark_interior before WakeModel::initialize; a grid wake (VTM) removes the
/// vorticity that its transport carries into a body.
using InteriorTest = std::function<void(PointsIn points, std::vector<char>& inside)>;

struct Scene {
  double time = 0.0;              ///< [s]
  long step = 0;                  ///< steps completed
  FlightCondition flight;
  CoefficientBasis basis;         ///< main-rotor basis
  Vec3 reference_point = Vec3::Zero();  ///< moment reference point, global [m]
  double reference_omega = 0.0;   ///< Ω of the reference rotor [rad/s] (0: no rotor)
  std::vector<RotorView> rotors;
  std::vector<ComponentLoads> bodies;
  Coeff6 vehicle = Coeff6::Zero();  ///< vehicle C_F about the reference point, last step
  ExternalVelocity external_velocity;  ///< out += u_external(points) (see ExternalVelocity)
  InteriorTest body_interior;          ///< marks points inside bodies (see InteriorTest)
  const RotorView* rotor(const std::string& name) const {
    for (const auto& r : rotors)
      if (r.setup && r.setup->name == name) return &r;
    return nullptr;
  }
};

}  // namespace rotorlab

// rotorlab/momentum_theory.hpp — Glauert's momentum theory for the mean induced inflow of a rotor.
//
//   λ_i = C_T / (2 sqrt(μ² + (λ_c + λ_i)²))
// (Glauert 1926, ARC R&M 1026; Leishman, Principles of Helicopter Aerodynamics, 2nd ed., §2.14),
// with μ the advance ratio in the disk plane, λ_c the axial (climb) inflow ratio, positive down
// through the disk, and C_T on the rotor's own basis ρπR²(ΩR)². Limits: hover λ_i = sqrt(C_T/2);
// axial climb λ_i = −λ_c/2 + sqrt(λ_c²/4 + C_T/2); high speed λ_i → C_T/(2μ).
// Solved by Newton iteration from min(sqrt(|C_T|/2), |C_T|/(2μ)); the sign follows C_T.
//
// Coaxial pairs: two rotors share one momentum disk (the combined-disk model, Leishman §2.4 and
// Leishman & Syal 2008) when their shafts are parallel and the hubs lie on one shaft axis; the
// tolerance, 1e-3 R laterally and 4.5e-5 rad in angle, absorbs hub coordinates rounded in input files
// (a 5-digit ABC hub is 1.6e-4 m off its tilted axis), far below any real lateral offset.
#pragma once
#include <algorithm>
#include <cmath>

#include "rotorlab/types.hpp"

namespace rotorlab {

/// True when rotor a (hub, unit shaft axis e3) and rotor b share one shaft axis (see above).
inline bool on_one_shaft_axis(const Vec3& hub_a, const Vec3& e3_a, const Vec3& hub_b,
                              const Vec3& e3_b, double radius) {
  const Vec3 dh = hub_a - hub_b;
  const bool parallel = std::abs(std::abs(e3_a.dot(e3_b)) - 1.0) < 1e-9;  // angle ≲ 4.5e-5 rad
  return parallel && (dh - dh.dot(e3_b) * e3_b).norm() < 1e-3 * radius;
}

inline double glauert_inflow(double ct, double mu, double lambda_c) {
  const double act = std::abs(ct);
  if (act == 0.0) return 0.0;
  double l = std::sqrt(act / 2.0);
  if (mu > 0) l = std::min(l, act / (2.0 * mu));
  for (int it = 0; it < 100; ++it) {
    const double s = std::sqrt(mu * mu + (lambda_c + l) * (lambda_c + l));
    const double f = l - act / (2.0 * s);
    const double df = 1.0 + act * (lambda_c + l) / (2.0 * s * s * s);
    double nl = l - f / df;
    if (nl <= 0) nl = 0.5 * l;
    const bool done = std::abs(nl - l) < 1e-15;
    l = nl;
    if (done) break;
  }
  return ct >= 0 ? l : -l;
}

}  // namespace rotorlab

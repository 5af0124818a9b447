// dynamic_stall.cpp — Gormont / Boeing-Vertol dynamic stall (see dynamic_stall.hpp).
#include "dynamic_stall.hpp"

#include <rotorlab/conventions.hpp>

#include <cmath>

namespace rotorlab::wl {

void GormontStall::configure(int panels, double thickness, double alpha0) {
  enabled_ = true;
  gamma_l_ = 1.4 - 6.0 * (0.06 - thickness);
  gamma_m_ = 1.0 - 2.5 * (0.06 - thickness);
  alpha0_ = alpha0;
  alpha_prev_.setZero(panels);
  dt_ = 0.0;
  has_prev_ = false;
}

AirfoilCoefficients GormontStall::at(int p, double alpha, double mach, double speed, double chord,
                                     const Static& table) const {
  if (!enabled_ || !(dt_ > 0.0) || std::abs(alpha) > deg2rad(45.0) || !(speed > 0.0))
    return table(alpha, mach);
  const double adot = (alpha - alpha_prev_(p)) / dt_;
  const double S = std::sqrt(std::abs(chord * adot / (2.0 * speed)));
  const double k1 = adot >= 0.0 ? 1.0 : -0.5;
  const double aref_l = alpha - k1 * gamma_l_ * S, aref_m = alpha - k1 * gamma_m_ * S;
  AirfoilCoefficients c = table(aref_m, mach);
  const double den = aref_l - alpha0_;
  if (std::abs(den) > 1e-6) c.cl = table(aref_l, mach).cl * (alpha - alpha0_) / den;
  else c.cl = table(alpha, mach).cl;
  return c;
}

void GormontStall::commit(const Eigen::VectorXd& alpha, double time) {
  if (!enabled_) return;
  dt_ = has_prev_ && alpha_prev_.size() == alpha.size() ? time - time_prev_ : 0.0;
  has_prev_ = true;
  alpha_prev_ = alpha;
  time_prev_ = time;
}

void GormontStall::save_state(StateWriter& out) const {
  out.put("alpha_prev", alpha_prev_);
  out.put("time_prev", time_prev_);
  out.put("dt", dt_);
  out.put("has_prev", has_prev_);
}

void GormontStall::load_state(StateReader& in) {
  in.get("alpha_prev", alpha_prev_);
  in.get("time_prev", time_prev_);
  in.get("dt", dt_);
  in.get("has_prev", has_prev_);
}

double zero_lift_angle(const AirfoilTable& t, double mach) {
  double a = deg2rad(-10.0), b = deg2rad(10.0);
  double fa = t.at(a, mach).cl, fb = t.at(b, mach).cl;
  if (fa * fb > 0.0) return 0.0;
  for (int k = 0; k < 60; ++k) {
    const double m = 0.5 * (a + b), fm = t.at(m, mach).cl;
    if ((fm < 0.0) == (fa < 0.0)) { a = m; fa = fm; } else { b = m; }
  }
  return 0.5 * (a + b);
}

}  // namespace rotorlab::wl

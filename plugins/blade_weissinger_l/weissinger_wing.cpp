// weissinger_wing.cpp — fixed-wing geometry and steady/marched solutions on the NearLattice.
#include "weissinger_wing.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>

#include <algorithm>
#include <cmath>

namespace rotorlab::wl {

double WingGeometry::area() const {
  if (elliptic) return kPi * span * root_chord / 4.0;
  return span * root_chord * (1.0 + taper) / 2.0;
}

double WingGeometry::chord(double y) const {
  const double eta = std::min(std::abs(2.0 * y / span), 1.0);
  if (elliptic) return root_chord * std::sqrt(std::max(1.0 - eta * eta, 0.0));
  return root_chord * (1.0 - (1.0 - taper) * eta);
}

SectionFunction thin_airfoil_section(double cd0, bool prandtl_glauert) {
  return [cd0, prandtl_glauert](int, double alpha, double mach) {
    double cl = 2.0 * kPi * std::sin(alpha) * (std::cos(alpha) >= 0.0 ? 1.0 : -1.0);
    if (prandtl_glauert) cl /= std::sqrt(1.0 - std::min(mach * mach, 0.95 * 0.95));
    return AirfoilCoefficients{cl, cd0, 0.0};
  };
}

WeissingerWing::WeissingerWing(WingGeometry g, LatticeOptions o) : g_(std::move(g)), opt_(o) {
  if (g_.panels < 2 || g_.span <= 0 || g_.root_chord <= 0)
    throw Error("WeissingerWing: need panels >= 2, span > 0, root_chord > 0");
  const int N = g_.panels;
  const std::vector<double> e = spanwise_nodes(N, g_.spacing);
  SurfacePose& p = pose_;
  p.strips = 1;
  p.panels = N;
  p.bound.resize(3, N + 1);
  p.trailing.resize(3, N + 1);
  p.colloc.resize(3, N);
  p.chord_dir.resize(3, N);
  p.normal.resize(3, N);
  p.motion.setZero(3, N);
  p.chord.resize(N);
  p.width.resize(N);
  auto quarter = [&](double y) {
    return Vec3(std::abs(y) * std::tan(g_.sweep), y, std::abs(y) * std::tan(g_.dihedral));
  };
  auto frame = [&](double y, const Vec3& span_dir, Vec3& ch, Vec3& nn) {
    Vec3 es(0.0, span_dir.y(), span_dir.z());
    es.normalize();
    const Vec3 n0 = Vec3::UnitX().cross(es);
    const double th = g_.incidence + g_.twist * std::min(std::abs(2.0 * y / g_.span), 1.0);
    ch = std::cos(th) * Vec3::UnitX() - std::sin(th) * n0;
    nn = std::cos(th) * n0 + std::sin(th) * Vec3::UnitX();
  };
  std::vector<double> y(N + 1);
  for (int k = 0; k <= N; ++k) {
    y[k] = g_.span * (e[k] - 0.5);
    p.bound.col(k) = quarter(y[k]);
  }
  for (int j = 0; j < N; ++j) {
    const double ym = 0.5 * (y[j] + y[j + 1]);
    const Vec3 s = p.bound.col(j + 1) - p.bound.col(j);
    Vec3 ch, nn;
    frame(ym, s, ch, nn);
    p.chord_dir.col(j) = ch;
    p.normal.col(j) = nn;
    p.chord(j) = g_.chord(ym);
    p.width(j) = std::abs(s.dot(nn.cross(ch)));
    p.colloc.col(j) = 0.5 * (p.bound.col(j) + p.bound.col(j + 1)) + colloc_fraction(opt_.quarter_chord) * p.chord(j) * ch;
  }
  for (int k = 0; k <= N; ++k) {
    const int j = std::min(k, N - 1);
    Vec3 ch, nn;
    frame(y[k], p.bound.col(j + 1) - p.bound.col(j), ch, nn);
    p.trailing.col(k) = p.bound.col(k) + 0.75 * g_.chord(y[k]) * ch;
  }
}

WingResult WeissingerWing::loads(const SectionState& st, double alpha, double speed,
                                 double density) const {
  WingResult r;
  r.sections = st;
  const Vec3 lift_dir(-std::sin(alpha), 0.0, std::cos(alpha));
  const Vec3 drag_dir(std::cos(alpha), 0.0, std::sin(alpha));
  const Vec3 F = st.force.rowwise().sum();
  const double qS = 0.5 * density * speed * speed * g_.area();
  r.cl = F.dot(lift_dir) / qS;
  r.cdi = F.dot(drag_dir) / qS;
  return r;
}

WingResult WeissingerWing::solve_steady(double alpha, double speed, const SectionFunction& section,
                                        double density, double speed_of_sound) const {
  LatticeOptions o = opt_;
  o.rows = 1;
  o.closure = Closure::SemiInfinite;
  o.far_direction = Vec3::UnitX();
  o.convect = false;
  NearLattice lat(o);
  Points first = pose_.trailing;
  first.row(0).array() += g_.root_chord;  // planar wake along +x, then semi-infinite legs
  lat.set_pose(pose_, 0.0, false, first);
  const Points onset = (speed * Vec3(std::cos(alpha), 0.0, std::sin(alpha))).replicate(1, pose_.count());
  return loads(lat.solve(onset, section, density, speed_of_sound), alpha, speed, density);
}

WingResult WeissingerWing::march(double alpha, double speed, double dt, int steps, int rows,
                                 Closure closure, const SectionFunction& section, double density,
                                 double speed_of_sound) const {
  LatticeOptions o = opt_;
  o.rows = rows;
  o.closure = closure;
  o.convect = true;
  NearLattice lat(o);
  const Vec3 vinf = speed * Vec3(std::cos(alpha), 0.0, std::sin(alpha));
  const Points onset = vinf.replicate(1, pose_.count());
  Points first = pose_.trailing;
  for (int k = 0; k < first.cols(); ++k) first.col(k) += vinf * dt;
  WingResult r;
  for (int n = 0; n < steps; ++n) {
    lat.set_pose(pose_, dt, n > 0, first);
    r = loads(lat.solve(onset, section, density, speed_of_sound), alpha, speed, density);
  }
  return r;
}

double WeissingerWing::lift_slope(const SectionFunction& section, double alpha) const {
  return (solve_steady(alpha, 1.0, section).cl - solve_steady(-alpha, 1.0, section).cl) /
         (2.0 * alpha);
}

}  // namespace rotorlab::wl

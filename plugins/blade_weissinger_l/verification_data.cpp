// verification_data.cpp — writes the data behind docs/weissinger_l.md's plots (CSV files in the
// directory given as argument); run by tools/plot_weissinger_l.py. Not a test: the tests assert.
#include "dynamic_stall.hpp"
#include "weissinger_wing.hpp"

#include <rotorlab/conventions.hpp>

#include <cmath>
#include <cstdio>
#include <string>

using namespace rotorlab;
using namespace rotorlab::wl;

namespace {
WingGeometry elliptic(double ar, int n, const char* spacing = "cosine") {
  WingGeometry g;
  g.elliptic = true;
  g.span = 12.0;
  g.root_chord = 4.0 * g.span / (kPi * ar);
  g.panels = n;
  g.spacing = spacing;
  return g;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUTDIR NACA0012_TABLE\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const SectionFunction thin = thin_airfoil_section();
  if (FILE* f = std::fopen((dir + "/wing_aspect_ratio.csv").c_str(), "w")) {
    std::fprintf(f, "AR,CLa_weissinger_elliptic,CLa_prandtl,CLa_helmbold,CLa_weissinger_swept45,"
                    "CLa_quarter_chord_elliptic\n");
    LatticeOptions qc;
    qc.quarter_chord = true;
    for (double ar : {2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0, 48.0}) {
      WingGeometry s;
      s.span = 12.0;
      s.root_chord = 12.0 / ar;
      s.sweep = deg2rad(45.0);
      s.panels = 80;
      std::fprintf(f, "%g,%.6f,%.6f,%.6f,%.6f,%.6f\n", ar, WeissingerWing(elliptic(ar, 160)).lift_slope(thin),
                   2 * kPi * ar / (ar + 2), 2 * kPi * ar / (2 + std::sqrt(ar * ar + 4)),
                   WeissingerWing(s).lift_slope(thin), WeissingerWing(elliptic(ar, 160), qc).lift_slope(thin));
    }
    std::fclose(f);
  }
  if (FILE* f = std::fopen((dir + "/wing_convergence.csv").c_str(), "w")) {
    std::fprintf(f, "panels,CLa_cosine,CLa_uniform,CLa_swept_uniform\n");
    for (int n : {4, 8, 16, 32, 64, 128, 256}) {
      WingGeometry s;
      s.span = 5.0;
      s.sweep = deg2rad(45.0);
      s.panels = n;
      s.spacing = "uniform";
      std::fprintf(f, "%d,%.6f,%.6f,%.6f\n", n, WeissingerWing(elliptic(12.0, n)).lift_slope(thin),
                   WeissingerWing(elliptic(12.0, n, "uniform")).lift_slope(thin),
                   WeissingerWing(s).lift_slope(thin));
    }
    std::fclose(f);
  }
  if (FILE* f = std::fopen((dir + "/wing_loading.csv").c_str(), "w")) {
    std::fprintf(f, "eta,gamma_over_gamma0_weissinger\n");
    const WingResult r = WeissingerWing(elliptic(6.0, 60)).solve_steady(deg2rad(4.0), 1.0, thin);
    const double g0 = r.sections.gamma.maxCoeff();
    const WeissingerWing w(elliptic(6.0, 60));
    for (int j = 0; j < 60; ++j)
      std::fprintf(f, "%.6f,%.6f\n", 2.0 * w.pose().colloc(1, j) / 12.0, r.sections.gamma(j) / g0);
    std::fclose(f);
  }
  if (FILE* f = std::fopen((dir + "/gormont_loop.csv").c_str(), "w")) {
    const AirfoilTable t = AirfoilTable::read(argv[2]);
    std::fprintf(f, "alpha_deg,cl_dynamic,cl_static\n");
    const double U = 50.0, c = 0.5, k = 0.1, omega = 2 * k * U / c, M = 0.15;
    GormontStall ds;
    ds.configure(1, 0.12, zero_lift_angle(t, M));
    const int n = 720;
    const double dt = 2 * kPi / omega / n;
    Eigen::VectorXd a(1);
    for (int i = 0; i <= 2 * n; ++i) {
      a(0) = deg2rad(10.0) + deg2rad(10.0) * std::sin(omega * i * dt);
      const double cl = ds.at(0, a(0), M, U, c, [&](double x, double m) { return t.at(x, m); }).cl;
      ds.commit(a, i * dt);
      if (i >= n) std::fprintf(f, "%.4f,%.5f,%.5f\n", rad2deg(a(0)), cl, t.at(a(0), M).cl);
    }
    std::fclose(f);
  }
  return 0;
}

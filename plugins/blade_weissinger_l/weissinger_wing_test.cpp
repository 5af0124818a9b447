// weissinger_wing_test.cpp — the Weissinger-L lattice on fixed wings against wing theory.
#include "weissinger_wing.hpp"

#include <rotorlab/conventions.hpp>

#include <gtest/gtest.h>
#include <cmath>
#include <vector>

namespace rotorlab::wl {
namespace {

WingGeometry elliptic_wing(double ar, int panels) {
  WingGeometry g;
  g.elliptic = true;
  g.span = 12.0;
  g.root_chord = 4.0 * g.span / (kPi * ar);  // S = π b c_r / 4 = b²/AR
  g.panels = panels;
  g.spacing = "cosine";
  return g;
}

// Prandtl's lifting line, elliptic wing, a0 = 2π: C_Lα = 2π AR/(AR + 2) (data/README §5 item 1).
// Weissinger's 3/4-chord condition is a one-panel lifting-SURFACE method, so at finite AR it sits
// below lifting-line theory, by about twice Helmbold's correction: converged (160 cosine panels,
// measured) 5.248 /rad at AR 12 = −2.6 % from Prandtl's 5.386, −1.4 % from Helmbold's
// 2πA/(2 + (A² + 4)^½) = 5.323; −0.8 % at AR 24, −0.2 % at AR 48. The deficit falls faster than
// 1/AR, i.e. the method converges to Prandtl's line as AR → ∞, which is what is asserted:
// AR 12 within 3 % of Prandtl and within 2 % of Helmbold; AR 48 within 0.5 % of Prandtl. (Issue 3's
// "within 2 % of Prandtl at AR 12" is the lifting-line limit: the quarter-chord test below.)
TEST(WeissingerWing, ThreeQuarterChordEllipticWingApproachesPrandtlAsAspectRatioGrows) {
  const WeissingerWing wing(elliptic_wing(12.0, 160));
  EXPECT_NEAR(wing.geometry().aspect_ratio(), 12.0, 1e-12);
  const double cla = wing.lift_slope(thin_airfoil_section());
  const double prandtl = 2.0 * kPi * 12.0 / 14.0;                        // 5.386 /rad
  const double helmbold = 2.0 * kPi * 12.0 / (2.0 + std::sqrt(148.0));  // 5.323 /rad
  RecordProperty("CLalpha_AR12", std::to_string(cla));
  EXPECT_NEAR(cla / prandtl, 1.0, 0.03) << "C_Lalpha = " << cla << " vs " << prandtl;
  EXPECT_NEAR(cla / helmbold, 1.0, 0.02) << "C_Lalpha = " << cla << " vs " << helmbold;
  EXPECT_LT(cla, prandtl);  // lifting-surface side
  const double cla48 = WeissingerWing(elliptic_wing(48.0, 160)).lift_slope(thin_airfoil_section());
  EXPECT_NEAR(cla48 / (2.0 * kPi * 48.0 / 50.0), 1.0, 0.005) << cla48;
}

// The same lattice with `collocation: quarter_chord` (LatticeOptions::quarter_chord) is Prandtl's
// lifting line discretised: the angle of attack is taken at the bound vortex, where only the
// trailed vorticity induces a downwash, so the elliptic wing must converge to 2π AR/(AR + 2) itself.
// Measured at AR 12 (cosine panels 20, 40, 80, 160, 320): C_Lα/Prandtl − 1 = +1.01, +0.47, +0.23,
// +0.11, +0.05 %: first order, and the Richardson value 2·C(320) − C(160) is 5.3854 against 5.3856.
// Asserted: the issue-3 gate (within 2 % at AR 12) already at 40 panels; errors halving per doubling
// (ratio ≥ 1.8; first-order discretisation of the trailed sheet); the extrapolated value within
// 0.05 % (ten times the measured 0.004 %); elliptic loading's induced drag C_L²/(π AR) within 2 %
// (measured −0.9 % at 160 panels, the forces being tilted by the discrete downwash at the line).
TEST(WeissingerWing, QuarterChordCollocationConvergesToPrandtlLiftingLine) {
  LatticeOptions o;
  o.quarter_chord = true;
  const double prandtl = 2.0 * kPi * 12.0 / 14.0;  // 5.386 /rad
  std::vector<double> c;
  for (int n : {40, 80, 160, 320})
    c.push_back(WeissingerWing(elliptic_wing(12.0, n), o).lift_slope(thin_airfoil_section()));
  EXPECT_NEAR(c[0] / prandtl, 1.0, 0.02) << c[0];
  for (int k = 0; k + 2 < 4; ++k)
    EXPECT_GT((c[k] - prandtl) / (c[k + 1] - prandtl), 1.8) << c[k] << " " << c[k + 1];
  EXPECT_NEAR((2.0 * c[3] - c[2]) / prandtl, 1.0, 5e-4) << c[2] << " " << c[3];
  const WeissingerWing wing(elliptic_wing(12.0, 160), o);
  const WingResult r = wing.solve_steady(deg2rad(4.0), 10.0, thin_airfoil_section());
  const double cdi = r.cl * r.cl / (kPi * 12.0);
  EXPECT_NEAR(r.cdi / cdi, 1.0, 0.02) << "CL " << r.cl << " CDi " << r.cdi << " vs " << cdi;
}

// Against lifting-SURFACE theory, the class Weissinger's method belongs to: Krienes (1941, "The
// elliptic wing based on the potential theory", NACA TM 971) gives C_Lα = 4.55 /rad for the elliptic
// wing of AR 6.37 (value TRANSCRIBED from a public lifting-surface comparison, utility_scripts/
// wing_cla.py; Prandtl's line gives 4.782 and Helmbold 4.613 there). Measured: 4.479 (160 panels),
// 4.472 (320), Richardson-extrapolated 4.464, i.e. −1.6 % to −1.9 %: the one-row 3/4-chord lattice
// sits about 2 % below the exact surface, and 7 % below Prandtl. Asserted: within 3 % of Krienes,
// and below it (the 3/4-chord lattice's side).
TEST(WeissingerWing, EllipticWingNearKrienesLiftingSurface) {
  const WeissingerWing wing(elliptic_wing(6.37, 160));
  const double cla = wing.lift_slope(thin_airfoil_section());
  EXPECT_NEAR(cla / 4.55, 1.0, 0.03) << cla;
  EXPECT_LT(cla, 4.55);
}

// The lift slope converges with the panel count, first order (measured changes per doubling
// 0.83 %, 0.42 %, 0.21 %): successive differences shrink by at least 1.7 per doubling, and
// 80 → 160 panels changes C_Lα by < 0.3 %.
TEST(WeissingerWing, LiftSlopeConvergesWithPanelCount) {
  std::vector<double> cla;
  for (int n : {10, 20, 40, 80, 160})
    cla.push_back(WeissingerWing(elliptic_wing(12.0, n)).lift_slope(thin_airfoil_section()));
  for (std::size_t k = 2; k < cla.size(); ++k)
    EXPECT_LT(std::abs(cla[k] - cla[k - 1]), std::abs(cla[k - 1] - cla[k - 2]) / 1.7)
        << "k = " << k << ": " << cla[k - 2] << ", " << cla[k - 1] << ", " << cla[k];
  EXPECT_LT(std::abs(cla[4] / cla[3] - 1.0), 0.003);
}

// Elliptic loading gives C_Di = C_L²/(π AR) (Prandtl). Forces are tilted by the velocity at the
// bound vortex (Kutta–Joukowski), not at the 3/4 chord; measured ratio 0.984, allow 3 %.
TEST(WeissingerWing, EllipticWingInducedDragNearPrandtl) {
  const WeissingerWing wing(elliptic_wing(12.0, 80));
  const WingResult r = wing.solve_steady(deg2rad(4.0), 1.0, thin_airfoil_section());
  const double cdi = r.cl * r.cl / (kPi * 12.0);
  EXPECT_NEAR(r.cdi / cdi, 1.0, 0.03) << "CL " << r.cl << " CDi " << r.cdi << " vs " << cdi;
}

// Published Weissinger/VLM result for a swept wing: Bertin & Smith, Aerodynamics for Engineers
// (2nd ed. 1989, Example 7.2; also Bertin & Cummings 5th ed., Example 7.2): AR = 5, taper 1,
// quarter-chord sweep 45°, four horseshoe vortices per semispan with bound vortex at c/4, control
// points at 3/4 c and legs parallel to x — C_L = 0.0601 α[deg], i.e. C_Lα = 3.443 /rad.
// Same discretisation here, so agreement within 1 % (the book's rounding of its 4×4 solve).
TEST(WeissingerWing, SweptWingMatchesPublishedWeissingerResult) {
  WingGeometry g;
  g.span = 5.0;
  g.root_chord = 1.0;
  g.sweep = deg2rad(45.0);
  g.panels = 8;
  g.spacing = "uniform";
  const double cla = WeissingerWing(g).lift_slope(thin_airfoil_section());
  RecordProperty("CLalpha_swept_8", std::to_string(cla));
  EXPECT_NEAR(cla, 3.443, 0.01 * 3.443) << "C_Lalpha = " << cla;
  // Converged (80 cosine panels): 3.19 /rad, measured. The root kink of the swept quarter-chord
  // line lowers the fine-grid value below the coarse published one and 5 % below the DATCOM/
  // Helmbold approximation 2πA/(2 + (A²(1 + tan²Λ) + 4)^½) = 3.36 /rad (data README §5 item 2,
  // "approximate"); assert 3.1…3.5, i.e. well below the unswept AR 5 value (4.0 /rad).
  g.panels = 80;
  g.spacing = "cosine";
  const double fine = WeissingerWing(g).lift_slope(thin_airfoil_section());
  EXPECT_GT(fine, 3.1);
  EXPECT_LT(fine, 3.5);
}

// The unsteady bookkeeping (rows, shed/trailed strengths, convection, closed lattice with its
// starting vortex) must reach the steady horseshoe solution: 200 steps of 0.1 c, all 200 rows kept
// (a wake of 20 chords = 4 spans; the starting vortex that far away changes C_L by ≈ 0.1 %,
// measured): within 1 %.
TEST(WeissingerWing, TimeMarchedWingReachesSteadySolution) {
  WingGeometry g;
  g.span = 5.0;
  g.root_chord = 1.0;
  g.panels = 16;
  const WeissingerWing wing(g);
  const double alpha = deg2rad(5.0);
  const WingResult st = wing.solve_steady(alpha, 1.0, thin_airfoil_section());
  const double steady = st.cl;
  const WingResult marched = wing.march(alpha, 1.0, 0.1, 200, 200, Closure::Closed,
                                        thin_airfoil_section());
  EXPECT_NEAR(marched.cl / steady, 1.0, 0.01) << marched.cl << " vs " << steady;
  // The drag too (the force direction comes from the velocity at the bound vortex: onset plus the
  // whole kept lattice, counted once; counting the kept rows twice had given C_D = −0.0165 here
  // against +0.00757 steady, a thrust, and rotor powers 20-50 % low): within 2 %.
  EXPECT_NEAR(marched.cdi / st.cdi, 1.0, 0.02) << marched.cdi << " vs " << st.cdi;
  // Impulsive start: the starting vortex right behind the trailing edge halves the lift (Wagner
  // 1925, φ(0) = 1/2 in 2-D; measured 0.52 with dt = 0.05 c): accept 0.45…0.6.
  const WingResult start = wing.march(alpha, 1.0, 0.05, 1, 200, Closure::Closed,
                                      thin_airfoil_section());
  EXPECT_GT(start.cl / steady, 0.45);
  EXPECT_LT(start.cl / steady, 0.60);
}

// A section with a0 = 5.7 /rad (not 2π) goes through the non-linear (decambering) iteration; the
// result must keep the lifting-surface factor of the linear solution: C_Lα/[a0/(1 + a0/(πAR))]
// equal to C_Lα(2π)/[2πAR/(AR+2)] within 0.5 % (measured difference 0.35 %).
TEST(WeissingerWing, NonlinearCouplingReproducesSectionSlope) {
  const double a0 = 5.7;
  SectionFunction sec = [a0](int, double a, double) {
    return AirfoilCoefficients{a0 * std::sin(a), 0.0, 0.0};
  };
  const WeissingerWing wing(elliptic_wing(12.0, 80));
  const WingResult r = wing.solve_steady(deg2rad(2.0), 1.0, sec);
  EXPECT_TRUE(r.sections.converged);
  const double ratio = r.cl / deg2rad(2.0) / (a0 / (1.0 + a0 / (kPi * 12.0)));
  const double linear = wing.lift_slope(thin_airfoil_section()) / (2.0 * kPi * 12.0 / 14.0);
  EXPECT_NEAR(ratio, linear, 0.005) << ratio << " vs " << linear;
}

// Post-stall: a section that stalls at 12° (C_l falls to 0.6 C_l,max by 20°, a kinked table) at
// α = 18°. Post-stall lifting-line solutions are not unique at the kink (Sears 1956); Newton with
// step halving reaches max|Γ − ½UcC_l| ≈ 1e-3 of Γ_max (measured), so assert < 5e-3, C_L below the
// section's C_l,max and the same C_L (1e-3) with 30 and 100 iterations.
TEST(WeissingerWing, ConvergesPostStall) {
  SectionFunction sec = [](int, double a, double) {
    const double s = deg2rad(12.0), clmax = 2.0 * kPi * std::sin(s);
    double cl = 2.0 * kPi * std::sin(a);
    if (a > s) cl = std::max(clmax * (1.0 - 0.4 * (a - s) / deg2rad(8.0)), 0.3);
    return AirfoilCoefficients{cl, 0.01, 0.0};
  };
  const WeissingerWing wing(elliptic_wing(8.0, 40));
  const WingResult r = wing.solve_steady(deg2rad(18.0), 1.0, sec);
  EXPECT_LT(r.sections.residual, 5e-3);
  LatticeOptions o;
  o.max_iterations = 30;
  const WingResult r30 = WeissingerWing(elliptic_wing(8.0, 40), o).solve_steady(deg2rad(18.0), 1.0, sec);
  EXPECT_NEAR(r30.cl, r.cl, 1e-3);
  EXPECT_LT(r.cl, 2.0 * kPi * std::sin(deg2rad(12.0)));
  EXPECT_GT(r.cl, 0.5);
}

// Reverse flow (α = 175°: air arriving at the trailing edge from below): Newton converges
// (residual < 1e-6; the plain fixed point diverges here) and the wing lifts up. The planar wake
// stays behind the geometric trailing edge (upstream now) and induces upwash, so C_z = 0.70 is
// larger than the forward-flow 0.36: accept 0.2…1.0.
TEST(WeissingerWing, ConvergesInReverseFlow) {
  WingGeometry g;
  g.span = 6.0;
  g.panels = 20;
  const WeissingerWing wing(g);
  const WingResult r = wing.solve_steady(deg2rad(175.0), 1.0, thin_airfoil_section());
  EXPECT_TRUE(r.sections.converged);
  const double fz = r.sections.force.row(2).sum() / (0.5 * 1.225 * g.area());
  EXPECT_LT(r.sections.residual, 1e-6);
  EXPECT_GT(fz, 0.2);
  EXPECT_LT(fz, 1.0);
}

}  // namespace
}  // namespace rotorlab::wl

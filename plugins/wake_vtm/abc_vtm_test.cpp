// The isolated ABC coaxial rotor at μ = 0.15 with Weissinger-L blades and the VTM wake, controls
// held (configs/validation/abc_rotor_vtm_momentum.yaml), against Glauert's momentum theory for the
// pair acting as one disk: λ = μ tan α_s + λ_i, λ_i = C_T/(2 √(μ² + λ²)), α_s = 4° (Leishman,
// Principles of Helicopter Aerodynamics, 2006, eq. 2.127; the coaxial pair as one disk carrying
// the pair's thrust, ibid. §2.4).
#include "integration/run_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {
const std::string kCase =
    std::string(ROTORLAB_SOURCE_DIR) + "/configs/validation/abc_rotor_vtm_momentum.yaml";

// Area-weighted mean of the inflow λ over the blade map (blade 0 over the last revolution, the same
// number of azimuths at every station): each station weighs r Δr, Δr from the midpoints between
// stations (root cut-out 0.12R).
double mean_inflow(const std::string& dir, const std::string& rotor) {
  const std::map<double, double> lam = station_means(dir, rotor, 2);
  std::vector<double> st;
  for (const auto& [r, l] : lam) st.push_back(r);
  double sum = 0.0, area = 0.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double lo = i == 0 ? 0.12 : 0.5 * (st[i - 1] + st[i]);
    const double hi = i + 1 == st.size() ? 1.0 : 0.5 * (st[i] + st[i + 1]);
    sum += lam.at(st[i]) * st[i] * (hi - lo);
    area += st[i] * (hi - lo);
  }
  return area > 0.0 ? sum / area : NAN;
}
}  // namespace

// Measured (controls from the 16-revolution VTM trim, h = R/8, last revolution averaged): 4
// revolutions, pair C_T 0.012366, Glauert λ_i 0.03914, computed mean λ_i 0.969 × Glauert (upper
// 0.965, lower 0.974); CI (3 revolutions) 1.005 (0.988, 1.022). The expectation is 1: the mean
// (uniform) component of the induced inflow of a skewed vortex wake is Glauert's value (Coleman,
// Feingold & Stempin 1945, NACA WR L-126; the λ0 = C_T/(2V_T) of Pitt & Peters 1981, Vertica 5);
// the computed one differs by the grid (h = R/8 puts 1.1 cells across a root chord) and the still
// developing far wake. Bands: the pair ±10 %, each rotor ±15 %. A wake missing or double-counting its
// vorticity gives ratios near 0.5 or 2. (Which rotor sees the larger mean inflow depends on the
// controls: lower by 2-3 % here, upper by 8 % at the 32-revolution trim; not asserted.)
TEST(AbcRotorVtm, MeanInflowFollowsGlauertMomentumTheory) {
  const RunOutput r = run_case(kCase);  // CI=true runs the case's quick: block (3 revolutions)
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double mu = 0.15, tan_a = std::tan(4.0 * M_PI / 180.0);
  const double ct = summary_value(r.dir, "upper", "CT") + summary_value(r.dir, "lower", "CT");
  double lam = 0.05, li = 0.0;
  for (int i = 0; i < 100; ++i) {
    li = ct / (2.0 * std::sqrt(mu * mu + lam * lam));
    lam = li + mu * tan_a;
  }
  const double up = mean_inflow(r.dir, "upper") - mu * tan_a;
  const double low = mean_inflow(r.dir, "lower") - mu * tan_a;
  RecordProperty("pair_ratio", std::to_string(0.5 * (up + low) / li));
  RecordProperty("upper_ratio", std::to_string(up / li));
  RecordProperty("lower_ratio", std::to_string(low / li));
  EXPECT_GT(ct, 0.010) << "the held controls are the trimmed ones (C_W = 0.012)";
  EXPECT_NEAR(0.5 * (up + low) / li, 1.0, 0.10) << "lambda_i upper " << up << " lower " << low
                                               << " Glauert " << li;
  EXPECT_NEAR(up / li, 1.0, 0.15);
  EXPECT_NEAR(low / li, 1.0, 0.15);
}

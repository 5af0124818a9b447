// Caradonna–Tung hover (NASA TM-81232), θ = 8°, 1250 rpm, through the real plugins: weissinger_l
// blades with a closed 30° near lattice, released rows deposited into the VTM cells, h = R/16.
// Measured C_T = 0.00459 and sectional C_L at five stations (shared/data/README.md §1.2–1.3).
#include "integration/run_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {
const std::string kCase = std::string(ROTORLAB_SOURCE_DIR) + "/configs/validation/caradonna_tung_hover_vtm.yaml";
}  // namespace

// Measured, full case (60° near lattice, 5 revolutions, the last one averaged): C_T 0.004669
// (+1.7 %); C_L at r/R 0.50, 0.68, 0.80, 0.89, 0.96: +8.1, −0.1, +2.5, −3.5, −9.4 %. At h = R/24:
// C_T +3.4 %, C_L +3.5, −1.1, +3.5, −1.1, −5.6 % (docs/vtm.md). CI (CI=true runs the case's quick:
// block, 4 revolutions): C_T 0.004526 (−1.4 %), C_L +1.9, −4.5, +0.5, −6.6, −13.8 %. Tolerances: C_T
// 5 % (the measurement's own scatter is ±2 %, data/README §1.2, plus the +1.6 % grid step);
// C_L 15 % (h = R/16 puts under 1.5 cells across the chord at the tip, where the other blade's tip
// vortex passes).
TEST(CaradonnaTungVtm, Theta8ThrustAndSectionalLift) {
  const RunOutput r = run_case(kCase);  // CI=true runs the case's quick: block (4 revolutions)
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double ct = summary_value(r.dir, "rotor", "CT");
  RecordProperty("CT", std::to_string(ct));
  EXPECT_NEAR(ct / 0.00459, 1.0, 0.05) << "CT = " << ct;
  const std::map<double, double> meas = {{0.50, 0.2345}, {0.68, 0.2815}, {0.80, 0.2886},
                                         {0.89, 0.3143}, {0.96, 0.2683}};
  const double band = 0.15;
  std::vector<double> st;
  for (const auto& [s, m] : meas) st.push_back(s);
  const auto cl = sectional_cl(r.dir, "rotor", st);
  ASSERT_EQ(cl.size(), meas.size());
  for (const auto& [s, m] : meas) {
    const double c = cl.at(s);
    EXPECT_NEAR(c / m, 1.0, band) << "r/R = " << s << ": C_L = " << c << " vs " << m;
  }
}

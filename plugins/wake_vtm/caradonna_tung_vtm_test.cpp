// Caradonna–Tung hover (NASA TM-81232), θ = 8°, 1250 rpm, through the real plugins: weissinger_l
// blades with a closed 30° near lattice, released rows deposited into the VTM cells, h = R/16.
// Measured C_T = 0.00459 and sectional C_L at five stations (shared/data/README.md §1.2–1.3).
#include "integration/run_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace {
const std::string kCase = std::string(ROTORLAB_SOURCE_DIR) + "/configs/validation/caradonna_tung_hover_vtm.yaml";
}  // namespace

// Measured, full case (5 revolutions, the last one averaged): C_T 0.004565 (−0.5 %); C_L at r/R 0.50,
// 0.68, 0.80, 0.89, 0.96: +6.1, −2.4, +1.7, −5.7, −12.2 %. Tolerances: C_T 5 % (the measurement's own
// scatter is ±2 %, data/README §1.2); C_L 15 % (h = R/16 puts under 1.5 cells across the chord at the
// tip, where the other blade's tip vortex passes).
// CI (CI=true runs the case's quick: block, 3 revolutions): the far wake is still developing, C_T
// 0.004424 (−3.6 %) and C_L +10.1, −5.2, −4.8, −15.8, −22.9 %; the C_L band is then 25 %.
TEST(CaradonnaTungVtm, Theta8ThrustAndSectionalLift) {
  const RunOutput r = run_case(kCase);  // CI=true runs the case's quick: block (3 revolutions)
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double ct = summary_value(r.dir, "rotor", "CT");
  RecordProperty("CT", std::to_string(ct));
  EXPECT_NEAR(ct / 0.00459, 1.0, 0.05) << "CT = " << ct;
  const std::map<double, double> meas = {{0.50, 0.2345}, {0.68, 0.2815}, {0.80, 0.2886},
                                         {0.89, 0.3143}, {0.96, 0.2683}};
  const char* ci = std::getenv("CI");
  const double band = (ci && std::string(ci) == "true") ? 0.25 : 0.15;
  std::vector<double> st;
  for (const auto& [s, m] : meas) st.push_back(s);
  const auto cl = sectional_cl(r.dir, "rotor", st);
  ASSERT_EQ(cl.size(), meas.size());
  for (const auto& [s, m] : meas) {
    const double c = cl.at(s);
    EXPECT_NEAR(c / m, 1.0, band) << "r/R = " << s << ": C_L = " << c << " vs " << m;
  }
}

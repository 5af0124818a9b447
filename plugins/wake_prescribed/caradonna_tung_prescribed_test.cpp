// Issue 5 acceptance, whole cases through the real plugin libraries: Caradonna–Tung hover with
// weissinger_l + prescribed_wake at 5°, 8° and 12°, the coaxial rotor at μ = 0.15, and the ABC
// rotor + propulsor with blade_element strips without Prandtl tip loss.
#include "integration/run_case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {
const std::string kSrc = ROTORLAB_SOURCE_DIR;
const std::string kCase = kSrc + "/configs/validation/caradonna_tung_hover_prescribed.yaml";

}  // namespace

// 8°: C_T within 5 % of the measured 0.00459 and sectional C_L within 10 % of TM-81232 Table 17
// at the five pressure stations (shared/data/caradonna_tung_1981_sectional_CL_theta8.csv).
TEST(CaradonnaTungPrescribed, Theta8ThrustAndSectionalLift) {
  const RunOutput r = run_case(kCase);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double ct = summary_value(r.dir, "rotor", "CT");
  EXPECT_NEAR(ct / 0.00459, 1.0, 0.05) << "CT = " << ct;
  const std::map<double, double> meas = {{0.50, 0.2345}, {0.68, 0.2815}, {0.80, 0.2886},
                                         {0.89, 0.3143}, {0.96, 0.2683}};
  std::vector<double> st;
  for (const auto& [x, c] : meas) st.push_back(x);
  const auto cl = sectional_cl(r.dir, "rotor", st);
  ASSERT_EQ(cl.size(), meas.size());
  for (const auto& [x, c] : meas) EXPECT_NEAR(cl.at(x) / c, 1.0, 0.10) << "r/R = " << x << ": C_L " << cl.at(x);
  // the filaments are written (the VTK series, the path CSV)
  EXPECT_TRUE(std::filesystem::exists(r.dir + "/vtk/wake.pvd"));
  EXPECT_TRUE(std::filesystem::exists(r.dir + "/wake/tip_vortex_paths.csv"));
}

// 5° and 12°: the same case gives C_T within 10 % of the measured 0.00213 and 0.00796 (1250 rpm,
// shared/data/caradonna_tung_1981_CT.csv).
// The filaments begin where the blade model's near lattice ends: the kernel passes the lattice's
// extent (here 45° instead of the case's 30°) to the wake, so the youngest node of every filament
// in the written paths is 45° old. One revolution suffices for the geometry.
TEST(CaradonnaTungPrescribed, FilamentsStartWhereTheNearLatticeEnds) {
  const RunOutput r = run_case(kCase, {"blade.near_wake_deg=45", "time.revolutions=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(r.dir + "/wake/tip_vortex_paths.csv");
  std::string line;
  std::getline(in, line);  // header
  ASSERT_EQ(line.rfind("rotor,blade,filament,age_deg,", 0), 0u) << line;
  double youngest = 1e9;
  long rows = 0;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    std::string f;
    for (int k = 0; k < 4; ++k) std::getline(is, f, ',');
    youngest = std::min(youngest, std::stod(f));
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_NEAR(youngest, 45.0, 1e-9);
}

TEST(CaradonnaTungPrescribed, Theta5And12Thrust) {
  for (const auto& [theta, measured] : std::vector<std::pair<int, double>>{{5, 0.00213}, {12, 0.00796}}) {
    const RunOutput r = run_case(kCase, {"rotors.rotor.collective_deg=" + std::to_string(theta)});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const double ct = summary_value(r.dir, "rotor", "CT");
    EXPECT_NEAR(ct / measured, 1.0, 0.10) << theta << " deg: CT = " << ct;
  }
}

// Coaxial rotor at μ = 0.15: runs with the prescribed wake and writes both rotors' filaments; the
// pair carries the trimmed thrust (positive C_T on both rotors: the lower rotor is not stalled
// or driven negative by the upper rotor's filaments passing through it).
TEST(CoaxialForwardPrescribed, RunsAndWritesBothRotorsFilaments) {
  const RunOutput r = run_case(kSrc + "/configs/examples/coaxial_forward_prescribed.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(summary_value(r.dir, "upper", "CT"), 0.0);
  EXPECT_GT(summary_value(r.dir, "lower", "CT"), 0.0);
  // The last snapshot of the wake series (the only one: vtk_every_steps is 0) holds both rotors.
  std::ifstream pvd(r.dir + "/vtk/wake.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  const std::string p = text.str(), key = "file=\"";
  ASSERT_EQ(p.find(key), p.rfind(key)) << p;  // one snapshot
  const std::size_t at = p.find(key) + key.size();
  std::ifstream vtp(r.dir + "/vtk/" + p.substr(at, p.find('"', at) - at));
  std::string line;
  long lines = -1;
  while (std::getline(vtp, line))
    if (const auto k = line.find("NumberOfLines=\""); k != std::string::npos) lines = std::stol(line.substr(k + 15));
  EXPECT_EQ(lines, 8);  // 2 rotors × 2 blades × (tip + root)
}

// ABC rotor + propulsor at μ = 0.15 (fixed controls of the study's trim, 4 revolutions, --quick):
// with the prescribed wake the blade_element strips must run WITHOUT Prandtl's tip-loss function.
// Glauert's reading of F divides the induced axial velocity by F (down to 1/0.05); the prescribed
// filaments already resolve the discrete tip vortices, so F counts them twice, and where the
// induced flow is an upwash (a propulsor tip near its own tip vortex and the main-rotor wake) it
// runs away: with `tip_loss: prandtl` the propulsor's outermost strip saw inflow λ down to −5.7
// (−1350 m/s), α ≈ 60°, and the shaft power was negative (C_P −2.1e-4) at C_T ≈ 0. With
// `tip_loss: none` (the study's set line): C_P +5.3e-5, C_T +2.6e-4, λ ≥ −0.46. `--unset wake`
// first: a new wake block is not a model switch, so the prescribed wake's preset (which would make
// the blades weissinger_l) does not apply.
TEST(AbcPropulsorPrescribed, PrandtlTipLossDoubleCountsResolvedTipVortices) {
  const std::string dir = (std::filesystem::temp_directory_path() / "rotorlab_it_abc_prop_tiploss").string();
  std::filesystem::remove_all(dir);
  const RunOutput r = run_rotorlab(
      {"run", kSrc + "/configs/abc/rotor_propulsor.yaml", "-o", dir, "--quiet", "--quick",
       "--unset", "wake", "--set", "wake={type: prescribed_wake, revolutions: 1.5}", "--set", "blade.tip_loss=none",
       "--set", "trim={type: fixed_controls}", "--set", "time.revolutions=4",
       "--set", "vehicle.initial_controls_deg=[5.186, -0.298, 0.063, 1.075, 8.499]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(summary_value(dir, "prop", "CP"), 0.0);
  EXPECT_GT(summary_value(dir, "prop", "CT"), 0.0);
  std::ifstream f(dir + "/blade/prop.csv");
  std::string line;
  double min_inflow = 1e9;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == 'p') continue;  // the header
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    min_inflow = std::min(min_inflow, v.at(2));
  }
  EXPECT_GT(min_inflow, -1.0) << "a propulsor strip sees an upwash above its tip speed";
}

// Tests of the airfoil table: periodic interpolation, Prandtl–Glauert, malformed-file messages.
#include <rotorlab/airfoil.hpp>
#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace rotorlab;

namespace {
std::string write_table(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}
AirfoilTable flat_plate(double mach) {
  // C_l = 2π sin α cos α style flat plate sampled every 10°, C_d = 0.01 + sin² α.
  AirfoilTable::Polar p;
  p.mach = mach;
  for (int d = -180; d < 180; d += 10) {
    const double a = deg2rad(d);
    p.alpha.push_back(a);
    p.cl.push_back(2 * kPi * std::sin(a) * std::cos(a));
    p.cd.push_back(0.01 + std::sin(a) * std::sin(a));
    p.cm.push_back(0.0);
  }
  return AirfoilTable("plate", {p}, false);
}
}  // namespace

TEST(AirfoilTable, InterpolatesLinearlyAndPeriodically) {
  const AirfoilTable t = flat_plate(0.0);
  const double a10 = 2 * kPi * std::sin(deg2rad(10)) * std::cos(deg2rad(10));
  EXPECT_NEAR(t.at(deg2rad(5), 0.0).cl, 0.5 * a10, 1e-12);       // midway 0° and 10°
  EXPECT_NEAR(t.at(deg2rad(365), 0.0).cl, 0.5 * a10, 1e-12);     // wraps by 360°
  // between 170° and the first point −180° (= 180°): linear across the seam
  const double a170 = 2 * kPi * std::sin(deg2rad(170)) * std::cos(deg2rad(170));
  EXPECT_NEAR(t.at(deg2rad(175), 0.0).cl, 0.5 * a170, 1e-12);
}

TEST(AirfoilTable, PrandtlGlauertScalesAttachedLift) {
  AirfoilTable t = flat_plate(0.3);
  t.set_prandtl_glauert(true);
  const double base = t.at(deg2rad(5), 0.3).cl;
  // β_t/β = sqrt(1 − 0.3²)/sqrt(1 − 0.6²) = 0.953939/0.8 exactly
  EXPECT_NEAR(t.at(deg2rad(5), 0.6).cl / base, std::sqrt(1 - 0.09) / 0.8, 1e-12);
  // post-stall (|α| > 20°) is not corrected
  EXPECT_NEAR(t.at(deg2rad(45), 0.6).cl, t.at(deg2rad(45), 0.3).cl, 1e-12);
}

TEST(AirfoilTable, RejectsMalformedFilesWithLine) {
  const std::string p1 = write_table("rl_bad1.csv", "# c\nalpha_deg,cl,cd\n-180,0,1\n0,0.1,x\n");
  try {
    AirfoilTable::read(p1);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].loc.line, 4);
    EXPECT_EQ(e.diagnostics()[0].message, "'x' is not a number (column cd)");
  }
  const std::string p2 = write_table("rl_bad2.csv", "alpha_deg,cl,cd\n-4,0,0.01\n18,1.5,0.02\n");
  try {
    AirfoilTable::read(p2);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].message,
              "airfoil table must cover the full -180..180 deg range (blades see reverse flow)");
  }
  const std::string p3 = write_table("rl_bad3.csv", "alpha,cl,cd\n");
  try {
    AirfoilTable::read(p3);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].loc.line, 1);
  }
}

TEST(AirfoilTable, ShippedNaca0012IsSymmetricWithXfoilSlope) {
  const AirfoilTable t = AirfoilTable::read(std::string(ROTORLAB_SOURCE_DIR) + "/data/airfoils/naca0012.csv");
  EXPECT_NEAR(t.at(0.0, 0.3).cl, 0.0, 1e-6);
  EXPECT_NEAR(t.at(deg2rad(6), 0.3).cl, -t.at(deg2rad(-6), 0.3).cl, 1e-3);
  // XFOIL at Re 3e6, M 0.3: 0.117/deg between 0 and 4 deg (shared/data/README.md §4.2), ±3 %
  EXPECT_NEAR((t.at(deg2rad(4), 0.3).cl - t.at(0.0, 0.3).cl) / 4.0, 0.117, 0.0035);
}

namespace {
// "LINE: message" of the first diagnostic reading a table `text` (written as `name`) gives, or
// "no error".
std::string table_error(const std::string& name, const std::string& text) {
  try {
    AirfoilTable::read(write_table(name, text));
  } catch (const ConfigError& e) {
    return std::to_string(e.diagnostics()[0].loc.line) + ": " + e.diagnostics()[0].message;
  }
  return "no error";
}
}  // namespace

// Issue 19: a negative C_d had been accepted; "no data rows" had had no line.
TEST(AirfoilTable, RejectsNegativeDragAndLocatesEmptyTables) {
  const std::string rows = "-180,0,0.02\n-60,0,1\n0,0.1,0.01\n60,0,1\n150,0,1\n180,0,0.02\n";
  EXPECT_EQ(table_error("rl_ok_cd.csv", "alpha_deg,cl,cd\n" + rows), "no error");
  std::string negative = rows;
  negative.replace(negative.find("0.1,0.01"), 8, "0.1,-0.01");
  EXPECT_EQ(table_error("rl_neg_cd.csv", "alpha_deg,cl,cd\n" + negative), "4: cd must not be negative, got -0.01");
  EXPECT_EQ(table_error("rl_empty.csv", ""), "1: airfoil table has no data rows");
  EXPECT_EQ(table_error("rl_header_only.csv", "# c\nalpha_deg,cl,cd\n\n"), "2: airfoil table has no data rows");
}

// A coefficient of magnitude above 10 (C_l = 1e300 had run "ok" with C_T 0 and NaN blade maps) is
// an error at its line.
TEST(AirfoilTable, RejectsCoefficientsBeyondTen) {
  const std::string head = "alpha_deg,cl,cd,cm\n-180,0,0.02,0\n-60,0,1,0\n";
  const std::string tail = "60,0,1,0\n150,0,1,0\n180,0,0.02,0\n";
  EXPECT_EQ(table_error("rl_cl10.csv", head + "0,10,0.01,0\n" + tail), "no error");
  EXPECT_EQ(table_error("rl_cl_huge.csv", head + "0,1e300,0.01,0\n" + tail),
            "4: cl = 1e300 lies outside [-10, 10], beyond any section coefficient");
  EXPECT_EQ(table_error("rl_cd_huge.csv", head + "0,0.1,10.5,0\n" + tail),
            "4: cd = 10.5 lies outside [-10, 10], beyond any section coefficient");
  EXPECT_EQ(table_error("rl_mach_huge.csv", "mach,alpha_deg,cl,cd\n1e300,-180,0,0.02\n"),
            "2: mach = 1e300 must lie in [0, 1)");
  EXPECT_EQ(table_error("rl_mach_neg.csv", "mach,alpha_deg,cl,cd\n-1,-180,0,0.02\n"), "2: mach = -1 must lie in [0, 1)");
  EXPECT_EQ(table_error("rl_cm_huge.csv", head + "0,0.1,0.01,-11\n" + tail),
            "4: cm = -11 lies outside [-10, 10], beyond any section coefficient");
}

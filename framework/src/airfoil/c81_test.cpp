// Tests of the C81 reader/writer: round trip of the shipped tables, agreement with the CSV form,
// fixed-column parsing of run-together numbers, and malformed files rejected with file:line.
#include "airfoil/c81.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace rotorlab;

namespace {

std::string source(const std::string& rel) { return std::string(ROTORLAB_SOURCE_DIR) + "/" + rel; }

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

// A valid two-Mach table, 37 angles every 10°, in strict F7 columns (run-together negatives).
std::string small_table() {
  std::ostringstream s;
  std::string name = "TEST PLATE";
  name.resize(30, ' ');
  s << name << " 237 237 237\n";  // strict 6I2: 2 37 2 37 2 37
  for (int c = 0; c < 3; ++c) {
    s << "          0.3    0.6\n";
    for (int d = -180; d <= 180; d += 10) {
      char b[64];
      const double a = deg2rad(d);
      const double v = c == 0 ? 2.0 * std::sin(a) * std::cos(a) : c == 1 ? 0.01 + std::sin(a) * std::sin(a) : -0.1 * std::sin(a);
      std::snprintf(b, sizeof b, "%7.1f%7.4f%7.4f\n", double(d), v, 1.1 * v);
      s << b;
    }
  }
  return s.str();
}

void expect_error_at(const std::string& text, int line, const std::string& what) {
  const std::string p = write_file("rotorlab_c81_bad.c81", text);
  try {
    AirfoilTable::read(p);
    FAIL() << "no error for " << what;
  } catch (const ConfigError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_EQ(e.diagnostics()[0].loc.file, p);
    EXPECT_EQ(e.diagnostics()[0].loc.line, line) << what << ": " << e.what();
  }
}

}  // namespace

// The shipped C81 tables (tools/make_airfoil_tables.py) and the shipped CSV tables come from the
// same polars; the C81 form is sampled on 98 angles (1° in ±22°, 2° to ±30° and within 20° of
// ±180°, 10° between), so agreement is checked at the C81 angles to the F7 rounding (1.5e-4), and
// everywhere else the linear interpolation of the coarser grid must stay within 0.05 of the 0.5°
// CSV (the largest difference is at the mirrored stall near ±165°).
TEST(C81, ShippedTablesAgreeWithTheCsvForm) {
  for (const std::string n : {"naca0012", "naca23012"}) {
    const AirfoilTable c81 = AirfoilTable::read(source("data/airfoils/" + n + ".c81"));
    const AirfoilTable csv = AirfoilTable::read(source("data/airfoils/" + n + ".csv"));
    ASSERT_EQ(c81.polars().size(), 1u);
    EXPECT_TRUE(c81.prandtl_glauert());
    for (double a : c81.polars()[0].alpha) {
      EXPECT_NEAR(c81.at(a, 0.3).cl, csv.at(a, 0.3).cl, 1.5e-4) << n << " " << rad2deg(a);
      EXPECT_NEAR(c81.at(a, 0.3).cd, csv.at(a, 0.3).cd, 1.5e-4) << n << " " << rad2deg(a);
      EXPECT_NEAR(c81.at(a, 0.3).cm, csv.at(a, 0.3).cm, 1.5e-4) << n << " " << rad2deg(a);
    }
    for (double d = -179.5; d < 180.0; d += 1.0)
      EXPECT_NEAR(c81.at(deg2rad(d), 0.3).cl, csv.at(deg2rad(d), 0.3).cl, 0.05) << n << " " << d;
  }
}

// The multi-Mach tables (tools/make_airfoil_tables.py --machs 0.2,...,0.7: one XFOIL polar per Mach
// number, Re = 1e7 M) in both forms: the C81 and CSV agree at the C81 angles to the F7 rounding, and
// the attached lift slope rises with Mach at least as fast as Prandtl–Glauert, C_lα ∝ 1/√(1 − M²)
// (closed form, small perturbations). XFOIL's Kármán–Tsien correction on a 12 %-thick section gives
// 6 % (NACA 0012) more than PG between M = 0.2 and 0.6, so the band is PG to PG + 15 %. The tables do
// not model shock-induced stall (docs/weissinger_l.md), so C_l,max is not asserted.
TEST(C81, ShippedMultiMachTablesFollowCompressibility) {
  for (const std::string n : {"naca0012", "naca23012"}) {
    const AirfoilTable c81 = AirfoilTable::read(source("data/airfoils/" + n + "_mach.c81"));
    const AirfoilTable csv = AirfoilTable::read(source("data/airfoils/" + n + "_mach.csv"));
    ASSERT_EQ(c81.polars().size(), 6u) << n;
    ASSERT_EQ(csv.polars().size(), 6u) << n;
    EXPECT_FALSE(c81.prandtl_glauert());
    for (const auto& p : c81.polars())
      for (double a : p.alpha) {
        EXPECT_NEAR(c81.at(a, p.mach).cl, csv.at(a, p.mach).cl, 1.5e-4) << n << " M " << p.mach;
        EXPECT_NEAR(c81.at(a, p.mach).cd, csv.at(a, p.mach).cd, 1.5e-4) << n << " M " << p.mach;
      }
    const auto slope = [&](double m) {
      return (csv.at(deg2rad(2.0), m).cl - csv.at(deg2rad(-2.0), m).cl) / deg2rad(4.0);
    };
    const double ratio = slope(0.6) / slope(0.2);
    const double pg = std::sqrt(1.0 - 0.2 * 0.2) / std::sqrt(1.0 - 0.6 * 0.6);
    EXPECT_GE(ratio, pg) << n;
    EXPECT_LE(ratio, 1.15 * pg) << n;
  }
}

// read → write → read reproduces every coefficient to the F7 rounding (5e-5).
TEST(C81, RoundTripsTheShippedTables) {
  for (const std::string n : {"naca0012", "naca23012"}) {
    const AirfoilTable a = AirfoilTable::read(source("data/airfoils/" + n + ".c81"));
    std::stringstream s;
    write_c81_airfoil(a, s);
    const AirfoilTable b = read_c81_airfoil("roundtrip.c81", s);
    ASSERT_EQ(b.polars().size(), a.polars().size());
    const auto &pa = a.polars()[0], &pb = b.polars()[0];
    ASSERT_EQ(pb.alpha.size(), pa.alpha.size());
    for (std::size_t i = 0; i < pa.alpha.size(); ++i) {
      EXPECT_NEAR(pb.alpha[i], pa.alpha[i], 1e-9);
      EXPECT_NEAR(pb.cl[i], pa.cl[i], 5e-5);
      EXPECT_NEAR(pb.cd[i], pa.cd[i], 5e-5);
      EXPECT_NEAR(pb.cm[i], pa.cm[i], 5e-5);
    }
    EXPECT_EQ(b.name(), a.name());
  }
}

// Two Mach numbers, strict columns with run-together negatives (" -0.3420-0.3762"): values and
// linear Mach interpolation; multi-Mach tables are not Prandtl–Glauert corrected.
TEST(C81, ReadsFixedColumnsAndInterpolatesMach) {
  const AirfoilTable t = AirfoilTable::read(write_file("rotorlab_c81_ok.c81", small_table()));
  EXPECT_EQ(t.name(), "TEST PLATE");
  ASSERT_EQ(t.polars().size(), 2u);
  EXPECT_FALSE(t.prandtl_glauert());
  const double a = deg2rad(-10.0), v = 2.0 * std::sin(a) * std::cos(a);
  EXPECT_NEAR(t.at(a, 0.3).cl, v, 1e-4);
  EXPECT_NEAR(t.at(a, 0.6).cl, 1.1 * v, 1e-4);
  EXPECT_NEAR(t.at(a, 0.45).cl, 1.05 * v, 1e-4);
  EXPECT_NEAR(t.at(deg2rad(170.0), 0.3).cd, 0.01 + std::pow(std::sin(deg2rad(170.0)), 2), 1e-4);
}

TEST(C81, RejectsMalformedTablesWithLine) {
  const std::string ok = small_table();
  std::vector<std::string> lines;
  {
    std::istringstream is(ok);
    for (std::string l; std::getline(is, l);) lines.push_back(l);
  }
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + "\n";
    return s;
  };
  // header with 5 counts
  {
    auto v = lines;
    v[0] = v[0].substr(0, 30) + " 2 37 2 37 2";
    expect_error_at(join(v), 1, "short header");
  }
  // non-numeric coefficient on line 5 (third CL row)
  {
    auto v = lines;
    v[4].replace(7, 7, "  abc  ");
    expect_error_at(join(v), 5, "non-numeric");
  }
  // angles not increasing: swap rows on lines 3 and 4
  {
    auto v = lines;
    std::swap(v[2], v[3]);
    expect_error_at(join(v), 4, "decreasing alpha");
  }
  // truncated file: ends inside the CM table
  {
    auto v = lines;
    v.resize(v.size() - 5);
    expect_error_at(join(v), static_cast<int>(v.size()), "truncated");
  }
  // only −20…20°: not the full circle (reported after the CM table, at its last line)
  {
    std::ostringstream s;
    s << "SHORT                         " << " 1 5 1 5 1 5\n";  // name: 30 columns
    for (int c = 0; c < 3; ++c) {
      s << "           0.3\n";
      for (int d = -20; d <= 20; d += 10) s << "  " << d << (d < 0 ? "   " : d == 0 ? "     " : "    ") << " 0.1000\n";
    }
    expect_error_at(s.str(), 19, "range");
  }
  // Issue 19: a negative drag coefficient (second CD row, line 42) had been accepted
  {
    auto v = lines;
    v[41].replace(7, 7, "-0.0100");
    expect_error_at(join(v), 42, "negative CD");
  }
  // a lift coefficient beyond ±10 (third CL row, line 5) is refused like the CSV form's
  {
    auto v = lines;
    v[4].replace(7, 7, "12.0000");
    expect_error_at(join(v), 5, "CL beyond 10");
  }
  expect_error_at("", 1, "empty");  // had had no line
}

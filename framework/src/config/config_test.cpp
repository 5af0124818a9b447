// Tests of YAML composition (extends, remove, --set) and schema validation messages.
#include "config/case_config.hpp"
#include "config/diagnostics.hpp"
#include "config/validate.hpp"
#include "config/yaml_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace rotorlab;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("rotorlab_config_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

ParamSchema demo_schema() {
  ParamSchema s("demo");
  s.required<double>("radius", "Rotor radius", "m").positive();
  s.optional<int>("blades", 2, "Blade count").min(1);
  s.optional<double>("twist_deg", -8.0, "Twist", "deg");
  s.optional<std::string>("model", "landgrebe", "Model").one_of({"landgrebe", "kocurek_tangler"});
  s.optional<Vec3>("hub", Vec3::Zero(), "Hub", "m");
  return s;
}

}  // namespace

TEST(Yaml, ExtendsDeepMergesAndSetOverrides) {
  const fs::path d = scratch("extends");
  write(d / "base.yaml", "a:\n  x: 1\n  y: 2\nlist: [1, 2]\nrotors:\n  upper: {r: 1}\n  prop: {r: 2}\n");
  write(d / "child.yaml", "extends: base.yaml\nremove: [rotors.prop]\na:\n  y: 3\n  z: 4\nlist: [9]\n");
  ConfigNode n = load_case((d / "child.yaml").string());
  EXPECT_EQ(n.at_path("a.x")->scalar, "1");  // kept from the base
  EXPECT_EQ(n.at_path("a.y")->scalar, "3");  // overridden
  EXPECT_EQ(n.at_path("a.z")->scalar, "4");  // added
  ASSERT_EQ(n.at_path("list")->seq.size(), 1u);  // lists replace, not append
  EXPECT_EQ(n.at_path("rotors.prop"), nullptr);  // removed
  EXPECT_NE(n.at_path("rotors.upper"), nullptr);
  EXPECT_EQ(n.at_path("a.y")->loc.file, (d / "child.yaml").string());
  EXPECT_EQ(n.at_path("a.y")->loc.line, 4);
  EXPECT_EQ(n.at_path("a.x")->loc.file, (d / "base.yaml").string());
  apply_overrides(n, {"a.x=7", "new.deep.key=[1, 2, 3]"});
  EXPECT_EQ(n.at_path("a.x")->scalar, "7");
  EXPECT_EQ(n.at_path("new.deep.key")->seq.size(), 3u);
}

// remove drops inherited keys before the file's own are merged, so a removed block can be
// written anew (the ABC VTM case drops the base's quick: block, whose blade key it does not have).
TEST(Yaml, RemoveActsOnInheritedKeysBeforeTheFilesOwn) {
  const fs::path d = scratch("remove_own");
  write(d / "base.yaml", "quick:\n  blade.stations: 20\n  time.revolutions: 2\n");
  write(d / "child.yaml", "extends: base.yaml\nremove: [quick]\nquick:\n  time.revolutions: 3\n");
  ConfigNode n = load_case((d / "child.yaml").string());
  const ConfigNode* q = n.at_path("quick");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->find("blade.stations"), nullptr);
  ASSERT_NE(q->find("time.revolutions"), nullptr);
  EXPECT_EQ(q->find("time.revolutions")->scalar, "3");
}

TEST(Yaml, CyclicExtendsIsReported) {
  const fs::path d = scratch("cycle");
  write(d / "a.yaml", "extends: b.yaml\nx: 1\n");
  write(d / "b.yaml", "extends: a.yaml\ny: 1\n");
  try {
    load_case((d / "a.yaml").string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cyclic extends"), std::string::npos) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, 1);
  }
}

TEST(Yaml, RemovingAMissingPathIsAnError) {
  const fs::path d = scratch("remove");
  write(d / "a.yaml", "x: 1\nremove: [rotors.nothing]\n");
  try {
    load_case((d / "a.yaml").string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].message, "nothing to remove at 'rotors.nothing'");
  }
}

TEST(Validate, CollectsEveryErrorWithLocationAndHint) {
  ConfigNode n = parse_yaml("radus: 1.0\nblades: 0\nmodel: landgrebee\nhub: [1, 2]\n", "case.yaml");
  std::vector<Diagnostic> d;
  validate_block(n, demo_schema(), "wake", d, {"type"});
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d[0].format(),
            "case.yaml:1:1: error: wake.radus: unknown key\n  hint: did you mean 'radius'? valid keys: "
            "radius, blades, twist_deg, model, hub");
  EXPECT_EQ(d[1].format(), "case.yaml:2:9: error: wake.blades: value 0 is out of range: must be >= 1");
  EXPECT_EQ(d[2].message, "'landgrebee' is not a valid choice");
  EXPECT_EQ(d[2].hint, "did you mean 'landgrebe'? valid choices: landgrebe, kocurek_tangler");
  EXPECT_EQ(d[3].message, "expected 3 values, got 2");
  EXPECT_EQ(d[4].path, "wake.radius");
  EXPECT_EQ(d[4].message, "missing required key (double, m)");
}

TEST(Validate, ConvertsDegreesAndFillsDefaults) {
  ConfigNode n = parse_yaml("radius: 2.5\n", "c.yaml");
  std::vector<Diagnostic> d;
  Params p = validate_block(n, demo_schema(), "x", d);
  ASSERT_TRUE(d.empty());
  EXPECT_DOUBLE_EQ(p.get<double>("radius"), 2.5);
  EXPECT_NEAR(p.get<double>("twist_deg"), -8.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(p.get<int>("blades"), 2);
  EXPECT_EQ(p.location("radius").line, 1);
}

TEST(Diagnostics, ClosestMatch) {
  EXPECT_EQ(closest_match("prescribed", {"uniform_inflow", "prescribed_wake", "vtm"}), "prescribed_wake");
  EXPECT_EQ(closest_match("zzzz", {"uniform_inflow", "vtm"}), "");
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

// Issue 19: an integer is checked against the range of int before the schema's bounds, never cut
// to int (4294967298 had become 2 blades, 2147483648 a negative count).
TEST(Validate, IntegersBeyondTheRangeOfIntAreRejected) {
  ConfigNode n = parse_yaml("blades: 4294967298\nradius: 1\n", "c.yaml");
  std::vector<Diagnostic> d;
  validate_block(n, demo_schema(), "x", d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].format(), "c.yaml:1:9: error: x.blades: value 4294967298 is out of range: must be <= "
                           "2147483647 (the range of int)");
  for (const char* v : {"2147483648", "99999999999999999999"}) {
    d.clear();
    validate_block(parse_yaml(std::string("blades: ") + v + "\nradius: 1\n", "c.yaml"), demo_schema(), "x", d);
    ASSERT_EQ(d.size(), 1u) << v;
    EXPECT_EQ(d[0].message, std::string("value ") + v + " is out of range: must be <= 2147483647 (the range of int)");
  }
  d.clear();  // below int, with a schema minimum: the schema's bound is the one stated
  validate_block(parse_yaml("blades: -99999999999999999999\nradius: 1\n", "c.yaml"), demo_schema(), "x", d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "value -99999999999999999999 is out of range: must be >= 1");
  d.clear();
  Params p = validate_block(parse_yaml("blades: 2147483647\nradius: 1\n", "c.yaml"), demo_schema(), "x", d);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(p.get<int>("blades"), 2147483647);
}

TEST(Params, GetIntRefusesAValueOutsideInt) {
  Params p("wake", SourceLocation{"c.yaml", 1, 1});
  p.set("cells", 4294967298L, SourceLocation{"c.yaml", 3, 8});
  try {
    (void)p.get<int>("cells");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].format(), "c.yaml:3:8: error: wake.cells: value 4294967298 is out of the range of int");
  }
  EXPECT_EQ(p.get<long>("cells"), 4294967298L);
}

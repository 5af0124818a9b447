// Tests of YAML composition (extends, remove, --set) and schema validation messages.
#include "config/case_config.hpp"
#include "config/diagnostics.hpp"
#include "config/text_file.hpp"
#include "config/validate.hpp"
#include "config/yaml_loader.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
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

// Issue 19: inputs that are not regular files, or too large, are refused before they are read
// (a FIFO had blocked and /dev/zero had been read without end).
TEST(TextFile, RefusesDevicesFifosAndFilesBeyondTheLimit) {
  const fs::path d = scratch("text_file");
  auto message = [](const std::string& path, std::size_t limit) {
    try {
      read_text_file(path, limit, "file");
    } catch (const ConfigError& e) {
      return e.diagnostics()[0].message;
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("/dev/zero", kMaxYamlBytes), "cannot read file '/dev/zero': not a regular file");
  const std::string fifo = (d / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(message(fifo, kMaxYamlBytes), "cannot read file '" + fifo + "': not a regular file");
  EXPECT_EQ(message(d.string(), kMaxYamlBytes), "cannot read file '" + d.string() + "': a directory");
  write(d / "big.yaml", std::string(101, 'x'));
  EXPECT_EQ(message((d / "big.yaml").string(), 100),
            "cannot read file '" + (d / "big.yaml").string() + "': larger than the limit of 100 bytes");
  EXPECT_EQ(read_text_file((d / "big.yaml").string(), 101, "file"), std::string(101, 'x'));
  EXPECT_EQ(message((d / "none.yaml").string(), 100),
            "cannot read file '" + (d / "none.yaml").string() + "': No such file or directory");
}

// Issue 19: a recursive alias had overflowed the stack, an alias bomb had expanded to gigabytes, a
// second document had been ignored.
TEST(Yaml, AliasesAndDocumentsStayWithinTheLimits) {
  auto message = [](const std::string& text) {
    try {
      parse_yaml(text, "c.yaml");
    } catch (const ConfigError& e) {
      return e.diagnostics()[0].format();
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("description: &a [*a]\n"),
            "c.yaml:1:14: error: YAML nesting deeper than 64 levels\n  hint: is an alias used inside the node it names?");
  std::string bomb = "b0: &b0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 6; ++i) {
    bomb += "b" + std::to_string(i) + ": &b" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) bomb += (k ? ", *b" : "*b") + std::to_string(i - 1);
    bomb += "]\n";
  }
  EXPECT_NE(message(bomb).find("error: YAML document has more than 100000 nodes (aliases expanded)"), std::string::npos);
  EXPECT_EQ(message("a: 1\n---\nb: 2\n"),
            "c.yaml:3:1: error: a second YAML document\n  hint: a case file holds one document: remove the '---' "
            "line or split the file");
  EXPECT_EQ(message("a: [[[[1]]]]\n"), "no error");
  EXPECT_EQ(message("a: 1\nb: 2\na: 3\n"),
            "c.yaml:3:1: error: a: duplicate key\n  hint: each key may appear once per block");
}

// Issue 19: text after the top-level node that no YAML rule takes (a ',' in block context) had
// made yaml-cpp 0.7's LoadAll loop without end, adding a null document per turn until memory ran
// out. Run in a child process, so that such a loop ends the test (SIGALRM) instead of hanging it.
TEST(Yaml, TextAfterTheTopLevelNodeIsAnErrorNotAHang) {
  EXPECT_EXIT(
      {
        alarm(3);
        for (const char* text : {"[1], [2]\na: 1\n", "{a: 1}, x\n", "\"a\", b\n"}) {
          try {
            parse_yaml(text, "c.yaml");
          } catch (const ConfigError& e) {
            const Diagnostic& d = e.diagnostics()[0];
            std::fprintf(stderr, "%s %s|", d.loc.str().c_str(), d.message.c_str());
          }
        }
        std::exit(3);
      },
      ::testing::ExitedWithCode(3),
      "^c\\.yaml:1:4 YAML syntax error: text after the top-level node\\|"
      "c\\.yaml:1:7 YAML syntax error: text after the top-level node\\|"
      "c\\.yaml:1:4 YAML syntax error: text after the top-level node\\|$");
}

// Issue 19: a map of 99 990 keys (within the node limit) loads and merges in linear time (the
// duplicate check and the merge had been quadratic: 52 s for 200 000 keys); order is kept.
TEST(Yaml, LargeMapsLoadAndMergeInOrder) {
  const fs::path d = scratch("large_map");
  std::string text = "description:\n";
  for (int i = 0; i < 99990; ++i) text += "  k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  write(d / "base.yaml", text);
  write(d / "child.yaml", "extends: base.yaml\ndescription:\n  k5: five\n  new: 1\n");
  const ConfigNode n = load_case((d / "child.yaml").string());
  const ConfigNode* m = n.find("description");
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->map.size(), 99991u);
  EXPECT_EQ(m->map[5].value.scalar, "five");
  EXPECT_EQ(m->map[99989].key, "k99989");
  EXPECT_EQ(m->map[99990].key, "new");
}

TEST(Yaml, ExtendsAndRemoveOfTheWrongTypeAreErrors) {
  const fs::path d = scratch("wrong_type");
  auto message = [&](const std::string& text) {
    write(d / "c.yaml", text);
    try {
      load_case((d / "c.yaml").string());
    } catch (const ConfigError& e) {
      return e.diagnostics()[0].path + ": " + e.diagnostics()[0].message;
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("extends: {a: 1}\n"), "extends: expected a file name or a list of them");
  EXPECT_EQ(message("extends: [[a.yaml]]\n"), "extends: expected a file name");
  EXPECT_EQ(message("remove: {a: 1}\n"), "remove: expected a dotted path or a list of them");
  EXPECT_EQ(message("remove: [[a]]\n"), "remove: expected a dotted path");
}

// A model switch by --set (presets.hpp) on a case with a fitted wake key and a per-rotor blade
// block, with a preset folder of one file.
TEST(ModelSwitch, DropsTheOldKeysAppliesThePresetAndLetsLaterSetsWin) {
  const fs::path d = scratch("switch");
  fs::create_directories(d / "presets" / "wake");
  write(d / "presets" / "wake" / "w2.yaml",
        "b1:\n  note: switch the blade\n  blade: {type: b2, extent: 60}\n  wake: {depth: 3, width: 4}\n"
        "  fitted: {wake.width: {experiment: E}}\n");
  write(d / "case.yaml",
        "rotors:\n  r: {blade: {stations: 12}}\n  s: {blade: {type: b3, q: 1}}\nblade: {type: b1, stations: 40}\n"
        "wake: {type: w1, kappa: 1.15}\nfitted:\n  wake.kappa: {experiment: E}\n  rotors.s.blade.q: {experiment: E}\n");
  ::setenv("ROTORLAB_PRESETS_DIR", (d / "presets").c_str(), 1);
  ConfigNode root = load_case((d / "case.yaml").string());
  std::vector<std::string> notes;
  apply_overrides(root, {"wake.type=w2", "wake.depth=7"}, &notes);
  ::unsetenv("ROTORLAB_PRESETS_DIR");
  EXPECT_EQ(root.at_path("wake")->to_yaml(), "type: w2\ndepth: 7\nwidth: 4\n");
  EXPECT_EQ(root.at_path("blade")->to_yaml(), "type: b2\nextent: 60\n");
  EXPECT_TRUE(root.at_path("rotors.r.blade")->map.empty());       // inherited keys of b1 dropped
  EXPECT_EQ(root.at_path("rotors.s.blade.q")->scalar, "1");       // its own model: kept
  EXPECT_EQ(root.at_path("fitted.wake.kappa"), nullptr);
  EXPECT_EQ(root.find("fitted")->map.size(), 2u);                  // rotors.s.blade.q and the preset's
  EXPECT_EQ(root.find("fitted")->map[1].key, "wake.width");
  ASSERT_EQ(notes.size(), 7u);
  EXPECT_EQ(notes[0], "--set wake.type=w2: replaces w1; dropped its keys wake.kappa");
  EXPECT_EQ(notes[2], "switch the blade");
  EXPECT_EQ(notes[4], "dropped rotors.r.blade.{stations}: keys of the blade model switched away from");
}

TEST(ModelSwitch, TheSameTypeOrAMissingPresetChangesOnlyWhatWasSet) {
  const fs::path d = scratch("switch_same");
  write(d / "case.yaml", "blade: {type: b1, stations: 40}\nwake: {type: w1, kappa: 1.15}\n");
  ::setenv("ROTORLAB_PRESETS_DIR", (d / "none").c_str(), 1);
  ConfigNode root = load_case((d / "case.yaml").string());
  std::vector<std::string> notes;
  apply_overrides(root, {"wake.type=w1", "blade.type=b9"}, &notes);
  ::unsetenv("ROTORLAB_PRESETS_DIR");
  EXPECT_EQ(root.at_path("wake.kappa")->scalar, "1.15");
  EXPECT_EQ(root.at_path("blade")->to_yaml(), "type: b9\n");
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[1], "no preset file " + (d / "none" / "wake" / "w1.yaml").string() +
                          " for the w1 wake; only the type changed");
}

// The user's own blade choice stands against a preset that would change it; --unset first makes
// a new block, not a switch.
TEST(ModelSwitch, APresetNeverOverridesTheTypeTheUserChoseAndANewBlockIsNoSwitch) {
  const fs::path d = scratch("switch_user");
  fs::create_directories(d / "presets" / "wake");
  write(d / "presets" / "wake" / "w2.yaml", "b1:\n  blade: {type: b2}\n  wake: {depth: 3}\n");
  write(d / "case.yaml", "blade: {type: b2, extent: 60}\nwake: {type: w2, kappa: 1.15}\n");
  ::setenv("ROTORLAB_PRESETS_DIR", (d / "presets").c_str(), 1);
  ConfigNode root = load_case((d / "case.yaml").string());
  std::vector<std::string> notes;
  apply_overrides(root, {"blade.type=b1"}, &notes);
  EXPECT_EQ(root.at_path("blade")->to_yaml(), "type: b1\n");
  EXPECT_EQ(root.at_path("wake.depth")->scalar, "3");
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_EQ(notes[1], "preset " + (d / "presets" / "wake" / "w2.yaml").string() +
                          " (b1) would make blade.type b2; not applied: blade.type was set on the command line");
  ConfigNode fresh = load_case((d / "case.yaml").string());
  notes.clear();
  apply_unsets(fresh, {"wake"}, &notes);
  apply_overrides(fresh, {"wake.type=w3"}, &notes);
  ::unsetenv("ROTORLAB_PRESETS_DIR");
  EXPECT_EQ(fresh.at_path("wake")->to_yaml(), "type: w3\n");
  EXPECT_TRUE(notes.empty());
}

// The strict YAML reader (src/io/yaml_strict.cc): every error names the file, the line and the
// key path; unknown keys list the allowed ones; override nodes are named by their label.
#include "io/yaml_strict.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "error_of.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_yaml.h"

namespace sinav {
namespace {

using test::error_of;

TEST(StrictMap, ReadsValuesAndNamesTheKeyPathInErrors) {
  const YAML::Node doc = io::parse_yaml("a: 1.5\nb: {n: 7, s: two}\nflag: true\n", "f.yaml");
  io::StrictMap top(doc, "f.yaml", "");
  EXPECT_EQ(top.number("a", 0.0, 0.0, 2.0, "[0, 2]"), 1.5);
  EXPECT_EQ(top.number("missing", 4.0, 0.0, 9.0, "[0, 9]"), 4.0);  // absent: the fallback
  EXPECT_TRUE(top.boolean("flag", false));
  io::StrictMap b = top.child("b");
  EXPECT_EQ(b.key_path("n"), "b.n");
  EXPECT_EQ(error_of([&] { b.integer("n", 0, 0, 5); }),
            "f.yaml:2: key 'b.n': 7 is out of range (allowed: 0 to 5)");
  EXPECT_EQ(error_of([&] {
              b.text("s", "one", {"one", "three"});
            }).rfind("f.yaml:2: key 'b.s'", 0),
            0u);
  EXPECT_EQ(error_of([&] { top.number("flag", 0.0, 0.0, 1.0, "[0, 1]"); }),
            "f.yaml:3: key 'flag': expected a number, got 'true'");
}

// yaml-cpp's node for a missing key throws its own "invalid node" from IsSequence() and the
// like; the reader hands out an undefined node instead, so a plan without its list gets the
// reader's message (CalibrationPlan.MistakesNameTheLine, SweepPlanFile.MistakesNameTheLineOrTheCell).
TEST(StrictMap, AMissingKeyIsAnUndefinedNode) {
  const YAML::Node doc = io::parse_yaml("a: 1\n", "f.yaml");
  io::StrictMap m(doc, "f.yaml", "");
  const YAML::Node missing = m.node("list");
  EXPECT_FALSE(missing.IsDefined());
  EXPECT_NO_THROW((void)missing.IsSequence());
  EXPECT_EQ(error_of([&] { m.fail(missing, "list", "is required"); }),
            "f.yaml:1: key 'list': is required");
}

TEST(StrictMap, FinishListsTheKeysThatWereAskedFor) {
  const YAML::Node doc = io::parse_yaml("dt: 0.1\ndtt: 3\n", "f.yaml");
  io::StrictMap m(doc, "f.yaml", "sim");
  m.number("dt", 0.25, 0.0, 1.0, "[0, 1]");
  m.number("horizon", 5.0, 0.0, 10.0, "[0, 10]");
  EXPECT_EQ(error_of([&] { m.finish(); }),
            "f.yaml:2: unknown key 'sim.dtt' (allowed: dt, horizon)");
}

TEST(StrictMap, OverrideNodesAreNamedByTheirLabel) {
  YAML::Node doc = io::parse_yaml("r_si: 2\n", "f.yaml");
  auto origins = std::make_shared<io::NodeOrigins>();
  YAML::Node override_value = YAML::Load("-3");
  doc["r_si"] = override_value;
  origins->add(doc["r_si"], "--set reward.r_si");
  io::StrictMap m(doc, "f.yaml", "reward", origins);
  EXPECT_EQ(error_of([&] { m.number("r_si", 1.0, 0.0, 10.0, "[0, 10] m"); }),
            "--set reward.r_si: key 'reward.r_si': -3 is out of range (allowed: [0, 10] m)");
}

// docs/configs.md documents every key the resolved config has.
// Found by fuzz_scene (docs/reliability.md): a list or map as a key escaped as yaml-cpp's "bad
// conversion" instead of an error naming the line. Repeated keys were dropped silently.
TEST(YamlStrict, KeysAreNamesAndUnique) {
  const std::string list_key =
      "robot: {start: [0, 0], goal: [1, 0]}\nhumans:\n  - {start: [4, 0.5], [0, 0], radius: 1}\n";
  EXPECT_EQ(error_of([&] { parse_scene_yaml(list_key, "s.yaml"); }),
            "s.yaml:3: a key must be a name, got a list");
  EXPECT_EQ(error_of([&] { parse_experiment_config("reward: {? {a: 1} : 2}\n", "c.yaml"); }),
            "c.yaml:1: a key must be a name, got a map");
  EXPECT_EQ(error_of([&] {
              parse_experiment_config("reward:\n  r_si: 2\nreward:\n  R_g: 5\n", "c.yaml");
            }),
            "c.yaml:3: duplicate key 'reward' (first at line 1)");
  EXPECT_EQ(error_of([&] {
              parse_scene_yaml("robot: {start: [0, 0], goal: [1, 0], start: [2, 2]}\n", "s.yaml");
            }),
            "s.yaml:1: duplicate key 'start' (first at line 1)");
}

}  // namespace
}  // namespace sinav

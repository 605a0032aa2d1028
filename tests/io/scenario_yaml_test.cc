// Scene files (src/io/scenario_yaml.cc): a good file loads every field; a malformed one fails
// naming the file, the line and the key.
#include "sinav/io/scenario_yaml.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "fixtures.h"
#include "sinav/env/scenario.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

using test::same_scene;

constexpr const char* kGoodScene = R"(name: two_humans
robot: {start: [-5, 0], goal: [5, 0], v_pref: 1.0}
humans:
  - {start: [3, 0.2], goal: [-7, 0.2], v_pref: 0.8, r_prox: 0.5, c: 0.4, policy: orca}
  - {start: [0, 3], goal: [0, 3], policy: static}
time_limit: 30
sim: {dt: 0.1, safety_margin: 0.02}
)";

struct BadCase {
  const char* text;
  int line;
  const char* key;
};

TEST(SceneYaml, GoodFileLoads) {
  const std::string path = ::testing::TempDir() + "/good_scene.yaml";
  std::ofstream(path) << kGoodScene;
  const Scene s = load_scene_yaml(path);
  ASSERT_EQ(s.num_agents(), 3);
  EXPECT_EQ(s.name, "two_humans");
  EXPECT_EQ(s.agents[0].goal, Vec2(5, 0));
  EXPECT_EQ(s.agents[1].start, Vec2(3, 0.2));
  EXPECT_EQ(s.agents[1].v_pref, 0.8);
  EXPECT_EQ(s.agents[1].r_prox, 0.5);
  EXPECT_EQ(s.agents[1].cooperation, 0.4);
  EXPECT_EQ(s.agents[2].policy, HumanPolicy::kStatic);
  EXPECT_EQ(s.agents[2].v_pref, 1.0);  // default
  EXPECT_EQ(s.time_limit, 30.0);
  EXPECT_EQ(s.config.dt, 0.1);
  EXPECT_EQ(s.config.safety_margin, 0.02);
  // Through the scenario layer: a file scene is a fixed scenario.
  const ScenarioSpec spec = resolve_scenario(path);
  EXPECT_EQ(scenario_num_humans(spec), 2);
  EXPECT_TRUE(same_scene(make_scene(spec, 1), make_scene(spec, 2)));
  EXPECT_EQ(make_scene(spec, 1).time_limit, 30.0);
}

TEST(SceneYaml, MalformedFilesNameFileLineAndKey) {
  const BadCase cases[] = {
      {"robot: {start: [0, 0], goal: [1, 0]}\nhumans:\n  - {start: [1, 1], goal: [2, 2], v_pref: "
       "fast}\n",
       3, "humans[0].v_pref"},
      {"robot: {start: [0, 0], goal: [1, 0]}\nhumans:\n  - start: [1, 1]\n    goal: [2, 2]\n    "
       "r_prox: -1\n",
       5, "humans[0].r_prox"},
      {"robot: {start: [0, 0], goal: [1, 0]}\nhumans:\n  - {start: [1, 1], goal: [2, 2], "
       "colour: red}\n",
       3, "humans[0].colour"},
      {"robot: {start: [0, 0], goal: [1, 0]}\nsim:\n  dt: 0\n", 3, "sim.dt"},
      {"robot:\n  start: [0, 0, 3]\n  goal: [1, 0]\n", 2, "robot.start"},
      {"robot: {start: [0, 0], goal: [1, 0]}\nhumans:\n  - {start: [1, 1], goal: [2, 2], "
       "policy: dance}\n",
       3, "humans[0].policy"},
      // Three humans on one point used to be accepted and then walked in lockstep, colliding.
      {"robot: {start: [-5, 0], goal: [5, 0]}\nhumans:\n  - {start: [3, 0], goal: [-7, 0]}\n"
       "  - {start: [3, 0], goal: [-7, 1]}\n  - {start: [3, 0], goal: [-7, 2]}\n",
       4, "humans[1].start"},
      {"robot: {start: [0, 0], goal: [5, 0]}\nhumans:\n  - {start: [0.5, 0], goal: [-7, 0]}\n",
       3, "the robot"},
      // A NaN coordinate is named as such, not as "expected a list [x, y]".
      {"robot: {start: [.nan, 0], goal: [1, 0]}\n", 1, "must be finite"},
  };
  int k = 0;
  for (const BadCase& c : cases) {
    const std::string path = ::testing::TempDir() + "/bad_scene_" + std::to_string(k++) + ".yaml";
    std::ofstream(path) << c.text;
    try {
      load_scene_yaml(path);
      ADD_FAILURE() << "no exception for " << c.text;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path + ":" + std::to_string(c.line)), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
    }
  }
}

TEST(SceneYaml, SyntaxErrorNamesFileAndLine) {
  try {
    parse_scene_yaml("robot: {start: [0, 0], goal: [1, 0]}\nhumans: [\n  {start: [1, 1]\n",
                     "broken.yaml");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scene_yaml("/nonexistent/scene.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace sinav

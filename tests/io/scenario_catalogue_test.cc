// The scenario catalogue (include/sinav/io/scenario_catalogue.h): every name resolves and is
// listed, an unknown one lists them all, the number of humans fits the kind or is refused as the
// humans' error. Mixtures (ScenarioMixture): each episode draws one part with its weight; every
// part takes the mixture's humans, robot and sim settings; the name's errors name the part; a
// config with a mixture reads back as it was written.
#include "sinav/io/scenario_catalogue.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "error_of.h"
#include "fixtures.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_yaml.h"

namespace sinav {
namespace {

using test::error_of;

TEST(ScenarioCatalogue, NamesResolveAndAreListed) {
  EXPECT_EQ(scenario_names().size(),
            built_in_scenario_names().size() + recorded_scene_names().size());
  for (const std::string& name : built_in_scenario_names()) {
    const ScenarioSpec s = named_scenario(name);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(has_recorded_part(s)) << name;
    EXPECT_NO_THROW(check_scenario_name(name));
  }
  for (const std::string& name : recorded_scene_names()) {
    const ScenarioSpec s = named_scenario(name);
    ASSERT_TRUE(std::holds_alternative<RecordedScene>(s.kind)) << name;
    EXPECT_GT(scenario_num_humans(s), 0) << name;
  }
  EXPECT_EQ(std::get<RecordedScene>(named_scenario("univ").kind).files.size(), 2u);
  EXPECT_EQ(std::get<RecordedScene>(named_scenario("zara1_reactive").kind).people,
            HumanPolicy::kReplayReactive);
  EXPECT_EQ(std::get<Passing>(named_scenario("standing_noprox").kind).r_prox, 0.0);
  EXPECT_EQ(std::get<CircleCrossing>(named_scenario("circle_crossing_he").kind).proxemics,
            ProxemicMode::kHeterogeneous);
}

// One message for a name the catalogue does not hold, whoever asks: it lists every name.
TEST(ScenarioCatalogue, AnUnknownNameListsEveryName) {
  for (const std::string& typo : {"circle_crossing_xx", "zara3"}) {
    try {
      resolve_scenario(typo);
      FAIL() << typo;
    } catch (const ScenarioNameError& e) {
      EXPECT_EQ(e.key(), ScenarioNameError::Key::kName);
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("unknown scenario '" + typo + "' (valid: ", 0), 0u) << msg;
      for (const std::string& n : scenario_names()) EXPECT_NE(msg.find(n), std::string::npos);
      EXPECT_NE(msg.find("joined by '+'"), std::string::npos) << msg;
      EXPECT_NE(msg.find(".yaml"), std::string::npos) << msg;
    }
  }
  EXPECT_THROW(check_scenario_name("hotel+eth"), ScenarioNameError);  // a mixture is no name
  EXPECT_NO_THROW(check_scenario_name("zara2_reactive"));
  const std::string in_config =
      error_of([] { parse_experiment_config("scenario: {name: zara3}", "c.yaml"); });
  EXPECT_EQ(in_config,
            "c.yaml:1: key 'scenario.name': " + error_of([] { resolve_scenario("zara3"); }));
}

// The number of humans is the generators' to set; the others refuse it as its own error.
TEST(ScenarioCatalogue, TheNumberOfHumansFitsTheKind) {
  EXPECT_EQ(scenario_num_humans(resolve_scenario("circle_crossing", 12)), 12);
  EXPECT_EQ(scenario_num_humans(resolve_scenario("square_crossing", 3)), 3);
  EXPECT_EQ(scenario_num_humans(resolve_scenario("passing_prox", 2)), 2);
  const std::string scene = (std::filesystem::temp_directory_path() /
                             ("sinav_catalogue_" + std::to_string(::getpid()) + ".yaml"))
                                .string();
  std::ofstream(scene) << "robot: {start: [0, 0], goal: [4, 0]}\n"
                          "humans:\n  - {start: [2, 1], goal: [2, -1]}\n";
  EXPECT_EQ(scenario_num_humans(resolve_scenario(scene, 1)), 1);
  for (const auto& [name, humans] : std::vector<std::pair<std::string, int>>{
           {"passing_prox", 3}, {"hotel", 5}, {"hotel+eth", 5}, {scene, 4}}) {
    try {
      resolve_scenario(name, humans);
      FAIL() << name;
    } catch (const ScenarioNameError& e) {
      EXPECT_EQ(e.key(), ScenarioNameError::Key::kHumans) << name << ": " << e.what();
    }
  }
  std::filesystem::remove(scene);
}

TEST(ScenarioMixture, DrawsEachPartWithItsWeight) {
  const ScenarioSpec spec = resolve_scenario("circle_crossing*3+hotel");
  ASSERT_TRUE(std::holds_alternative<ScenarioMixture>(spec.kind));
  EXPECT_EQ(scenario_num_humans(spec), scenario_num_humans(named_scenario("hotel")));
  int recorded = 0;
  const int n = 2000;
  for (uint64_t seed = 0; seed < n; ++seed) {
    const Scene s = make_scene(spec, seed);
    recorded += s.tracks.empty() ? 0 : 1;
    if (s.tracks.empty()) {
      EXPECT_EQ(s.num_humans(), 7) << seed;
    }
  }
  // 1/4 of the episodes in hotel: binomial standard deviation ~0.0097.
  EXPECT_NEAR(static_cast<double>(recorded) / n, 0.25, 0.04);
}

TEST(ScenarioMixture, OneSeedOneEpisode) {
  const ScenarioSpec spec = resolve_scenario("zara1+circle_crossing_he");
  for (uint64_t seed = 0; seed < 20; ++seed) {
    EXPECT_TRUE(test::same_scene(make_scene(spec, seed), make_scene(spec, seed))) << seed;
  }
}

// The parts are built with the mixture's settings, not their own.
TEST(ScenarioMixture, PartsTakeTheMixtureSettings) {
  ScenarioSpec spec = resolve_scenario("circle_crossing+zara1");
  spec.humans.radius = 0.2;
  spec.humans.r_prox_min = spec.humans.r_prox_max = 0.4;
  spec.robot.v_pref = 0.7;
  spec.sim.dt = 0.1;
  bool seen_recorded = false, seen_circle = false;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const Scene s = make_scene(spec, seed);
    (s.tracks.empty() ? seen_circle : seen_recorded) = true;
    EXPECT_EQ(s.config.dt, 0.1);
    EXPECT_EQ(s.agents[0].v_pref, 0.7);
    for (int i = 1; i < s.num_agents(); ++i) {
      EXPECT_EQ(s.agents[i].radius, 0.2) << seed;
      EXPECT_EQ(s.agents[i].r_prox, 0.4) << seed;
    }
  }
  EXPECT_TRUE(seen_recorded);
  EXPECT_TRUE(seen_circle);
}

TEST(ScenarioMixture, ErrorsNameThePart) {
  auto err = [](const std::string& name) { return error_of([&] { resolve_scenario(name); }); };
  EXPECT_NE(err("hotel+zara9").find("part 'zara9'"), std::string::npos) << err("hotel+zara9");
  EXPECT_NE(err("hotel*0+eth").find("weight"), std::string::npos);
  EXPECT_NE(err("hotel*x+eth").find("weight"), std::string::npos);
  EXPECT_NE(err("hotel*nan+eth").find("weight"), std::string::npos);
  EXPECT_NE(err("hotel+").find("part ''"), std::string::npos);
  EXPECT_NE(err("circle_crossing+square_crossing").find("at most one"), std::string::npos);
  EXPECT_NE(err("a.yaml+hotel").find("scene file"), std::string::npos);
  EXPECT_NE(error_of([] { resolve_scenario("hotel+eth", 5); }).find("no circle or square crossing"),
            std::string::npos);
  EXPECT_GE(scenario_num_humans(resolve_scenario("circle_crossing+eth", 11)), 11);
  EXPECT_EQ(scenario_generated_humans(resolve_scenario("circle_crossing+eth", 11)), 11);
}

// Weights that are each finite but sum beyond the largest double gave the last part every
// episode (hotel*1e308+circle_crossing*1e308+passing_prox: passing_prox in 100 of 100).
TEST(ScenarioMixture, WeightsWhoseSumOverflowsAreRefused) {
  auto err = [](const std::string& name) { return error_of([&] { resolve_scenario(name); }); };
  EXPECT_NE(err("hotel*1e308+circle_crossing*1e308+passing_prox").find("weights add up"),
            std::string::npos);
  EXPECT_NE(err("circle_crossing*1e308+hotel*1e308").find("weights add up"), std::string::npos);
  const ScenarioSpec big = resolve_scenario("circle_crossing*1e308+passing_prox");
  int circles = 0;
  for (uint64_t seed = 0; seed < 50; ++seed) circles += make_scene(big, seed).num_humans() == 7;
  EXPECT_EQ(circles, 50);
}

// Who the people are, for the oracles: a mixture's least replayed part, named.
TEST(ScenarioMixture, ThePeopleOfAMixtureAreItsLeastReplayedParts) {
  std::string part;
  EXPECT_EQ(scenario_people(resolve_scenario("hotel+eth"), &part), ScenePeople::kReplayed);
  EXPECT_EQ(scenario_people(resolve_scenario("hotel+eth_reactive"), &part), ScenePeople::kReactive);
  EXPECT_EQ(part, "eth_reactive");
  EXPECT_EQ(scenario_people(resolve_scenario("hotel+circle_crossing+eth_reactive"), &part),
            ScenePeople::kSimulated);
  EXPECT_EQ(part, "circle_crossing");
}

TEST(ScenarioMixture, ConfigReadsBackAsWritten) {
  const ExperimentConfig c = parse_experiment_config(
      "scenario: {name: 'circle_crossing*4+hotel+univ', humans: 5, goals: antipodal}\n"
      "observation: {max_humans: 7}\n",
      "mix.yaml");
  const auto* circle = find_kind<CircleCrossing>(c.env.scenario);
  ASSERT_NE(circle, nullptr);
  EXPECT_EQ(circle->num_humans, 5);
  EXPECT_EQ(circle->goals, CircleGoals::kAntipodal);
  EXPECT_EQ(c.env.observation.max_humans, 7);
  const std::string yaml = experiment_config_to_yaml(c);
  const ExperimentConfig back = parse_experiment_config(yaml, "back.yaml");
  EXPECT_EQ(experiment_config_to_yaml(back), yaml);
  EXPECT_EQ(experiment_config_fingerprint(back, {}), experiment_config_fingerprint(c, {}));

  const std::string no_circle = error_of(
      [] { parse_experiment_config("scenario: {name: 'hotel+eth', humans: 5}", "m.yaml"); });
  EXPECT_NE(no_circle.find("no circle or square crossing"), std::string::npos) << no_circle;
  const std::string bad =
      error_of([] { parse_experiment_config("scenario: {name: 'hotel+nowhere'}", "m.yaml"); });
  EXPECT_NE(bad.find("m.yaml:1"), std::string::npos) << bad;
  EXPECT_NE(bad.find("part 'nowhere'"), std::string::npos) << bad;
}

}  // namespace
}  // namespace sinav

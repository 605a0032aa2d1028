// The recorded scenes' episodes (include/sinav/env/scenario.h's RecordedScene, the rule of
// docs/recorded.md): replayed people on their tracks, reactive people who leave them only when
// someone comes close, one episode per seed, start and goal clear.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "error_of.h"
#include "fixtures.h"
#include "sinav/base/rng.h"
#include "sinav/env/env.h"
#include "sinav/env/scenario.h"
#include "sinav/io/eth_ucy.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/sim/events.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

const std::string kData = std::string(SINAV_SOURCE_DIR) + "/data/eth_ucy/";

// Every recorded person stays within 1 cm of its recorded track at every recorded frame.
TEST(RecordedScenes, ReplayedPeopleWalkTheirTracks) {
  const ScenarioSpec spec = named_scenario("zara1");
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const Scene scene = make_scene(spec, seed);
    World world = initial_world(scene);
    SimWorkspace ws;
    ws.per_thread.resize(1);
    double worst = 0.0;
    int checked = 0;
    while (world.time < scene.time_limit - 1e-9) {
      step_world(scene, world, RobotMotion{}, ws);
      for (int i = 1; i < scene.num_agents(); ++i) {
        if (!agent_present(scene, world.step, i)) continue;
        const Track& t = scene.tracks[i];
        worst = std::max(worst, norm(world.pos[i] - t.pos[world.step - t.first_step]));
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
    EXPECT_LT(worst, 0.01) << "seed " << seed;
  }
}

TEST(RecordedScenes, TracksHitTheRecordedFrames) {
  const Recording r = read_eth_ucy(kData + "crowds_zara01.txt");
  const RecordedPerson& p = r.people[3];
  for (size_t k = 0; k < p.points.size(); ++k) {
    const Vec2 q = recorded_position(r, p, r.first_time(p) + 0.4 * static_cast<double>(k));
    EXPECT_LT(norm(q - p.points[k]), 1e-9) << k;
  }
}

TEST(RecordedScenes, OneSeedOneEpisode) {
  const ScenarioSpec spec = named_scenario("univ");
  const Scene a = make_scene(spec, 42), b = make_scene(spec, 42), c = make_scene(spec, 43);
  EXPECT_TRUE(test::same_scene(a, b));
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].first_step, b.tracks[i].first_step);
    EXPECT_EQ(a.tracks[i].pos, b.tracks[i].pos);
  }
  EXPECT_FALSE(test::same_scene(a, c));
  // And the whole episode, step by step.
  auto run = [&](const Scene& s) {
    World w = initial_world(s);
    SimWorkspace ws;
    ws.per_thread.resize(1);
    for (int k = 0; k < 60; ++k) step_world(s, w, RobotMotion{}, ws);
    return hash_world(w);
  };
  EXPECT_EQ(run(a), run(b));
}

// univ accepts about 1 draw in 200: these seeds found no episode within 1,000 draws (the limit
// before 2026-12-17), which stopped a training run on a mixture with univ.
TEST(RecordedScenes, DenseSceneFindsAnEpisodeForEverySeed) {
  const ScenarioSpec spec = named_scenario("univ");
  for (uint64_t seed : {1000187u, 1000558u, 1001420u}) {
    const Scene s = make_scene(spec, seed);
    EXPECT_GT(s.num_humans(), 0) << seed;
  }
}

// The robot's start and goal are clear of everyone for the whole window.
TEST(RecordedScenes, StartAndGoalAreClear) {
  for (const char* name : {"eth", "hotel", "univ", "zara1", "zara2"}) {
    const ScenarioSpec spec = named_scenario(name);
    for (uint64_t seed = 0; seed < 10; ++seed) {
      const Scene s = make_scene(spec, seed);
      for (int i = 1; i < s.num_agents(); ++i) {
        for (const Vec2& q : s.tracks[i].pos) {
          ASSERT_GE(norm(q - s.agents[0].start), 1.0) << name << " seed " << seed;
          ASSERT_GE(norm(q - s.agents[0].goal), 1.0) << name << " seed " << seed;
        }
      }
    }
  }
}

// replay_reactive people follow their tracks while nobody is near, and give way to a robot that
// stands in their path.
TEST(RecordedScenes, ReactivePeopleLeaveTheirTracksOnlyForOthers) {
  // One recorded person walking along x; in one scene the robot is far away, in the other it
  // stands on the track.
  Recording rec;
  rec.name = "line";
  RecordedPerson p;
  p.id = 1;
  for (int k = 0; k <= 20; ++k) p.points.push_back({-4.0 + 0.4 * k, 0.0});  // 1 m/s
  rec.people.push_back(p);
  auto scene_with_robot_at = [&](Vec2 robot) {
    Scene s;
    AgentParams r;
    r.start = r.goal = robot;
    s.agents.push_back(r);
    s.tracks.emplace_back();
    Track t;
    for (int k = 0; k <= 40; ++k) t.pos.push_back(recorded_position(rec, rec.people[0], 0.2 * k));
    AgentParams h;
    h.start = t.pos.front();
    h.goal = t.pos.back();
    h.v_pref = 1.25;
    h.r_prox = 0.3;
    h.cooperation = 0.5;
    h.policy = HumanPolicy::kReplayReactive;
    s.agents.push_back(h);
    s.tracks.push_back(t);
    s.time_limit = 8.0;
    return s;
  };
  auto max_deviation = [](const Scene& s) {
    World w = initial_world(s);
    SimWorkspace ws;
    ws.per_thread.resize(1);
    double worst = 0.0;
    for (int k = 0; k < 40; ++k) {
      step_world(s, w, RobotMotion{}, ws);
      worst = std::max(worst, norm(w.pos[1] - s.tracks[1].pos[w.step]));
    }
    return worst;
  };
  EXPECT_LT(max_deviation(scene_with_robot_at({0.0, 20.0})), 1e-9);
  EXPECT_GT(max_deviation(scene_with_robot_at({0.0, 0.0})), 0.3);
  // replay_unaware: it follows its track by ORCA but never sees the robot, so it walks on.
  Scene unaware = scene_with_robot_at({0.0, 0.0});
  unaware.agents[1].policy = HumanPolicy::kReplayUnaware;
  EXPECT_LT(max_deviation(unaware), 1e-9);
}

// scenario.humans_distribution.unaware_share acts on the _reactive scenes' people (it was
// accepted and ignored); drawn only when set, so that every other episode stays as it was.
TEST(RecordedScenes, UnawareShareMakesReactivePeopleUnaware) {
  ScenarioSpec spec = named_scenario("hotel_reactive");
  const Scene before = make_scene(spec, 7);
  auto count = [&](double share, HumanPolicy policy) {
    spec.humans.unaware_share = share;
    int n = 0, all = 0;
    for (uint64_t seed = 0; seed < 20; ++seed) {
      for (const AgentParams& a : make_scene(spec, seed).agents) {
        n += a.policy == policy ? 1 : 0;
        ++all;
      }
    }
    return std::pair{n, all - 20};
  };
  EXPECT_EQ(count(0.0, HumanPolicy::kReplayUnaware).first, 0);
  const auto [everyone, people] = count(1.0, HumanPolicy::kReplayUnaware);
  EXPECT_EQ(everyone, people);
  const auto [half, of] = count(0.5, HumanPolicy::kReplayUnaware);
  EXPECT_GT(half, of / 3);
  EXPECT_LT(half, 2 * of / 3);
  spec.humans.unaware_share = 0.0;
  EXPECT_TRUE(test::same_scene(before, make_scene(spec, 7)));
}

// A recording with no episode says why the draws failed (a person standing far away moved the
// path off the crowd: "no episode found", naming no cause).
TEST(RecordedScenes, NoEpisodeSaysWhyTheDrawsFailed) {
  std::string text;
  for (int k = 0; k < 30; ++k) {
    text += std::to_string(10 * k) + "\t1\t" + std::to_string(0.4 * k) + "\t0\n";
    text += std::to_string(10 * k) + "\t2\t" + std::to_string(0.4 * k) + "\t3\n";
    text += std::to_string(10 * k) + "\t3\t90000\t90000\n";
  }
  RecordedScene rs;
  rs.recordings.push_back(std::make_shared<const Recording>(parse_eth_ucy(text, "far.txt")));
  ScenarioSpec spec;
  spec.name = "far";
  spec.kind = rs;
  try {
    make_scene(spec, 0);
    FAIL() << "an episode was found";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fewer people crossed the path"), std::string::npos)
        << e.what();
  }
}

// A recorded person who walks into a standing robot is a collision, as in the simulated scenes;
// people who are not in the scene yet are neither seen nor hit.
TEST(RecordedScenes, CollisionsCountAsInTheSimulator) {
  Scene s;
  AgentParams r;
  r.start = r.goal = {0.0, 0.0};
  s.agents.push_back(r);
  s.tracks.emplace_back();
  AgentParams h;
  h.policy = HumanPolicy::kReplay;
  h.r_prox = 0.5;
  Track walker, late;
  for (int k = 0; k <= 10; ++k) walker.pos.push_back({-2.0 + 0.2 * k, 0.0});
  late.first_step = 5;
  late.pos = {{0.1, 0.1}, {0.1, 0.1}};  // on the robot, but only from step 5
  h.start = walker.pos.front();
  s.agents.push_back(h);
  h.start = late.pos.front();
  s.agents.push_back(h);
  s.tracks = {Track{}, walker, late};
  World w = initial_world(s);
  SimWorkspace ws;
  ws.per_thread.resize(1);
  StepEvents ev;
  compute_events(s, w, &ev);
  EXPECT_TRUE(ev.robot_collisions.empty()) << "the late person is not there yet";
  int first_collision = -1, first_violation = -1;
  for (int k = 1; k <= 10 && first_collision < 0; ++k) {
    step_world(s, w, RobotMotion{}, ws);
    compute_events(s, w, &ev);
    const bool walker_hit = std::find(ev.robot_collisions.begin(), ev.robot_collisions.end(), 1) !=
                            ev.robot_collisions.end();
    const bool walker_inside = std::find(ev.robot_violations.begin(), ev.robot_violations.end(),
                                         1) != ev.robot_violations.end();
    if (walker_inside && first_violation < 0) first_violation = k;
    if (walker_hit) first_collision = k;
    if (k < 5) {
      EXPECT_EQ(std::count(ev.robot_collisions.begin(), ev.robot_collisions.end(), 2), 0);
    }
  }
  // Surfaces touch at centre distance 0.6 m: x = -0.6 at step 7; inside 0.5 m of space from
  // centre distance 1.1 m: x = -1.0 at step 5.
  EXPECT_EQ(first_collision, 7);
  EXPECT_EQ(first_violation, 5);
}

TEST(RecordedScenes, ObservationSeesOnlyPeopleWhoAreThere) {
  EnvConfig cfg;
  cfg.scenario = named_scenario("univ");
  cfg.observation.max_humans = 200;
  Env env(cfg);
  std::vector<float> obs(env.obs_size()), mask(env.max_humans());
  env.reset(3, obs.data(), mask.data());
  for (int k = 0; k < 30 && !env.done(); ++k) {
    int present = 0;
    for (int i = 1; i < env.scene().num_agents(); ++i) {
      present += agent_present(env.scene(), env.world().step, i) ? 1 : 0;
    }
    int rows = 0;
    for (float m : mask) rows += m > 0.5f ? 1 : 0;
    ASSERT_EQ(rows, std::min(present, 200)) << "step " << k;
    const float still[2] = {0.0f, 0.0f};
    env.step(still, obs.data(), mask.data());
  }
}

}  // namespace
}  // namespace sinav

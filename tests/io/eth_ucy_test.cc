// The ETH/UCY reader and the recorded scenes (include/sinav/io/eth_ucy.h, docs/recorded.md): the
// counts of data/eth_ucy/README.md, errors that name the line, replayed people on their tracks,
// reactive people who leave them only when someone comes close, one episode per seed.
#include "sinav/io/eth_ucy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "error_of.h"
#include "fixtures.h"
#include "sinav/base/convex_hull.h"
#include "sinav/base/files.h"
#include "sinav/base/rng.h"
#include "sinav/env/env.h"
#include "sinav/io/config_yaml.h"
#include "sinav/sim/events.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

const std::string kData = std::string(SINAV_SOURCE_DIR) + "/data/eth_ucy/";

struct Counts {
  const char* file;
  size_t people;
  int64_t frames;
  int most;
};

class ReadmeCounts : public ::testing::TestWithParam<Counts> {};

TEST_P(ReadmeCounts, MatchTheReadme) {
  const Counts c = GetParam();
  const Recording r = read_eth_ucy(kData + c.file + ".txt");
  EXPECT_EQ(r.name, c.file);
  EXPECT_EQ(r.people.size(), c.people);
  EXPECT_EQ(r.annotated_frames, c.frames);
  EXPECT_EQ(r.max_people_in_frame, c.most);
}

INSTANTIATE_TEST_SUITE_P(
    AllEight, ReadmeCounts,
    ::testing::Values(Counts{"biwi_eth", 360, 876, 27}, Counts{"biwi_hotel", 389, 1168, 18},
                      Counts{"crowds_zara01", 148, 872, 20}, Counts{"crowds_zara02", 204, 1052, 20},
                      Counts{"crowds_zara03", 137, 754, 18}, Counts{"students001", 415, 444, 75},
                      Counts{"students003", 434, 541, 52}, Counts{"uni_examples", 118, 734, 9}));

// The time base makes people walk: the median speed between annotations of every file is a
// walking speed (biwi_eth read at 0.4 s per 10 frames gives 2.45 m/s; docs/recorded.md).
TEST(EthUcyReader, PeopleWalkAtWalkingSpeed) {
  for (const char* file : {"biwi_eth", "biwi_hotel", "crowds_zara01", "crowds_zara02",
                           "crowds_zara03", "students001", "students003", "uni_examples"}) {
    const Recording r = read_eth_ucy(kData + file + ".txt");
    const double step_s = static_cast<double>(r.frame_step) * r.seconds_per_frame;
    std::vector<double> speeds;
    for (const RecordedPerson& p : r.people) {
      for (size_t k = 1; k < p.points.size(); ++k) {
        speeds.push_back(norm(p.points[k] - p.points[k - 1]) / step_s);
      }
    }
    std::nth_element(speeds.begin(), speeds.begin() + speeds.size() / 2, speeds.end());
    const double median = speeds[speeds.size() / 2];
    EXPECT_GT(median, 0.4) << file;
    EXPECT_LT(median, 1.6) << file;
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_eth_ucy(text, "bad.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(EthUcyReader, ErrorsNameTheLine) {
  EXPECT_NE(error_of("0\t1\t1.0\t2.0\n10\t1\t1.5\n").find("bad.txt:2:"), std::string::npos);
  EXPECT_NE(error_of("0\t1\t1.0\tnan\n").find("bad.txt:1: pedestrian 1: x and y must be finite"),
            std::string::npos);
  EXPECT_NE(
      error_of("0\t1\t1\t2\n10\t2\t1\t2\n0\t3\t1\t2\n").find("bad.txt:3: frame 0 comes after"),
      std::string::npos);
  EXPECT_NE(
      error_of("0\t1\t1\t2\n10\t1\t1\t2\n40\t1\t1\t2\n").find("bad.txt:3: pedestrian 1 reappears"),
      std::string::npos);
  EXPECT_NE(error_of("0\t1\t1\t2\n0\t1\t1\t2\n").find("bad.txt:2: pedestrian 1 appears twice"),
            std::string::npos);
  EXPECT_NE(error_of("0.5\t1\t1\t2\n").find("bad.txt:1: the frame must be a whole number"),
            std::string::npos);
  EXPECT_NE(error_of("0\t1\t1\t2\t7\n").find("bad.txt:1: expected four numbers"),
            std::string::npos);
  EXPECT_EQ(error_of(""), "bad.txt: no pedestrians (the file is empty)");  // no line 0
  EXPECT_EQ(error_of("\n \n"), "bad.txt: no pedestrians (2 blank lines)");
  EXPECT_EQ(error_of("0\t1\t1\t2\n\n10\t1\t1.4\t2\n"), "");  // blank lines are skipped
}

// Numbers as the scene files read them (decimal, no hex, no words but nan/inf refused by name),
// coordinates within their ±100 km, naming the person and the line.
TEST(EthUcyReader, NumbersAndCoordinatesFollowTheSceneFiles) {
  EXPECT_EQ(error_of("0\t1\t1.5e0\t-.5\n+10\t1\t1.\t2E-1\n"), "");
  for (const char* hex : {"0x10", "0x1p3", "1e", "e5", "--1", "1.2.3", "infinite", "1,5"}) {
    EXPECT_NE(
        error_of(std::string("0\t1\t") + hex + "\t2\n").find("bad.txt:1: expected four numbers"),
        std::string::npos)
        << hex;
  }
  EXPECT_NE(error_of("0\t1\t-INF\t2\n").find("pedestrian 1: x and y must be finite"),
            std::string::npos);
  EXPECT_NE(error_of("0\t1\t1\t2\n0\t7\t3\t1e300\n")
                .find("bad.txt:2: pedestrian 7 at (3, 1e+300): coordinates must lie within "
                      "±100000 m"),
            std::string::npos);
  EXPECT_NE(error_of("0\t1\t1000000000001\t2\n").find("bad.txt:1: pedestrian 1 at"),
            std::string::npos);
  EXPECT_NE(error_of("0\t1\t" + std::string(400, '7') + "\t2\n").find("bad.txt:1: pedestrian 1"),
            std::string::npos);
  EXPECT_EQ(error_of("0\t1\t-100000\t100000\n"), "");
}

// A bad line is quoted cut to an excerpt, its control and other bytes escaped (a 20 MB line gave
// a 20 MB message).
TEST(EthUcyReader, ABadLineIsQuotedShortAndEscaped) {
  const std::string huge = "0\t1\t" + std::string(20'000'000, 'x') + "\n";
  const std::string e = error_of(huge);
  EXPECT_LT(e.size(), 200u);
  EXPECT_NE(e.find("'0\\t1\\txxxx"), std::string::npos) << e;
  EXPECT_NE(e.find("... (20000004 bytes)"), std::string::npos) << e;
  const std::string binary = error_of(std::string("0\t1\t\x01\x1b[31m\xff\0z\n", 13));
  EXPECT_NE(binary.find("\\x01\\x1b[31m\\xff\\x00z"), std::string::npos) << binary;
  for (const char c : binary) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << static_cast<int>(c);
}

// A frame holds at most as many people as a scene may (it blamed observation.max_humans).
TEST(EthUcyReader, AFrameHoldsAtMostASceneOfPeople) {
  std::string text;
  for (int i = 0; i <= kMaxHumans; ++i)
    text += "0\t" + std::to_string(i) + "\t" + std::to_string(i) + "\t0\n";
  EXPECT_NE(error_of(text).find("bad.txt:4097: frame 0 holds more than 4096 people"),
            std::string::npos);
  text.resize(text.rfind("0\t4096"));
  EXPECT_EQ(error_of(text), "");
}

// A file's errors are std::runtime_error naming it (its contents: exit 1, not a usage error), and
// nothing unbounded is read.
TEST(EthUcyReader, AFileIsReadBoundedAndItsErrorsAreRuntimeErrors) {
  const std::string dir = ::testing::TempDir() + "/eth_ucy_reader";
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/nan.txt", "0\t1\tnan\t0\n");
  EXPECT_EQ(test::error_of<std::runtime_error>([&] { read_eth_ucy(dir + "/nan.txt"); }),
            dir + "/nan.txt:1: pedestrian 1: x and y must be finite numbers");
  EXPECT_NE(
      test::error_of<std::runtime_error>([&] { read_eth_ucy("/dev/zero"); }).find("/dev/zero: larger than"),
      std::string::npos);
  EXPECT_NE(test::error_of<std::runtime_error>([&] { read_eth_ucy(dir + "/missing.txt"); }).find("missing.txt"),
            std::string::npos);
}

TEST(EthUcyReader, LinearBetweenFrames) {
  const Recording r = parse_eth_ucy("0\t1\t0\t0\n10\t1\t0.4\t-0.8\n", "two.txt");
  ASSERT_EQ(r.people.size(), 1u);
  const RecordedPerson& p = r.people[0];
  EXPECT_DOUBLE_EQ(r.last_time(p), 0.4);
  const Vec2 half = recorded_position(r, p, 0.2);
  EXPECT_NEAR(half.x, 0.2, 1e-12);
  EXPECT_NEAR(half.y, -0.4, 1e-12);
}

// A 10 m x 10 m view (its corners annotated once): who walks in from beyond it and on beyond it.
TEST(RecordedScenes, PeopleWalkInFromBeyondTheViewAndOnBeyondIt) {
  std::string text = "0\t1\t0\t0\n0\t2\t10\t0\n0\t3\t10\t10\n0\t4\t0\t10\n";
  auto add = [&](int id, int first, int n, Vec2 from, Vec2 step) {
    for (int k = 0; k < n; ++k) {
      text += std::to_string(first + 10 * k) + "\t" + std::to_string(id) + "\t" +
              std::to_string(from.x + step.x * k) + "\t" + std::to_string(from.y + step.y * k) +
              "\n";
    }
  };
  add(5, 100, 25, {0.3, 5}, {0.4, 0});    // from the left edge to the right one, 1 m/s
  add(6, 100, 5, {5, 5}, {0.4, 0});       // appears in the middle (a door) and vanishes there
  add(7, 100, 10, {0.2, 2}, {0, 0});      // stands at the edge
  add(8, 100, 10, {0.5, 2.5}, {0, 0.4});  // walks along the edge
  add(9, 50, 5, {5, 9.7}, {0, -0.4});     // walks in from the top, beyond the view at frame 0
  // The file's lines by frame.
  std::vector<std::string> lines;
  for (size_t a = 0, b; (b = text.find('\n', a)) != std::string::npos; a = b + 1) {
    lines.push_back(text.substr(a, b - a));
  }
  std::stable_sort(lines.begin(), lines.end(), [](const std::string& x, const std::string& y) {
    return std::stoi(x) < std::stoi(y);
  });
  std::string sorted;
  for (const std::string& l : lines) sorted += l + "\n";
  const Recording raw = parse_eth_ucy(sorted, "view.txt");
  ASSERT_EQ(raw.area.size(), 4u);
  const Recording rec = with_walks_beyond_view(raw, 2.0, 1.0);
  ASSERT_EQ(rec.people.size(), raw.people.size());
  auto person = [&](const Recording& r, int64_t id) {
    for (const RecordedPerson& p : r.people) {
      if (p.id == id) return p;
    }
    throw std::runtime_error("no person " + std::to_string(id));
  };
  const RecordedPerson walker = person(rec, 5);
  EXPECT_EQ(walker.walk_in, 5);  // 2 s of 0.4 s annotations
  EXPECT_EQ(walker.walk_out, 5);
  EXPECT_EQ(walker.first_frame, 100 - 50);
  ASSERT_EQ(walker.points.size(), 35u);
  EXPECT_NEAR(walker.points[0].x, 0.3 - 5 * 0.4, 1e-9);  // 1.7 m beyond the edge
  EXPECT_NEAR(walker.points.back().x, 0.3 + 29 * 0.4, 1e-9);
  for (int k = 0; k < 25; ++k) EXPECT_EQ(walker.points[5 + k], person(raw, 5).points[k]);
  for (int64_t id : {6, 7, 8}) {
    const RecordedPerson p = person(rec, id);
    EXPECT_EQ(p.walk_in + p.walk_out, 0) << id;
    EXPECT_EQ(p.points, person(raw, id).points) << id;
  }
  EXPECT_EQ(person(rec, 9).walk_in, 5);
  // Frame 0 had the four corners; now also person 9, walking in.
  EXPECT_EQ(raw.max_people_in_frame, 4);
  EXPECT_EQ(rec.max_people_in_frame, 5);
  EXPECT_EQ(rec.people[4].id, 9);  // still by first frame (now 0, the walker's 50), then id
  EXPECT_EQ(rec.people[5].id, 5);

  // hotel: every annotation kept at its frame, and many people walk in from beyond the view.
  const Recording hotel_raw = read_eth_ucy(kData + "biwi_hotel.txt");
  const Recording hotel = with_walks_beyond_view(hotel_raw, 2.0, 1.0);
  int walk_ins = 0;
  for (const RecordedPerson& p : hotel.people) {
    const RecordedPerson q = person(hotel_raw, p.id);
    ASSERT_EQ(p.points.size(), q.points.size() + p.walk_in + p.walk_out) << p.id;
    EXPECT_EQ(p.first_frame + 10 * p.walk_in, q.first_frame) << p.id;
    for (size_t k = 0; k < q.points.size(); ++k) EXPECT_EQ(p.points[p.walk_in + k], q.points[k]);
    if (p.walk_in > 0) {
      EXPECT_LT(depth_in_hull(hotel.area, p.points.front()), 0.0) << p.id;
    }
    if (p.walk_out > 0) {
      EXPECT_LT(depth_in_hull(hotel.area, p.points.back()), 0.0) << p.id;
    }
    walk_ins += p.walk_in > 0;
  }
  EXPECT_GT(walk_ins, 50);
}

// scenario.walks_beyond_view sets the walks' length of a scene and of every recorded part of a
// mixture; 0 replays the file as it is; the key belongs to the recorded scenes only.
TEST(RecordedScenes, WalksBeyondTheViewAreAKey) {
  auto config = [](const std::string& scene, const std::string& seconds) {
    return parse_experiment_config(
               "", "test", {"scenario.name=" + scene, "scenario.walks_beyond_view=" + seconds})
        .env.scenario;
  };
  const Recording raw = read_eth_ucy(kData + "biwi_hotel.txt");
  const ScenarioSpec bare = config("hotel", "0");
  const auto& bare_scene = std::get<RecordedScene>(bare.kind);
  ASSERT_EQ(bare_scene.recordings.size(), 1u);
  const Recording& replayed = *bare_scene.recordings[0];
  ASSERT_EQ(replayed.people.size(), raw.people.size());
  for (size_t i = 0; i < raw.people.size(); ++i) {
    EXPECT_EQ(replayed.people[i].walk_in + replayed.people[i].walk_out, 0) << i;
    EXPECT_EQ(replayed.people[i].points, raw.people[i].points) << i;
  }
  EXPECT_EQ(scenario_num_humans(bare), raw.max_people_in_frame);
  // The default is the struct's (3 s), and 2 s is the same as with_walks_beyond_view's.
  const ScenarioSpec plain = recorded_scenario("hotel");
  EXPECT_EQ(std::get<RecordedScene>(plain.kind).walks_beyond_view, 3.0);
  EXPECT_GT(scenario_num_humans(plain), raw.max_people_in_frame);
  const Recording two = with_walks_beyond_view(raw, 2.0, 1.0);
  const ScenarioSpec two_spec = config("hotel", "2");
  const Recording& two_read = *std::get<RecordedScene>(two_spec.kind).recordings[0];
  ASSERT_EQ(two_read.people.size(), two.people.size());
  for (size_t i = 0; i < two.people.size(); ++i) {
    EXPECT_EQ(two_read.people[i].walk_in, two.people[i].walk_in) << i;
    EXPECT_EQ(two_read.people[i].points, two.people[i].points) << i;
  }
  // A mixture: every recorded part.
  const ScenarioSpec mixed = config("circle_crossing+hotel+univ_reactive", "0");
  int recorded_parts = 0;
  for (const ScenarioSpec& part : std::get<ScenarioMixture>(mixed.kind).parts) {
    const auto* rs = std::get_if<RecordedScene>(&part.kind);
    if (rs == nullptr) continue;
    ++recorded_parts;
    EXPECT_EQ(rs->walks_beyond_view, 0.0) << part.name;
    for (const auto& rec : rs->recordings) {
      for (const RecordedPerson& p : rec->people) EXPECT_EQ(p.walk_in + p.walk_out, 0) << part.name;
    }
  }
  EXPECT_EQ(recorded_parts, 2);
  const std::string circle = test::error_of([&] { config("circle_crossing", "0"); });
  EXPECT_NE(circle.find("applies only to the recorded scenes"), std::string::npos) << circle;
  const std::string negative = test::error_of([&] { config("hotel", "-1"); });
  EXPECT_NE(negative.find("walks_beyond_view"), std::string::npos) << negative;
}

TEST(RecordedScenes, NamesResolveAndAreListed) {
  for (const std::string& name : recorded_scene_names()) {
    const ScenarioSpec s = recorded_scenario(name);
    ASSERT_TRUE(std::holds_alternative<RecordedScene>(s.kind)) << name;
    EXPECT_GT(scenario_num_humans(s), 0) << name;
  }
  EXPECT_EQ(recorded_scene_files("univ").size(), 2u);
  EXPECT_EQ(std::get<RecordedScene>(recorded_scenario("zara1_reactive").kind).people,
            HumanPolicy::kReplayReactive);
  EXPECT_THROW(recorded_scenario("zara3"), std::invalid_argument);
}

// Every recorded person stays within 1 cm of its recorded track at every recorded frame.
TEST(RecordedScenes, ReplayedPeopleWalkTheirTracks) {
  const ScenarioSpec spec = recorded_scenario("zara1");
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
  const ScenarioSpec spec = recorded_scenario("univ");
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
  const ScenarioSpec spec = recorded_scenario("univ");
  for (uint64_t seed : {1000187u, 1000558u, 1001420u}) {
    const Scene s = make_scene(spec, seed);
    EXPECT_GT(s.num_humans(), 0) << seed;
  }
}

// The robot's start and goal are clear of everyone for the whole window.
TEST(RecordedScenes, StartAndGoalAreClear) {
  for (const char* name : {"eth", "hotel", "univ", "zara1", "zara2"}) {
    const ScenarioSpec spec = recorded_scenario(name);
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
  ScenarioSpec spec = recorded_scenario("hotel_reactive");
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
  cfg.scenario = recorded_scenario("univ");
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

// The ETH/UCY reader and the recorded scenes' recordings (include/sinav/io/eth_ucy.h,
// docs/recorded.md): the counts of data/eth_ucy/README.md, errors that name the line, a bounded
// read, the walks beyond the view as a key.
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
#include "sinav/io/scenario_catalogue.h"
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
  const ScenarioSpec plain = named_scenario("hotel");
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

}  // namespace
}  // namespace sinav

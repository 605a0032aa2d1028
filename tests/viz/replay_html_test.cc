#include "sinav/viz/replay_html.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "sinav/io/scenario_catalogue.h"
#include "viz/scene_draw.h"
#include "viz/viz_fixtures.h"

namespace sinav {
namespace {

namespace fs = std::filesystem;

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// Writes the page the Chromium test (tests/viz/html_chromium_test.sh) loads: that script runs
// this test with SINAV_REPLAY_HTML_OUT set.
TEST(ReplayHtml, WritesSelfContainedPage) {
  const EpisodeRecord passing = test::record_episode("passing_prox", BaselinePolicy::kOrca, 1, 0.0);
  const EpisodeRecord circle = test::record_episode("circle_crossing_he", BaselinePolicy::kOrca, 2);
  const char* env = std::getenv("SINAV_REPLAY_HTML_OUT");
  const fs::path path = env != nullptr && *env != '\0'
                            ? fs::path(env)
                            : fs::temp_directory_path() / "sinav_viz_test" / "replay.html";
  fs::create_directories(path.parent_path());
  write_replay_html({passing, circle}, {"orca robot, c = 0 humans", "orca robot, circle HE"},
                    path.string());
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string page = ss.str();
  ASSERT_GT(page.size(), 10000u);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* id : {"id=\"play\"", "id=\"pause\"", "id=\"scrub\"", "id=\"speed\"",
                         "id=\"episode\"", "id=\"readout\"", "<canvas", "window.sinavReplay"}) {
    EXPECT_NE(page.find(id), std::string::npos) << id;
  }
  // Self-contained: no external resources.
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  // Exactly the two scripts (data + code): the embedded JSON cannot close its tag early.
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_NE(page.find("\"viol\""), std::string::npos);
}

// The page paints what the C++ side computed: the same violation count, contact points and
// robot frames as the figures, for every step of a real episode with violations.
TEST(ReplayHtml, DataIsWhatTheFiguresDraw) {
  const EpisodeRecord rec = test::record_episode("passing_prox", BaselinePolicy::kOrca, 1, 0.0);
  ASSERT_GT(viz::count_violations(rec), 0);
  const std::string page = replay_html({rec}, {});
  const std::string open = "<script type=\"application/json\" id=\"sinav-data\">";
  const size_t begin = page.find(open) + open.size();
  const size_t end = page.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  const nlohmann::json data = nlohmann::json::parse(page.substr(begin, end - begin));
  const nlohmann::json& e = data["episodes"][0];
  const int n = static_cast<int>(rec.steps.size());
  ASSERT_EQ(static_cast<int>(e["t"].size()), n);
  EXPECT_EQ(e["violations_so_far"][n - 1].get<int>(), viz::count_violations(rec));
  for (int k = 0; k < n; ++k) {
    const RecordedStep& s = rec.steps[k];
    ASSERT_EQ(e["robot_step"][k].get<int>(), viz::robot_last_step(rec, k));
    const size_t expected = s.robot_active ? s.robot_violations.size() : 0;
    ASSERT_EQ(e["sparks"][k].size(), expected) << "step " << k;
    for (size_t j = 0; j < expected; ++j) {
      const Vec2 c = viz::contact_point(rec, s.world, s.robot_violations[j]);
      EXPECT_NEAR(e["sparks"][k][j][0].get<double>(), c.x, 5e-4);
      EXPECT_NEAR(e["sparks"][k][j][1].get<double>(), c.y, 5e-4);
    }
  }
  EXPECT_EQ(e["discs"].get<std::vector<int>>(), viz::disc_steps(rec, 1.0, n - 1));
  EXPECT_EQ(data["style"]["scale_bars"].size(), std::size(viz::kScaleBarLengths));
  // The style numbers too: the page paints with the figures' own table, every entry of it.
  const nlohmann::json& scene = data["style"]["scene"];
  size_t entries = 0;
#define SINAV_STYLE(name, value, what)                                     \
  EXPECT_DOUBLE_EQ(scene.at(#name).get<double>(), viz::kSceneStyle.name); \
  ++entries;
  SINAV_SCENE_STYLE(SINAV_STYLE)
#undef SINAV_STYLE
  EXPECT_EQ(scene.size(), entries);
  // ... and reads them: no style number of its own is left in the script.
  for (const char* old : {"0.06 + 0.3", "0.9 * r", "[4, 3]", "0.25 * canvas"}) {
    EXPECT_EQ(page.find(old), std::string::npos) << old;
  }
  // The script is the asset, whole: it reads the data, it does not compute it.
  EXPECT_NE(page.find("e.sparks[s]"), std::string::npos);
  EXPECT_EQ(page.find("PALETTE"), std::string::npos);
}

// A recorded person is drawn only while it is in the scene: its span is the record steps in
// which it is present, and it has no start and goal markers.
TEST(ReplayHtml, RecordedPeopleCarryTheirSpan) {
  EpisodeRecord rec;
  rec.scene = make_scene(named_scenario("zara1"), 3);
  rec.policy = "straight";
  SimWorkspace ws;
  rec.end = run_baseline_episode(rec.scene, BaselinePolicy::kStraight, ws,
                                 [&rec](const World& w, const StepEvents*) {
                                   RecordedStep s;
                                   s.world = w;
                                   rec.steps.push_back(std::move(s));
                                 })
                .end;
  const std::string page = replay_html({rec}, {});
  const std::string open = "<script type=\"application/json\" id=\"sinav-data\">";
  const size_t begin = page.find(open) + open.size();
  const nlohmann::json data =
      nlohmann::json::parse(page.substr(begin, page.find("</script>", begin) - begin));
  const nlohmann::json& agents = data["episodes"][0]["agents"];
  ASSERT_EQ(static_cast<int>(agents.size()), rec.scene.num_agents());
  EXPECT_FALSE(agents[0].contains("span")) << "the robot is always there";
  int late = 0;
  for (int a = 1; a < rec.scene.num_agents(); ++a) {
    ASSERT_TRUE(agents[a].contains("span"));
    const int first = agents[a]["span"][0], last = agents[a]["span"][1];
    for (int k = 0; k < static_cast<int>(rec.steps.size()); ++k) {
      EXPECT_EQ(k >= first && k <= last, agent_present(rec.scene, rec.steps[k].world.step, a));
    }
    late += first > 0 ? 1 : 0;
  }
  EXPECT_GT(late, 0) << "someone enters the scene during the episode";
}

TEST(ReplayHtml, TitlesCannotBreakThePage) {
  EpisodeRecord rec = test::record_episode("passing_prox", BaselinePolicy::kStraight, 0, -1.0, 0);
  const std::string page = replay_html({rec}, {"</script><script>alert(1)</script>"});
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_EQ(page.find("alert(1)</script>"), std::string::npos);
}

TEST(ReplayHtml, BadInput) {
  EpisodeRecord rec = test::record_episode("passing_prox", BaselinePolicy::kStraight, 0, -1.0, 0);
  EXPECT_THROW(replay_html({}, {}), std::invalid_argument);
  EXPECT_THROW(replay_html({rec}, {"a", "b"}), std::invalid_argument);
  EXPECT_THROW(replay_html({EpisodeRecord{}}, {}), std::invalid_argument);
  try {
    write_replay_html(rec, "/nonexistent_sinav_dir/replay.html");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_sinav_dir/replay.html"), std::string::npos);
  }
}

}  // namespace
}  // namespace sinav

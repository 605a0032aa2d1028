// Recorded people between their annotations and beyond the camera's view
// (include/sinav/env/recording.h, docs/recorded.md).
#include "sinav/env/recording.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sinav/base/convex_hull.h"
#include "sinav/io/eth_ucy.h"

namespace sinav {
namespace {

const std::string kData = std::string(SINAV_SOURCE_DIR) + "/data/eth_ucy/";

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

}  // namespace
}  // namespace sinav

// Recorded people between their annotations and beyond the camera's view (docs/recorded.md).
#include "sinav/env/recording.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "sinav/base/convex_hull.h"

namespace sinav {
namespace {

constexpr double kMinWalkingSpeed = 0.2;  // m/s; slower people are not extended
constexpr int kVelocityIntervals = 3;     // annotation intervals the edge velocity is averaged over

// The walk that continues `path`'s end beyond the area: n points, one annotation interval
// apart, at the mean velocity of its last kVelocityIntervals intervals; empty if the person
// stands, its end is not at the edge or the walk stays inside.
std::vector<Vec2> walk_beyond(const std::vector<Vec2>& path, const std::vector<Vec2>& area, int n,
                              double interval, double edge_band) {
  const int m = std::min<int>(kVelocityIntervals, static_cast<int>(path.size()) - 1);
  if (m < 1) return {};
  const Vec2 end = path.back();
  const Vec2 step = (end - path[path.size() - 1 - m]) / m;  // per annotation interval
  if (norm(step) < kMinWalkingSpeed * interval) return {};
  std::vector<Vec2> walk;
  for (int j = 1; j <= n; ++j) walk.push_back(end + step * j);
  if (depth_in_hull(area, end) >= edge_band || depth_in_hull(area, walk.back()) >= 0.0) return {};
  return walk;
}

}  // namespace

Recording with_walks_beyond_view(const Recording& rec, double seconds, double edge_band) {
  Recording out = rec;
  const double interval = static_cast<double>(rec.frame_step) * rec.seconds_per_frame;
  const int n = static_cast<int>(std::lround(seconds / interval));
  if (n < 1 || rec.area.size() < 3) return out;
  std::map<int64_t, int> people_in_frame;
  for (RecordedPerson& p : out.people) {
    const std::vector<Vec2> reversed(p.points.rbegin(), p.points.rend());
    const std::vector<Vec2> in = walk_beyond(reversed, rec.area, n, interval, edge_band);
    const std::vector<Vec2> on = walk_beyond(p.points, rec.area, n, interval, edge_band);
    p.points.insert(p.points.begin(), in.rbegin(), in.rend());
    p.points.insert(p.points.end(), on.begin(), on.end());
    p.walk_in = static_cast<int>(in.size());
    p.walk_out = static_cast<int>(on.size());
    p.first_frame -= rec.frame_step * p.walk_in;
    for (size_t k = 0; k < p.points.size(); ++k) {
      ++people_in_frame[p.first_frame + rec.frame_step * static_cast<int64_t>(k)];
    }
  }
  out.max_people_in_frame = 0;
  for (const auto& [frame, count] : people_in_frame) {
    out.max_people_in_frame = std::max(out.max_people_in_frame, count);
  }
  sort_people(&out.people);  // the walks in moved first frames
  return out;
}

void sort_people(std::vector<RecordedPerson>* people) {
  std::stable_sort(
      people->begin(), people->end(), [](const RecordedPerson& a, const RecordedPerson& b) {
        return a.first_frame != b.first_frame ? a.first_frame < b.first_frame : a.id < b.id;
      });
}

Vec2 recorded_position(const Recording& r, const RecordedPerson& p, double t) {
  const int64_t n = static_cast<int64_t>(p.points.size());
  if (n == 1) return p.points[0];
  const double s =
      (t - r.first_time(p)) / (static_cast<double>(r.frame_step) * r.seconds_per_frame);
  const int64_t i = std::clamp<int64_t>(static_cast<int64_t>(std::floor(s)), 0, n - 2);
  const double u = std::clamp(s - static_cast<double>(i), 0.0, 1.0);
  return p.points[i] + (p.points[i + 1] - p.points[i]) * u;
}

}  // namespace sinav

// Episodes drawn from recorded pedestrians (ETH/UCY): the rule of docs/recorded.md.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sinav/base/rng.h"
#include "sinav/env/recording.h"
#include "sinav/env/scenario.h"

namespace sinav {
namespace {

// univ (up to 75 people at once) accepts about 1 draw in 200: 1,000 draws failed for 1 episode
// seed in 1,000 and stopped a training run; 100,000 draws fail with probability ~e^-500. An
// episode found within the first 1,000 draws is the same as before.
constexpr int kMaxDraws = 100000;
constexpr double kEps = 1e-9;
constexpr int kMinCrossings = 2;  // recorded people who cross the robot's straight path

// The steps [first, last] of the episode's window [t0, t0 + steps dt] in which p is recorded;
// false if none.
bool steps_in_window(const Recording& rec, const RecordedPerson& p, double t0, double dt,
                     int64_t steps, int64_t* first, int64_t* last) {
  *first =
      std::max<int64_t>(0, static_cast<int64_t>(std::ceil((rec.first_time(p) - t0) / dt - kEps)));
  *last = std::min<int64_t>(steps,
                            static_cast<int64_t>(std::floor((rec.last_time(p) - t0) / dt + kEps)));
  return *first <= *last;
}

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Whether segments ab and cd cross.
bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// The people of the episode's window [t0, t0 + steps dt], each as the polyline its positions at
// the window's steps lie on (linear between annotations, recorded_position): its positions at its
// first and last step in the window and its annotations between them. Cheap enough to build for
// every draw (univ rejects most); the per-step tracks are made only for the accepted one.
struct WindowCrowd {
  std::vector<size_t> people;  // index into Recording::people
  std::vector<int64_t> first_steps, last_steps;
  std::vector<std::vector<Vec2>> paths;  // per person; the storage is reused between draws
};

void crowd_in_window(const Recording& rec, double t0, double dt, int64_t steps, WindowCrowd* w) {
  w->people.clear();
  w->first_steps.clear();
  w->last_steps.clear();
  const double frame_seconds = static_cast<double>(rec.frame_step) * rec.seconds_per_frame;
  size_t n = 0;
  for (size_t i = 0; i < rec.people.size(); ++i) {
    const RecordedPerson& p = rec.people[i];
    int64_t first = 0, last = 0;
    if (!steps_in_window(rec, p, t0, dt, steps, &first, &last)) continue;
    if (w->paths.size() <= n) w->paths.emplace_back();
    std::vector<Vec2>& path = w->paths[n++];
    path.clear();
    const double ta = t0 + static_cast<double>(first) * dt,
                 tb = t0 + static_cast<double>(last) * dt;
    path.push_back(recorded_position(rec, p, ta));
    const double k_lo = std::floor((ta - rec.first_time(p)) / frame_seconds) + 1;
    for (int64_t k = std::max<int64_t>(0, static_cast<int64_t>(k_lo));
         k < static_cast<int64_t>(p.points.size()) &&
         rec.first_time(p) + static_cast<double>(k) * frame_seconds < tb;
         ++k) {
      path.push_back(p.points[k]);
    }
    path.push_back(recorded_position(rec, p, tb));
    w->people.push_back(i);
    w->first_steps.push_back(first);
    w->last_steps.push_back(last);
  }
}

// The crowd's main walking axis in the window (the principal axis of its people's unit
// displacements) and its centre (the mean of the paths' points).
bool main_axis(const WindowCrowd& w, Vec2* axis, Vec2* centre) {
  double sxx = 0, sxy = 0, syy = 0, n = 0;
  Vec2 sum{};
  for (size_t j = 0; j < w.people.size(); ++j) {
    const std::vector<Vec2>& path = w.paths[j];
    for (const Vec2& q : path) sum += q;
    n += static_cast<double>(path.size());
    const Vec2 d = path.back() - path.front();
    const double len = norm(d);
    if (len < 0.5) continue;  // standing people have no direction
    const Vec2 u = d * (1.0 / len);
    sxx += u.x * u.x;
    sxy += u.x * u.y;
    syy += u.y * u.y;
  }
  if (n == 0 || sxx + syy == 0) return false;
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  *axis = {std::cos(angle), std::sin(angle)};
  *centre = sum * (1.0 / n);
  return true;
}

double distance_to_segment(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len_sq = abs_sq(ab);
  const double u = len_sq > 0.0 ? std::clamp(dot(q - a, ab) / len_sq, 0.0, 1.0) : 0.0;
  return norm(q - (a + ab * u));
}

// Each recording's time span [first annotation, last annotation], once for every draw.
std::vector<std::pair<double, double>> recording_spans(const RecordedScene& rs) {
  std::vector<std::pair<double, double>> spans;
  for (const auto& r : rs.recordings) {
    double begin = 1e300, end = -1e300;
    for (const RecordedPerson& p : r->people) {
      begin = std::min(begin, r->first_time(p));
      end = std::max(end, r->last_time(p));
    }
    spans.push_back({begin, end});
  }
  return spans;
}

// Why draws were rejected.
struct Rejections {
  int64_t nobody_walks = 0, not_clear = 0, few_crossings = 0;
};

// Nobody passes within `clearance` of the start or the goal in the whole window (a robot that
// stands there is never walked into), and some people cross the path.
bool path_is_usable(const WindowCrowd& crowd, const AgentParams& robot, double clearance,
                    Rejections* why) {
  bool clear = true;
  int crossings = 0;
  for (size_t j = 0; j < crowd.people.size() && clear; ++j) {
    const std::vector<Vec2>& path = crowd.paths[j];
    bool crossed = false;
    for (size_t k = 0; k + 1 < path.size() && clear; ++k) {
      clear = distance_to_segment(robot.start, path[k], path[k + 1]) >= clearance &&
              distance_to_segment(robot.goal, path[k], path[k + 1]) >= clearance;
      crossed = crossed || segments_cross(path[k], path[k + 1], robot.start, robot.goal);
    }
    crossings += crossed ? 1 : 0;
  }
  if (clear && crossings >= kMinCrossings) return true;
  ++(clear ? why->few_crossings : why->not_clear);
  return false;
}

// The episode of an accepted window: the robot, then every person of the window on its track at
// the window's steps, with the spec's humans' radius, cooperation and personal space.
Scene window_scene(const ScenarioSpec& spec, const RecordedScene& rs, const Recording& rec,
                   const WindowCrowd& crowd, const AgentParams& robot, double t0, int64_t steps,
                   Rng& rng) {
  const double dt = spec.sim.dt;
  Scene scene;
  scene.agents.push_back(robot);
  scene.tracks.emplace_back();  // the robot has none
  for (size_t j = 0; j < crowd.people.size(); ++j) {
    const RecordedPerson& p = rec.people[crowd.people[j]];
    Track track{crowd.first_steps[j], {}};
    for (int64_t k = crowd.first_steps[j]; k <= crowd.last_steps[j]; ++k) {
      track.pos.push_back(recorded_position(rec, p, t0 + static_cast<double>(k) * dt));
    }
    double top_speed = 0.0;
    for (size_t k = 1; k < track.pos.size(); ++k) {
      top_speed = std::max(top_speed, norm(track.pos[k] - track.pos[k - 1]) / dt);
    }
    AgentParams h;
    h.start = track.pos.front();
    h.goal = track.pos.back();
    h.radius = spec.humans.radius;
    // Fast enough to catch up with its track after giving way (replay_reactive).
    h.v_pref = std::max(1.25 * top_speed, 0.5);
    h.cooperation = rng.uniform(spec.humans.cooperation_min, spec.humans.cooperation_max);
    h.r_prox = rng.uniform(spec.humans.r_prox_min, spec.humans.r_prox_max);
    const Vec2 d = track.pos.size() > 1 ? track.pos[1] - track.pos[0] : Vec2{};
    h.start_heading = std::atan2(d.y, d.x);
    h.policy = rs.people;
    // Drawn only when asked for, so that scenes without unaware people keep their stream.
    if (rs.people == HumanPolicy::kReplayReactive && spec.humans.unaware_share > 0.0 &&
        rng.bernoulli(spec.humans.unaware_share)) {
      h.policy = HumanPolicy::kReplayUnaware;
    }
    scene.agents.push_back(h);
    scene.tracks.push_back(std::move(track));
  }
  scene.time_limit = static_cast<double>(steps) * dt;
  return scene;
}

[[noreturn]] void no_episode(const ScenarioSpec& spec, const RecordedScene& rs,
                             const Rejections& why) {
  std::ostringstream s;
  s << spec.name << ": no episode found in " << kMaxDraws
    << " draws (no window with the robot's start and goal clear of everyone and at least "
    << kMinCrossings << " people crossing its path): in " << why.nobody_walks
    << " draws nobody walked 0.5 m in the window, in " << why.not_clear << " someone passed within "
    << rs.clearance << " m of the start or goal, in " << why.few_crossings
    << " fewer people crossed the path (the path goes through the crowd's centre: a person "
       "far from the others moves it away from where they walk)";
  throw std::runtime_error(s.str());
}

}  // namespace

Scene build_recorded_scene(const ScenarioSpec& spec, const RecordedScene& rs, Rng& rng) {
  if (rs.recordings.empty()) throw std::invalid_argument(spec.name + ": no recordings");
  const double dt = spec.sim.dt;
  const std::vector<std::pair<double, double>> spans = recording_spans(rs);
  WindowCrowd crowd;
  Rejections why;
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    const size_t which = rng.below(rs.recordings.size());
    const Recording& rec = *rs.recordings[which];
    const auto [t_begin, t_end] = spans[which];
    // The robot's straight path: length L, across the crowd's main axis through its centre
    // (shifted along the axis by up to 1 m either way), in either direction.
    const double length = rng.uniform(rs.min_path, rs.max_path);
    AgentParams robot;
    robot.radius = spec.robot.radius;
    robot.v_pref = spec.robot.v_pref;
    robot.goal = {length, 0.0};  // for the time limit only; placed below
    const int64_t steps =
        static_cast<int64_t>(std::ceil(agent_time_limit(spec.sim, robot) / dt - kEps));
    const double span = t_end - t_begin - static_cast<double>(steps) * dt;
    const double t0 = t_begin + (span > 0.0 ? rng.uniform(0.0, span) : 0.0);
    const double shift = rng.uniform(-1.0, 1.0);
    const double sign = rng.bernoulli(0.5) ? 1.0 : -1.0;
    crowd_in_window(rec, t0, dt, steps, &crowd);
    Vec2 axis, centre;
    if (!main_axis(crowd, &axis, &centre)) {
      ++why.nobody_walks;
      continue;
    }
    const Vec2 across = Vec2{-axis.y, axis.x} * sign;
    const Vec2 mid = centre + axis * shift;
    robot.start = mid - across * (0.5 * length);
    robot.goal = mid + across * (0.5 * length);
    robot.start_heading = std::atan2(across.y, across.x);
    if (!path_is_usable(crowd, robot, rs.clearance, &why)) continue;
    return window_scene(spec, rs, rec, crowd, robot, t0, steps, rng);
  }
  no_episode(spec, rs, why);
}

}  // namespace sinav

// Episodes drawn from recorded pedestrians (ETH/UCY): the rule of docs/recorded.md.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sinav/base/rng.h"
#include "sinav/env/recording.h"
#include "sinav/env/scenario.h"

namespace sinav {

Vec2 recorded_position(const Recording& r, const RecordedPerson& p, double t) {
  const int64_t n = static_cast<int64_t>(p.points.size());
  if (n == 1) return p.points[0];
  const double s =
      (t - r.first_time(p)) / (static_cast<double>(r.frame_step) * r.seconds_per_frame);
  const int64_t i = std::clamp<int64_t>(static_cast<int64_t>(std::floor(s)), 0, n - 2);
  const double u = std::clamp(s - static_cast<double>(i), 0.0, 1.0);
  return p.points[i] + (p.points[i + 1] - p.points[i]) * u;
}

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

struct Window {
  std::vector<std::vector<Vec2>> tracks;  // per person in the window: its positions per step
  std::vector<int64_t> first_steps;
  std::vector<size_t> people;  // index into Recording::people
};

Window window_of(const Recording& rec, double t0, double dt, int64_t steps) {
  Window w;
  for (size_t i = 0; i < rec.people.size(); ++i) {
    const RecordedPerson& p = rec.people[i];
    int64_t first = 0, last = 0;
    if (!steps_in_window(rec, p, t0, dt, steps, &first, &last)) continue;
    std::vector<Vec2> track;
    for (int64_t k = first; k <= last; ++k) {
      track.push_back(recorded_position(rec, p, t0 + static_cast<double>(k) * dt));
    }
    w.tracks.push_back(std::move(track));
    w.first_steps.push_back(first);
    w.people.push_back(i);
  }
  return w;
}

// The crowd's main walking axis in the window (the principal axis of its unit displacements) and
// its centre (the mean of every position).
bool main_axis(const Window& w, Vec2* axis, Vec2* centre) {
  double sxx = 0, sxy = 0, syy = 0, n = 0;
  Vec2 sum{};
  for (const std::vector<Vec2>& t : w.tracks) {
    for (const Vec2& q : t) sum += q;
    n += static_cast<double>(t.size());
    const Vec2 d = t.back() - t.front();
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

}  // namespace

Scene build_recorded_scene(const ScenarioSpec& spec, const RecordedScene& rs, Rng& rng) {
  if (rs.recordings.empty()) throw std::invalid_argument(spec.name + ": no recordings");
  const double dt = spec.sim.dt;
  // Each recording's time span [first annotation, last annotation], once for every draw.
  std::vector<std::pair<double, double>> spans;
  for (const auto& r : rs.recordings) {
    double begin = 1e300, end = -1e300;
    for (const RecordedPerson& p : r->people) {
      begin = std::min(begin, r->first_time(p));
      end = std::max(end, r->last_time(p));
    }
    spans.push_back({begin, end});
  }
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
    const Window w = window_of(rec, t0, dt, steps);
    Vec2 axis, centre;
    if (!main_axis(w, &axis, &centre)) continue;
    const Vec2 across = Vec2{-axis.y, axis.x} * sign;
    const Vec2 mid = centre + axis * shift;
    robot.start = mid - across * (0.5 * length);
    robot.goal = mid + across * (0.5 * length);
    robot.start_heading = std::atan2(across.y, across.x);

    // Nobody passes within `clearance` of the start or the goal in the whole window (a robot
    // that stands there is never walked into), and some people cross the path.
    bool clear = true;
    int crossings = 0;
    for (const std::vector<Vec2>& t : w.tracks) {
      bool crossed = false;
      for (size_t k = 0; k < t.size() && clear; ++k) {
        if (norm(t[k] - robot.start) < rs.clearance || norm(t[k] - robot.goal) < rs.clearance) {
          clear = false;
        }
        if (k > 0 && !crossed && segments_cross(t[k - 1], t[k], robot.start, robot.goal)) {
          crossed = true;
        }
      }
      if (!clear) break;
      crossings += crossed ? 1 : 0;
    }
    if (!clear || crossings < kMinCrossings) continue;

    Scene scene;
    scene.agents.push_back(robot);
    scene.tracks.emplace_back();  // the robot has none
    for (size_t j = 0; j < w.tracks.size(); ++j) {
      Track track{w.first_steps[j], w.tracks[j]};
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
      scene.agents.push_back(h);
      scene.tracks.push_back(std::move(track));
    }
    scene.time_limit = static_cast<double>(steps) * dt;
    return scene;
  }
  throw std::runtime_error(spec.name + ": no episode found in " + std::to_string(kMaxDraws) +
                           " draws (no window with the robot's start and goal clear of everyone "
                           "and at least " +
                           std::to_string(kMinCrossings) + " people crossing its path)");
}

}  // namespace sinav

#include "sinav/env/scenario.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sinav/base/rng.h"

namespace sinav {
namespace {

constexpr int kMaxPlacementTries = 10000;

AgentParams make_robot(const RobotSpec& spec, Vec2 start, Vec2 goal) {
  AgentParams r;
  r.start = start;
  r.goal = goal;
  r.radius = spec.radius;
  r.v_pref = spec.v_pref;
  r.cooperation = 0.0;  // unused: the robot's policy decides
  r.r_prox = 0.0;       // the robot has no personal space
  const Vec2 d = goal - start;
  r.start_heading = std::atan2(d.y, d.x);  // facing the goal
  return r;
}

AgentParams draw_human(const HumanDistribution& dist, Rng& rng, Vec2 start, Vec2 goal) {
  AgentParams h;
  h.start = start;
  h.goal = goal;
  h.radius = dist.radius;
  h.v_pref = rng.uniform(dist.v_pref_min, dist.v_pref_max);
  h.cooperation = rng.uniform(dist.cooperation_min, dist.cooperation_max);
  h.r_prox = rng.uniform(dist.r_prox_min, dist.r_prox_max);
  const Vec2 d = goal - start;
  h.start_heading = std::atan2(d.y, d.x);
  // Drawn only when asked for, so that scenes without unaware humans keep their random stream.
  if (dist.unaware_share > 0.0 && rng.bernoulli(dist.unaware_share)) {
    h.policy = HumanPolicy::kOrcaUnaware;
  }
  return h;
}

bool far_from_all(const std::vector<Vec2>& points, Vec2 p, double min_dist) {
  for (const Vec2& q : points) {
    if (abs_sq(p - q) < min_dist * min_dist) return false;
  }
  return true;
}

// Every agent (robot first) on a circle, heading for the antipode plus noise or for a uniform
// point on the circle.
void place_circle(const CircleCrossing& cc, int n_agents, Rng& rng, std::vector<Vec2>* starts,
                  std::vector<Vec2>* goals) {
  // Grow the circle when n agents cannot keep min_separation on it. Random sequential placement
  // on a circle jams at about 75% coverage (Renyi's parking constant 0.7476), so give every agent
  // twice the arc it needs (coverage <= 50%): rejection sampling then always succeeds quickly.
  const double radius = std::max(cc.radius, 2.0 * n_agents * cc.min_separation / (2.0 * kPi));
  if (cc.goals == CircleGoals::kUniform && cc.min_goal_distance > 2.0 * radius) {
    throw std::invalid_argument("circle_crossing: min_goal_distance " +
                                std::to_string(cc.min_goal_distance) +
                                " m is longer than the circle's diameter");
  }
  for (int i = 0; i < n_agents; ++i) {
    for (int attempt = 0;; ++attempt) {
      if (attempt == kMaxPlacementTries) {
        throw std::runtime_error("circle_crossing: cannot place agent " + std::to_string(i) +
                                 " with min_separation " + std::to_string(cc.min_separation));
      }
      const double angle = rng.uniform(0.0, 2.0 * kPi);
      const Vec2 start{radius * std::cos(angle), radius * std::sin(angle)};
      Vec2 goal;
      if (cc.goals == CircleGoals::kAntipodal) {
        goal = -start + Vec2{rng.uniform(-cc.goal_noise, cc.goal_noise),
                             rng.uniform(-cc.goal_noise, cc.goal_noise)};
      } else {
        const double goal_angle = rng.uniform(0.0, 2.0 * kPi);
        goal = {radius * std::cos(goal_angle), radius * std::sin(goal_angle)};
        if (norm(goal - start) < cc.min_goal_distance) continue;
      }
      if (far_from_all(*starts, start, cc.min_separation) &&
          far_from_all(*goals, goal, cc.min_separation)) {
        starts->push_back(start);
        goals->push_back(goal);
        break;
      }
    }
  }
}

Scene build(const ScenarioSpec& spec, const CircleCrossing& cc, Rng& rng) {
  std::vector<Vec2> starts, goals;
  place_circle(cc, cc.num_humans + 1, rng, &starts, &goals);
  bool homogeneous = cc.proxemics == ProxemicMode::kHomogeneous;
  if (cc.proxemics == ProxemicMode::kMixed) homogeneous = rng.bernoulli(0.5);
  const double shared_r_prox = rng.uniform(spec.humans.r_prox_min, spec.humans.r_prox_max);
  Scene scene;
  scene.agents.push_back(make_robot(spec.robot, starts[0], goals[0]));
  for (int i = 1; i <= cc.num_humans; ++i) {
    AgentParams h = draw_human(spec.humans, rng, starts[i], goals[i]);
    if (homogeneous) h.r_prox = shared_r_prox;
    scene.agents.push_back(h);
  }
  return scene;
}

// pedestrian_zone: a walking pair coming the other way (the second 1.5-4 m behind the first,
// each within 0.5 m of the axis) or a standing pair near the robot's path (the first within 1.2 m
// of it, 1-1.6 m apart, 0.1 m/s), their spaces HO or HE.
Scene build_pedestrian_zone(const ScenarioSpec& spec, Rng& rng) {
  Scene scene;
  scene.agents.push_back(make_robot(spec.robot, {-5.0, 0.0}, {5.0, 0.0}));
  const bool standing = rng.bernoulli(0.5);
  const bool homogeneous = rng.bernoulli(0.5);
  const HumanDistribution& d = spec.humans;
  const double shared_r_prox = rng.uniform(d.r_prox_min, d.r_prox_max);
  Vec2 first;
  for (int k = 0; k < 2; ++k) {
    Vec2 start;
    if (standing) {
      if (k == 0) {
        start = {rng.uniform(-1.5, 1.5), rng.uniform(-1.2, 1.2)};
      } else {
        const double angle = rng.uniform(0.0, 2.0 * kPi), gap = rng.uniform(1.0, 1.6);
        start = first + Vec2{gap * std::cos(angle), gap * std::sin(angle)};
      }
    } else {
      start = {k == 0 ? rng.uniform(2.0, 4.0) : first.x + rng.uniform(1.5, 4.0),
               rng.uniform(-0.5, 0.5)};
    }
    if (k == 0) first = start;
    const Vec2 goal = standing ? start : start - Vec2{10.0, 0.0};
    AgentParams h = draw_human(d, rng, start, goal);
    if (standing) {
      h.v_pref = 0.1;  // they barely move: they cannot simply give way
      h.start_heading = rng.uniform(-kPi, kPi);
    }
    if (homogeneous) h.r_prox = shared_r_prox;
    scene.agents.push_back(h);
  }
  return scene;
}

Scene build(const ScenarioSpec& spec, const Passing& p, Rng& rng) {
  if (p.random_layout) return build_pedestrian_zone(spec, rng);
  Scene scene;
  scene.agents.push_back(make_robot(spec.robot, {-5.0, 0.0}, {5.0, 0.0}));
  struct Human {
    Vec2 start, goal;
    double v_pref, heading;
  };
  // Walking: the other way, the second 3 m behind the first, on either side of the axis.
  // Standing: two people 1.15 m apart facing each other, the robot's axis through the first.
  const Human walking[] = {{{3.0, 0.25}, {-7.0, 0.25}, 0.8, kPi},
                           {{6.0, -0.25}, {-4.0, -0.25}, 0.8, kPi}};
  const Human standing[] = {{{0.0, 0.25}, {0.0, 0.25}, 0.1, -0.5 * kPi},
                            {{0.0, -0.9}, {0.0, -0.9}, 0.1, 0.5 * kPi}};
  for (const Human& hd : p.standing ? standing : walking) {
    const bool second = scene.agents.size() == 2;
    AgentParams h;
    h.start = hd.start;
    h.goal = hd.goal;
    h.radius = spec.humans.radius;
    h.v_pref = hd.v_pref;
    h.cooperation = 0.5;
    h.r_prox = second && p.r_prox_second ? *p.r_prox_second : p.r_prox;
    h.start_heading = hd.heading;
    scene.agents.push_back(h);
  }
  return scene;
}

Scene build(const ScenarioSpec& spec, const SquareCrossing& sq, Rng& rng) {
  const Vec2 robot_start{0.0, -4.0}, robot_goal{0.0, 4.0};
  std::vector<Vec2> starts{robot_start}, goals{robot_goal};
  Scene scene;
  scene.agents.push_back(make_robot(spec.robot, robot_start, robot_goal));
  const double half = sq.width * 0.5;
  for (int i = 0; i < sq.num_humans; ++i) {
    for (int attempt = 0;; ++attempt) {
      if (attempt == kMaxPlacementTries) {
        throw std::runtime_error("square_crossing: cannot place human " + std::to_string(i + 1) +
                                 " in a " + std::to_string(sq.width) + " m square");
      }
      const double side = rng.bernoulli(0.5) ? 1.0 : -1.0;
      const Vec2 start{rng.uniform() * half * side, (rng.uniform() - 0.5) * sq.width};
      const Vec2 goal{rng.uniform() * half * -side, (rng.uniform() - 0.5) * sq.width};
      if (far_from_all(starts, start, sq.min_separation) &&
          far_from_all(goals, goal, sq.min_separation)) {
        starts.push_back(start);
        goals.push_back(goal);
        break;
      }
    }
    scene.agents.push_back(draw_human(spec.humans, rng, starts.back(), goals.back()));
  }
  return scene;
}

Scene build(const ScenarioSpec& spec, const RecordedScene& r, Rng& rng) {
  return build_recorded_scene(spec, r, rng);
}

Scene build(const ScenarioSpec&, const FileScenario& f, Rng&) {
  Scene scene;
  scene.agents = f.agents;
  scene.time_limit = f.time_limit;
  return scene;
}

Scene build(const ScenarioSpec& spec, const ScenarioMixture& m, Rng& rng) {
  double total = 0.0;
  for (double w : m.weights) total += w;
  const double u = rng.uniform() * total;
  size_t i = 0;  // the first part whose cumulative weight exceeds u
  double sum = m.weights[0];
  while (i + 1 < m.parts.size() && u >= sum) sum += m.weights[++i];
  ScenarioSpec part = m.parts[i];
  part.humans = spec.humans;  // the mixture's settings, not the part's
  part.robot = spec.robot;
  part.sim = spec.sim;
  return std::visit([&](const auto& kind) { return build(part, kind, rng); }, part.kind);
}

}  // namespace

int scenario_num_humans(const ScenarioSpec& spec) {
  struct Visitor {
    int operator()(const CircleCrossing& c) const { return c.num_humans; }
    int operator()(const Passing&) const { return 2; }
    int operator()(const SquareCrossing& s) const { return s.num_humans; }
    int operator()(const FileScenario& f) const { return static_cast<int>(f.agents.size()) - 1; }
    int operator()(const RecordedScene& r) const { return r.max_people; }
    int operator()(const ScenarioMixture& m) const {
      int most = 0;
      for (const ScenarioSpec& part : m.parts) most = std::max(most, scenario_num_humans(part));
      return most;
    }
  };
  return std::visit(Visitor{}, spec.kind);
}

int scenario_generated_humans(const ScenarioSpec& spec) {
  if (const auto* c = find_kind<CircleCrossing>(spec)) return c->num_humans;
  if (const auto* q = find_kind<SquareCrossing>(spec)) return q->num_humans;
  return -1;
}

bool set_scenario_generated_humans(ScenarioSpec& spec, int humans) {
  auto* c = find_kind<CircleCrossing>(spec);
  auto* q = find_kind<SquareCrossing>(spec);
  if (c != nullptr) c->num_humans = humans;
  if (q != nullptr) q->num_humans = humans;
  return c != nullptr || q != nullptr;
}

ScenePeople scenario_people(const ScenarioSpec& spec, std::string* part) {
  *part = spec.name;
  if (const auto* m = std::get_if<ScenarioMixture>(&spec.kind)) {
    ScenePeople least = ScenePeople::kReplayed;
    for (const ScenarioSpec& p : m->parts) {
      std::string name;
      const ScenePeople people = scenario_people(p, &name);
      if (static_cast<int>(people) > static_cast<int>(least)) {
        least = people;
        *part = name;
      }
    }
    return least;
  }
  if (const auto* r = std::get_if<RecordedScene>(&spec.kind)) {
    return r->people == HumanPolicy::kReplay ? ScenePeople::kReplayed : ScenePeople::kReactive;
  }
  return scenario_num_humans(spec) == 0 ? ScenePeople::kNobody : ScenePeople::kSimulated;
}

double scenario_robot_v_pref(const ScenarioSpec& spec) {
  if (const auto* f = std::get_if<FileScenario>(&spec.kind)) return f->agents.at(0).v_pref;
  return spec.robot.v_pref;
}

Scene make_scene(const ScenarioSpec& spec, uint64_t seed) {
  Rng rng(seed);
  Scene scene = std::visit([&](const auto& kind) { return build(spec, kind, rng); }, spec.kind);
  scene.name = spec.name;
  scene.config = spec.sim;
  scene.time_limit = episode_time_limit(scene);
  return scene;
}

double episode_time_limit(const Scene& scene) {
  if (scene.time_limit <= 0.0) return agent_time_limit(scene.config, scene.agents[0]);
  return std::min(scene.time_limit, kMaxEpisodeSteps * scene.config.dt);
}

}  // namespace sinav

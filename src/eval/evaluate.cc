#include "sinav/eval/evaluate.h"

#include <algorithm>
#include <stdexcept>

#include "sinav/base/rng.h"
#include "sinav/sim/events.h"

namespace sinav {
namespace {

// Tracks each human's first arrival and its path length at that moment (humans at their goal may
// still step aside for others afterwards; that is not part of their path to the goal).
struct ArrivalTracker {
  std::vector<double> path_at_arrival;  // m, -1 before arrival
  explicit ArrivalTracker(int n) : path_at_arrival(n, -1.0) {}
  void update(const World& w) {
    for (int i = 1; i < w.num_agents(); ++i) {
      if (w.at_goal[i] && path_at_arrival[i] < 0.0) path_at_arrival[i] = w.path_length[i];
    }
  }
};

void record_step(EpisodeRecord* rec, const World& w, const StepEvents* events, bool active) {
  if (rec == nullptr) return;
  RecordedStep s;
  s.world = w;
  if (events != nullptr && active) {
    s.robot_violations = events->robot_violations;
    s.robot_entries = events->robot_entries;
  }
  s.robot_active = active;
  rec->steps.push_back(std::move(s));
}

bool stopped(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(); }

// Steps the humans with the robot's motion fixed until every human has arrived or the humans'
// time limit has passed (or *stop is set), counting human-human events and arrivals.
void walk_humans_to_goals(const Scene& scene, World& world, const RobotMotion& robot,
                          ArrivalTracker* arrivals, EpisodeMetrics* m, EpisodeRecord* record,
                          const std::atomic<bool>* stop = nullptr) {
  SimWorkspace ws;
  StepEvents events;
  const double limit = human_time_limit(scene);
  auto all_arrived = [&] {
    for (int i = 1; i < world.num_agents(); ++i) {
      if (!world.at_goal[i]) return false;
    }
    return true;
  };
  while (!all_arrived() && world.time < limit - 1e-9 && !stopped(stop)) {
    step_world(scene, world, robot, ws);
    compute_events(scene, world, &events);
    m->human_human_collisions += events.human_collisions;
    m->human_human_violations += events.human_violations;
    arrivals->update(world);
    record_step(record, world, &events, false);
  }
}

// The humans' distance and time ratios of those that arrived.
void human_ratios(const Scene& scene, const World& world, const ArrivalTracker& arrivals,
                  EpisodeMetrics* m) {
  m->humans = scene.num_humans();
  for (int i = 1; i < scene.num_agents(); ++i) {
    if (arrivals.path_at_arrival[i] < 0.0) continue;
    const AgentParams& h = scene.agents[i];
    ++m->humans_arrived;
    m->human_distance_ratios.push_back(
        distance_ratio(arrivals.path_at_arrival[i], h.start, h.goal));
    m->human_time_ratios.push_back(time_ratio(world.arrival_time[i], h.start, h.goal, h.v_pref));
  }
}

// run_eval_episode, which ends early, returning false, when *stop is set during the episode:
// checked after every step, so that a stop signal is honoured within one step however long the
// episode.
bool run_episode(const EnvConfig& config, const RobotPolicy& policy, uint64_t seed,
                 EpisodeRecord* record, const std::atomic<bool>* stop, EpisodeMetrics* out);

}  // namespace

RobotPolicy baseline_robot_policy(BaselinePolicy policy) {
  RobotPolicy p;
  p.name = baseline_policy_names().name(policy);
  auto driver = std::make_shared<BaselineDriver>(policy);
  p.act = [driver](const Env& env, const float*, const float*, float* action) {
    const Vec2 desired = driver->desired_velocity(env.scene(), env.world());
    const Vec2 a = action_toward(env.scene(), env.world(), desired);
    action[0] = static_cast<float>(a.x);
    action[1] = static_cast<float>(a.y);
  };
  return p;
}

EnvConfig eval_env_config(const ScenarioSpec& scenario, const RobotPolicy& policy) {
  EnvConfig cfg;
  cfg.scenario = scenario;
  const int humans = scenario_num_humans(scenario);
  cfg.observation = policy.observation;
  // (A recorded crowd larger than an observation can be sees its closest kMaxHumans.)
  if (cfg.observation.max_humans <= 0) {
    cfg.observation.max_humans = std::clamp(humans, 1, kMaxHumans);
  }
  // A recorded crowd varies from step to step: the policy sees its closest max_humans people.
  if (humans > cfg.observation.max_humans && !has_recorded_part(scenario)) {
    throw std::invalid_argument("scenario " + scenario.name + " has " + std::to_string(humans) +
                                " humans but policy " + policy.name + " observes at most " +
                                std::to_string(cfg.observation.max_humans));
  }
  return cfg;
}

double human_time_limit(const Scene& scene) {
  double limit = scene.time_limit;
  for (int i = 1; i < scene.num_agents(); ++i) {
    const AgentParams& h = scene.agents[i];
    limit = std::max(limit, agent_time_limit(scene.config, h));
  }
  return limit;
}

EpisodeMetrics run_eval_episode(const EnvConfig& config, const RobotPolicy& policy, uint64_t seed,
                                EpisodeRecord* record) {
  EpisodeMetrics m;
  run_episode(config, policy, seed, record, nullptr, &m);
  return m;
}

namespace {

bool run_episode(const EnvConfig& config, const RobotPolicy& policy, uint64_t seed,
                 EpisodeRecord* record, const std::atomic<bool>* stop, EpisodeMetrics* out) {
  if (policy.check_fits) policy.check_fits(config);
  Env env(config);
  std::vector<float> obs(env.obs_size()), mask(env.max_humans());
  env.reset(seed, obs.data(), mask.data());
  const Scene& scene = env.scene();
  ArrivalTracker arrivals(scene.num_agents());
  if (record != nullptr) {
    record->scene = scene;
    record->policy = policy.name;
    record->steps.clear();
  }
  record_step(record, env.world(), nullptr, true);

  // The robot's episode.
  EpisodeMetrics& m = *out;
  float action[2];
  while (!env.done()) {
    if (stopped(stop)) return false;
    policy.act(env, obs.data(), mask.data(), action);
    env.step(action, obs.data(), mask.data());
    arrivals.update(env.world());
    record_step(record, env.world(), &env.info().events, true);
    m.closest_approach = std::min(m.closest_approach, env.info().events.min_robot_surface);
    if (!scene.tracks.empty()) {
      for (const int i : env.info().events.robot_collisions) {
        const int64_t in_scene_steps = env.world().step - scene.tracks[i].first_step;
        const double in_scene = static_cast<double>(in_scene_steps) * scene.config.dt;
        m.hit_by_newcomer = m.hit_by_newcomer || in_scene < kNewcomerSeconds - 1e-9;
        m.hit_on_appearance = m.hit_on_appearance || in_scene_steps == 0;
      }
    }
  }
  const EpisodeLedger& ep = env.info().episode;
  static_cast<EpisodeLedger&>(m) = ep;
  m.seed = seed;
  const AgentParams& robot = scene.agents[0];
  if (ep.end == EpisodeEnd::kSuccess) {
    m.robot_distance_ratio = distance_ratio(ep.robot_path_length, robot.start, robot.goal);
    m.robot_time_ratio = time_ratio(ep.robot_time, robot.start, robot.goal, robot.v_pref);
  }

  // After a success the robot parks at its goal and the humans walk on (recorded people have
  // no goal of their own: their ratios are not measured).
  World world = env.world();
  if (ep.end == EpisodeEnd::kSuccess && scene.tracks.empty()) {
    walk_humans_to_goals(scene, world, RobotMotion{Vec2{}, world.robot_heading}, &arrivals, &m,
                         record, stop);
    if (stopped(stop)) return false;
  }
  human_ratios(scene, world, arrivals, &m);
  if (record != nullptr) record->end = ep.end;
  return true;
}

}  // namespace

EpisodeMetrics run_humans_only_episode(const EnvConfig& config, uint64_t seed) {
  Scene scene = make_scene(config.scenario, seed);
  // The robot stands outside every human's neighbour radius: ORCA never sees it.
  AgentParams& robot = scene.agents[0];
  robot.start = robot.goal = Vec2{kAbsentRobotDistance, kAbsentRobotDistance};
  World world = initial_world(scene);
  ArrivalTracker arrivals(scene.num_agents());
  EpisodeMetrics m;
  m.seed = seed;
  walk_humans_to_goals(scene, world, RobotMotion{Vec2{}, world.robot_heading}, &arrivals, &m,
                       nullptr);
  human_ratios(scene, world, arrivals, &m);
  m.robot_time = world.time;
  m.steps = static_cast<int>(world.step);
  return m;
}

EvalResult evaluate(const EnvConfig& config, const RobotPolicy& policy, const EvalOptions& options) {
  if (options.episodes <= 0) throw std::invalid_argument("episodes must be positive");
  EvalResult result;
  for (int e = 0; e < options.episodes; ++e) {
    if (options.stop != nullptr && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    EpisodeRecord rec;
    const bool keep = e < options.record_episodes;
    EpisodeMetrics m;
    if (!run_episode(config, policy, mix_seed(options.seed, static_cast<uint64_t>(e)),
                     keep ? &rec : nullptr, options.stop, &m)) {
      result.interrupted = true;  // the unfinished episode is not counted
      break;
    }
    result.episodes.push_back(std::move(m));
    if (keep) result.records.push_back(std::move(rec));
    if (options.on_episode) options.on_episode(e + 1);
  }
  result.summary = aggregate(config.scenario.name, policy.name, result.episodes);
  return result;
}

}  // namespace sinav

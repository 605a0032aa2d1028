#include "rl/config_text.h"

#include <iomanip>
#include <sstream>
#include <variant>

#include "sinav/io/config_yaml.h"

namespace sinav::rl {
namespace {

std::string list(const std::vector<int>& v) {
  std::ostringstream s;
  s << "[";
  for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

const char* proxemics_name(ProxemicMode m) {
  switch (m) {
    case ProxemicMode::kHomogeneous:
      return "homogeneous";
    case ProxemicMode::kHeterogeneous:
      return "heterogeneous";
    case ProxemicMode::kMixed:
      return "mixed";
  }
  return "?";
}

std::string local_yaml(const ExperimentConfig& c) {
  std::ostringstream s;
  s << std::setprecision(17);
  const ScenarioSpec& sc = c.env.scenario;
  s << "env:\n  scenario:\n    name: " << sc.name << "\n";
  if (const auto* cc = std::get_if<CircleCrossing>(&sc.kind)) {
    s << "    num_humans: " << cc->num_humans << "\n    radius: " << cc->radius
      << "\n    goals: " << circle_goals_name(cc->goals) << "\n    goal_noise: " << cc->goal_noise
      << "\n    min_goal_distance: " << cc->min_goal_distance
      << "\n    min_separation: " << cc->min_separation
      << "\n    proxemics: " << proxemics_name(cc->proxemics) << "\n";
  } else if (const auto* p = std::get_if<Passing>(&sc.kind)) {
    s << "    r_prox: " << p->r_prox << "\n";
  } else if (const auto* q = std::get_if<SquareCrossing>(&sc.kind)) {
    s << "    num_humans: " << q->num_humans << "\n    width: " << q->width << "\n";
  } else if (const auto* f = std::get_if<FileScenario>(&sc.kind)) {
    s << "    path: " << f->path << "\n";
    if (f->scene) {
      s << "    agents:\n";
      for (const AgentParams& a : f->scene->agents) {
        s << "      - {start: [" << a.start.x << ", " << a.start.y << "], goal: [" << a.goal.x
          << ", " << a.goal.y << "], radius: " << a.radius << ", v_pref: " << a.v_pref
          << ", r_prox: " << a.r_prox << ", c: " << a.cooperation
          << ", heading: " << a.start_heading << ", static: " << (a.policy == HumanPolicy::kStatic)
          << "}\n";
      }
    }
  }
  const HumanDistribution& h = sc.humans;
  s << "  humans: {v_pref: [" << h.v_pref_min << ", " << h.v_pref_max << "], cooperation: ["
    << h.cooperation_min << ", " << h.cooperation_max << "], r_prox: [" << h.r_prox_min << ", "
    << h.r_prox_max << "], radius: " << h.radius << "}\n";
  s << "  robot: {radius: " << sc.robot.radius << ", v_pref: " << sc.robot.v_pref << "}\n";
  const SimConfig& sim = sc.sim;
  s << "  sim: {dt: " << sim.dt << ", time_horizon: " << sim.time_horizon
    << ", neighbor_dist: " << sim.neighbor_dist << ", safety_margin: " << sim.safety_margin
    << ", goal_tolerance: " << sim.goal_tolerance
    << ", robot_cooperation: " << sim.robot_cooperation
    << ", kinematics: " << (sim.kinematics == Kinematics::kHolonomic ? "holonomic" : "unicycle")
    << ", time_limit_ratio: " << sim.time_limit_ratio
    << ", time_limit_extra: " << sim.time_limit_extra
    << ", human_robot_space: " << sim.human_robot_space
    << ", human_robot_horizon: " << sim.human_robot_horizon
    << ", human_human_space: " << human_human_space_name(sim.human_human_space)
    << ", human_at_goal: " << human_at_goal_name(sim.human_at_goal) << "}\n";
  const ObservationConfig& o = c.env.observation;
  s << "  observation: {history: " << o.history << ", max_humans: " << o.max_humans
    << ", ego_frame: " << (o.ego_frame ? "true" : "false")
    << ", normalize: " << (o.normalize ? "true" : "false") << "}\n";
  s << "  reward_model: " << reward_model_name(c.env.reward_model) << "\n";
  const RewardWeights& w = c.env.reward;
  s << "  reward: {goal: " << w.goal << ", collision: " << w.collision << ", timeout: " << w.timeout
    << ", progress_gain: " << w.progress_gain << ", progress_loss: " << w.progress_loss
    << ", velocity: " << w.velocity << ", proxemic: " << w.proxemic << ", r_si: " << w.r_si
    << ", robot_r_prox: " << w.robot_r_prox << ", nav_velocity: " << w.nav_velocity
    << ", weighting: "
    << (w.weighting == SocialWeighting::kUniform ? "uniform" : "inverse_distance") << "}\n";
  const PolicyConfig& p = c.policy;
  s << "policy:\n  lstm_hidden: " << p.lstm_hidden << "\n  policy_layers: " << list(p.policy_layers)
    << "\n  value_layers: " << list(p.value_layers) << "\n  activation: " << p.activation
    << "\n  log_std_init: " << p.log_std_init << "\n";
  const PpoConfig& q = c.ppo;
  s << "ppo:\n  learning_rate: " << q.learning_rate << "\n  n_steps: " << q.n_steps
    << "\n  batch_size: " << q.batch_size << "\n  n_epochs: " << q.n_epochs
    << "\n  gamma: " << q.gamma << "\n  gae_lambda: " << q.gae_lambda
    << "\n  clip_range: " << q.clip_range << "\n  vf_coef: " << q.vf_coef
    << "\n  ent_coef: " << q.ent_coef << "\n  max_grad_norm: " << q.max_grad_norm
    << "\n  normalize_advantage: " << (q.normalize_advantage ? "true" : "false") << "\n";
  const TrainConfig& t = c.train;
  s << "train:\n  total_steps: " << t.total_steps << "\n  num_envs: " << t.num_envs
    << "\n  threads: " << t.threads << "\n  seed: " << t.seed
    << "\n  checkpoint_every: " << t.checkpoint_every
    << "\n  reward_warmup_steps: " << t.reward_warmup_steps
    << "\n  world_warmup_steps: " << t.world_warmup_steps
    << "\n  world_warmup_start: " << t.world_warmup_start
    << "\n  backend: " << train_backend_name(t.backend) << "\n";
  return s.str();
}

}  // namespace

std::string config_to_yaml(const ExperimentConfig& config) {
  return experiment_config_to_yaml(config);
}

std::string config_fingerprint(const ExperimentConfig& config) {
  ExperimentConfig c = config;
  c.train.total_steps = 0;
  c.train.checkpoint_every = 0;
  return local_yaml(c);
}

}  // namespace sinav::rl

#include "sinav/env/env.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sinav/plan/safety_shield.h"
#include "sinav/sim/robot.h"

namespace sinav {

Env::Env(EnvConfig config)
    : config_(std::move(config)),
      training_reward_(config_.reward),
      observation_(config_.observation) {
  config_.validate();
  ws_.per_thread.resize(1);
}

void Env::set_training_reward(const RewardWeights& weights) {
  weights.validate();
  training_reward_ = weights;
  training_reward_overridden_ = true;
}

void Env::set_training_human_robot_space(double share) {
  if (!(share >= 0.0 && share <= 1.0)) {
    throw std::invalid_argument("human-robot space share " + std::to_string(share) +
                                " is out of range (allowed: [0, 1])");
  }
  training_human_robot_space_ = share;
}

void Env::reset(uint64_t seed, float* obs, float* mask) {
  scene_ = make_scene(config_.scenario, seed);
  if (training_human_robot_space_ >= 0.0) {
    scene_.config.human_robot_space = training_human_robot_space_;
  }
  begin_episode(obs, mask);
}

void Env::reset_scene(const Scene& scene, float* obs, float* mask) {
  if (scene.num_agents() < 1) throw std::invalid_argument("a scene needs at least the robot");
  scene_ = scene;
  scene_.time_limit = episode_time_limit(scene_);
  begin_episode(obs, mask);
}

void Env::begin_episode(float* obs, float* mask) {
  world_ = initial_world(scene_);
  observation_.reset(scene_, world_);
  goal_dist_ = norm(scene_.agents[0].goal - world_.pos[0]);
  info_ = StepInfo{};
  info_.events.clear();
  info_.episode.straight_distance = norm(scene_.agents[0].goal - scene_.agents[0].start);
  observation_.write(scene_, world_, obs, mask);
}

StepResult Env::step(const float* action, float* obs, float* mask) {
  if (done()) throw std::logic_error("Env::step called after the episode ended; call reset first");
  // Validate the action: non-finite values never reach the world.
  Vec2 a{action[0], action[1]};
  int invalid = 0;
  for (int k = 0; k < kActionSize; ++k) {
    const double v = k == 0 ? a.x : a.y;
    if (std::isfinite(v)) continue;
    if (config_.invalid_action == InvalidActionPolicy::kReject) {
      throw std::invalid_argument("action[" + std::to_string(k) + "] = " + std::to_string(v) +
                                  " is not finite (env.invalid_action: reject)");
    }
    ++invalid;
    (k == 0 ? a.x : a.y) = 0.0;
  }

  // The shield in the loop (env.shield): its action instead of a vetoed one.
  bool vetoed = false;
  if (config_.shield) {
    Vec2 replacement;
    vetoed = shield_veto(scene_, world_, a, kShieldPolicyHoldSeconds, &replacement);
    if (vetoed) a = replacement;
  }

  // Pipeline: robot motion -> humans (two-phase) -> events -> end -> reward -> observation.
  const RobotMotion motion = robot_motion_from_action(scene_, world_, a);
  step_world(scene_, world_, motion, ws_);
  compute_events(scene_, world_, &info_.events);
  info_.end = robot_episode_end(scene_, world_, info_.events);
  info_.invalid_action_components = invalid;
  const double prev_goal_dist = goal_dist_;
  goal_dist_ = norm(scene_.agents[0].goal - world_.pos[0]);
  info_.reward = compute_reward(config_.reward_model, training_reward_, scene_, world_,
                                info_.events, info_.end, prev_goal_dist, goal_dist_);
  if (vetoed) info_.reward.total -= config_.shield_penalty;

  const double human_reward = config_.reward_model == RewardModel::kSociallyIntegrated &&
                                      !training_reward_overridden_
                                  ? info_.reward.social
                                  : socially_adaptive_reward(config_.reward, scene_, world_, info_.events);
  info_.episode.add_step(world_, info_.events, info_.end, info_.reward.total, human_reward);

  observation_.update(scene_, world_);
  observation_.write(scene_, world_, obs, mask);

  StepResult r;
  r.reward = info_.reward.total;
  r.terminated = info_.end != EpisodeEnd::kRunning;
  return r;
}

}  // namespace sinav

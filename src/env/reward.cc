#include "sinav/env/reward.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sinav {

const NameTable<RewardModel>& reward_model_names() {
  static const NameTable<RewardModel> names(
      "reward model", {"socially_integrated", "socially_aware", "collision_avoidance"});
  return names;
}

const NameTable<ProxemicPayment>& proxemic_payment_names() {
  static const NameTable<ProxemicPayment> names("proxemic payment", {"every_step", "per_entry"});
  return names;
}

RewardWeights reward_warmup_weights(const RewardWeights& w, RewardModel model, double progress) {
  const double t = std::clamp(progress, 0.0, 1.0);
  RewardWeights out = w;
  out.proxemic = t * w.proxemic;
  if (model == RewardModel::kSociallyIntegrated) {
    out.nav_velocity = (1.0 - t) * w.velocity + t * w.nav_velocity;
  }
  return out;
}

double socially_adaptive_reward(const RewardWeights& w, const Scene& scene, const World& world,
                                const StepEvents& events, int* humans_in_range) {
  const int n = world.num_agents();
  const double robot_speed = norm(world.vel[0]);
  int m = 0;
  double inv_dist_sum = 0.0;
  for (int i = 1; i < n; ++i) {
    if (!agent_present(scene, world.step, i)) continue;
    const double d = center_distance(world, 0, i);
    if (d < w.r_si) {
      ++m;
      inv_dist_sum += 1.0 / std::max(d, 1e-6);
    }
  }
  if (humans_in_range != nullptr) *humans_in_range = m;
  if (m == 0) return 0.0;
  double sum = 0.0;
  for (int i = 1; i < n; ++i) {
    if (!agent_present(scene, world.step, i)) continue;
    const double d = center_distance(world, 0, i);
    if (d >= w.r_si) continue;
    // Human i's reward for the robot: speed mismatch and intrusion into its personal space.
    const double speed_gap = std::fabs(norm(world.vel[i]) - robot_speed);
    // The violation (or entry) is the step's event (events.h), so reward and metrics count the
    // same ones.
    const std::vector<int>& paid = w.proxemic_payment == ProxemicPayment::kPerEntry
                                       ? events.robot_entries
                                       : events.robot_violations;
    const bool violated = std::find(paid.begin(), paid.end(), i) != paid.end();
    const double r_i = -w.velocity * speed_gap - (violated ? w.proxemic : 0.0);
    const double lambda = w.weighting == SocialWeighting::kUniform
                              ? 1.0
                              : m * (1.0 / std::max(d, 1e-6)) / inv_dist_sum;
    sum += lambda * r_i;
  }
  return sum / m;
}

RewardTerms compute_reward(RewardModel model, const RewardWeights& w, const Scene& scene,
                           const World& world, const StepEvents& events, EpisodeEnd end,
                           double prev_goal_dist, double goal_dist) {
  RewardTerms t;
  // Navigation: a terminal reward, otherwise the dense progress toward the goal.
  switch (end) {
    case EpisodeEnd::kSuccess: t.terminal = w.goal; break;
    case EpisodeEnd::kCollision: t.terminal = -w.collision; break;
    case EpisodeEnd::kTimeout: t.terminal = -w.timeout; break;
    case EpisodeEnd::kRunning: {
      const double progress = prev_goal_dist - goal_dist;  // > 0: closer to the goal
      t.progress = progress > 0.0 ? w.progress_gain * progress : w.progress_loss * progress;
      break;
    }
  }
  t.time = -w.step_cost;
  const double speed_gap = std::fabs(norm(world.vel[0]) - scene.agents[0].v_pref);
  if (model == RewardModel::kSociallyIntegrated) {
    t.social = socially_adaptive_reward(w, scene, world, events, &t.humans_in_range);
    t.velocity = -w.nav_velocity * speed_gap;  // 0 unless the R_vpref variant is chosen
  } else {
    // The baselines: one preferred speed for the robot...
    t.velocity = -w.velocity * speed_gap;
    if (model == RewardModel::kSociallyAware) {
      // ...and one fixed personal space around it, the same for every human.
      // Paid per entry, only the humans that came closer than r_0prox at this step count.
      const bool per_entry = w.proxemic_payment == ProxemicPayment::kPerEntry;
      int m = 0, intrusions = 0;
      for (int i = 1; i < world.num_agents(); ++i) {
        if (!agent_present(scene, world.step, i)) continue;
        if (center_distance(world, 0, i) >= w.r_si) continue;
        ++m;
        const bool inside = per_entry ? events.robot_entered(i, w.robot_r_prox)
                                      : surface_distance(scene, world, 0, i) < w.robot_r_prox;
        if (inside) ++intrusions;
      }
      t.humans_in_range = m;
      if (m > 0) t.proxemic = -w.proxemic * intrusions / m;
    }
  }
  t.total = t.terminal + t.progress + t.time + t.social + t.velocity + t.proxemic;
  return t;
}

}  // namespace sinav

// Reward models (SPEC §6, the paper's Table I). A reward model is a weights struct and a pure
// function of (scene, world after the step, events, end state, goal distances) returning every
// term separately.
#pragma once

#include <string>
#include <vector>

#include "sinav/base/name_table.h"
#include "sinav/env/episode.h"
#include "sinav/sim/events.h"
#include "sinav/sim/world.h"

namespace sinav {

enum class RewardModel {
  kSociallyIntegrated,  // R_nav + R_SA, the humans reward the robot (the paper's method)
  kSociallyAware,       // R_nav - velocity deviation - fixed robot personal space (baseline)
  kCollisionAvoidance,  // R_nav - velocity deviation
};

enum class SocialWeighting {
  kUniform,          // lambda_i = 1
  kInverseDistance,  // lambda_i = M (1/d_i) / sum_j (1/d_j): closer humans count more, mean 1
};

// How the personal-space penalty R_prox is paid (SPEC §6; the paper: "using sparse reward for
// proxemic violations leads to better results and generalization than dense reward"). The same
// rule for the socially integrated R_i and the socially aware robot's own r_0prox term.
enum class ProxemicPayment {
  kEveryStep,  // on every step the robot is inside the space
  kPerEntry,   // once, on the step the robot enters a space it was not inside at the step before
};
const NameTable<ProxemicPayment>& proxemic_payment_names();  // every_step, per_entry

struct RewardWeights {
  double goal = 4.0;            // R_g
  double collision = 4.0;       // R_c
  double timeout = 4.0;         // R_time
  double progress_gain = 0.1;   // R_gd1, per metre toward the goal
  double progress_loss = 0.2;   // R_gd2, per metre away from the goal
  double velocity = 0.052;      // R_v
  double proxemic = 1.1;        // R_prox
  double r_si = 3.0;            // m, social integration radius (centre distance)
  double robot_r_prox = 0.2;    // m, the socially aware robot's fixed personal space r_0prox
  // R_vpref: socially integrated only, the weight of a preferred-speed term -R_vpref | |v_0| - v_pref |
  // added to R_nav (the paper's other placement of the velocity reward). 0 = the paper's method.
  double nav_velocity = 0.0;
  // R_step: a cost of time, -R_step on every step (docs/adaptation.md: what makes one bubble
  // for everybody cost something). 0 = Table I.
  double step_cost = 0.0;
  SocialWeighting weighting = SocialWeighting::kUniform;
  ProxemicPayment proxemic_payment = ProxemicPayment::kPerEntry;  // docs/learning.md

  void validate() const;
};

struct RewardTerms {
  double terminal = 0.0;   // +R_g, -R_c or -R_time
  double progress = 0.0;   // dense goal-distance term (0 on terminal steps)
  double time = 0.0;       // -R_step on every step (0 unless reward.R_step is set)
  double social = 0.0;     // R_SA (socially integrated), 0 for the other models
  double velocity = 0.0;   // velocity term of the baselines (SA, CA)
  double proxemic = 0.0;   // proxemic term of the socially aware baseline
  int humans_in_range = 0; // M
  double total = 0.0;
};

// socially_integrated, socially_aware, collision_avoidance
const NameTable<RewardModel>& reward_model_names();
inline const char* reward_model_name(RewardModel model) {
  return reward_model_names().c_str(model);
}

// The weights a training run uses `progress` (0 to 1) of the way through its reward warm-up
// (train.reward_warmup_steps): the personal-space penalty R_prox fades in from 0 and, for the
// socially integrated model, the baselines' preferred-speed term fades out from R_v to the
// configured R_vpref. progress >= 1 gives `w` itself.
RewardWeights reward_warmup_weights(const RewardWeights& w, RewardModel model, double progress);

// The socially integrated R_SA (also the human_return metric): the humans within r_SI of the
// robot, their speeds from `world`, their personal-space violations (or, paid per entry, the
// entries) from `events` (the same events termination and the metrics read). Recorded people who
// are not in the scene at this step take no part.
double socially_adaptive_reward(const RewardWeights& w, const Scene& scene, const World& world,
                                const StepEvents& events, int* humans_in_range = nullptr);

// All terms of one step. prev_goal_dist / goal_dist: d_g before and after the step.
RewardTerms compute_reward(RewardModel model, const RewardWeights& w, const Scene& scene,
                           const World& world, const StepEvents& events, EpisodeEnd end,
                           double prev_goal_dist, double goal_dist);

}  // namespace sinav

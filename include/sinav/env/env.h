// One episode state machine with the Gymnasium-style interface (SPEC §4-6):
//   reset(seed) -> observation;  step(action) -> observation, reward, terminated, truncated, info.
// Env::step is a pipeline: validate action -> robot motion -> humans' ORCA (two-phase) ->
// commit -> events -> end state -> reward terms -> observation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/base/binary.h"
#include "sinav/env/episode.h"
#include "sinav/env/observation.h"
#include "sinav/env/reward.h"
#include "sinav/env/scenario.h"
#include "sinav/sim/events.h"
#include "sinav/sim/sim.h"

namespace sinav {

// What to do with a non-finite action component.
enum class InvalidActionPolicy {
  kReject,  // throw std::invalid_argument (default): the caller has a bug
  kZero,    // replace NaN/inf components by 0 and count them in info
};

struct EnvConfig {
  ScenarioSpec scenario = {"circle_crossing", CircleCrossing{}, {}, {}, {}};  // HO or HE, 1/2 each
  ObservationConfig observation;
  RewardModel reward_model = RewardModel::kSociallyIntegrated;
  RewardWeights reward;
  InvalidActionPolicy invalid_action = InvalidActionPolicy::kReject;
  // The safety shield (plan/safety_shield.h) inside the env: a vetoed action is replaced by the
  // shield's before the robot moves, and the step's reward loses shield_penalty. For training a
  // policy with the shield in the loop; evaluation puts it around the policy instead (--shield).
  bool shield = false;
  double shield_penalty = 0.0;

  void validate() const;  // throws std::invalid_argument naming the field
};

struct StepInfo {
  RewardTerms reward;
  StepEvents events;
  EpisodeEnd end = EpisodeEnd::kRunning;
  int invalid_action_components = 0;  // replaced by 0 under InvalidActionPolicy::kZero
  EpisodeLedger episode;             // running totals; final when end != kRunning
};

struct StepResult {
  double reward = 0.0;
  bool terminated = false;  // success, collision or timeout (SPEC §4: all terminal, no bootstrap)
  bool truncated = false;   // never set by the env itself; reserved for external limits
};

class Env {
 public:
  explicit Env(EnvConfig config);

  int obs_size() const { return config_.observation.obs_size(); }
  int max_humans() const { return config_.observation.max_humans; }
  int row_size() const { return config_.observation.row_size(); }
  static constexpr int kActionSize = 2;

  // Draws a new scene from `seed` and writes the first observation (obs: obs_size floats, mask:
  // max_humans floats).
  void reset(uint64_t seed, float* obs, float* mask);
  // Starts an episode on a given scene (tests, YAML scenes, evaluation).
  void reset_scene(const Scene& scene, float* obs, float* mask);
  // Advances one step with a normalised action in [-1, 1]^2 (clipped). Must not be called after
  // the episode ended without a reset (throws std::logic_error).
  StepResult step(const float* action, float* obs, float* mask);

  // The hidden r_prox of each row's human in the last observation (max_humans floats; 0 for
  // padding rows): the aux head's target (ppo.aux_r_prox), never part of the observation.
  void row_r_prox(float* out) const { observation_.write_row_r_prox(scene_, world_, out); }

  const StepInfo& info() const { return info_; }
  const Scene& scene() const { return scene_; }
  const World& world() const { return world_; }
  const EnvConfig& config() const { return config_; }
  // The weights of the robot's reward, config().reward unless a training run overrides them (its
  // reward warm-up). The metrics, human_return included, always use config().reward.
  void set_training_reward(const RewardWeights& weights);
  // The share of personal space humans keep from the robot (sim.human_robot_space) in the
  // episodes that start from now on, when a training run overrides it (its world warm-up,
  // train.world_warmup_steps). A running episode keeps its world. Throws for a share outside [0, 1].
  void set_training_human_robot_space(double share);
  bool done() const { return info_.end != EpisodeEnd::kRunning; }

  // The whole episode state (scene, world, history, info), for checkpoints. load_state throws
  // std::runtime_error on corrupt data or data saved under another observation config.
  void save_state(BinaryWriter& out) const;
  void load_state(BinaryReader& in);

 private:
  void begin_episode(float* obs, float* mask);

  EnvConfig config_;
  RewardWeights training_reward_;
  bool training_reward_overridden_ = false;
  double training_human_robot_space_ = -1.0;  // < 0: the configured one
  Scene scene_;
  World world_;
  SimWorkspace ws_;
  ObservationBuilder observation_;
  StepInfo info_;
  double goal_dist_ = 0.0;
};

}  // namespace sinav

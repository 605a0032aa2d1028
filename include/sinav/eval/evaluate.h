// Evaluation (SPEC §8): runs a robot policy over fixed-seed episodes of a scenario and computes
// the Table II metrics. After the robot succeeds, it parks at its goal and the humans keep walking
// until they all arrive or time runs out, so every human's ratios are known.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sinav/env/env.h"
#include "sinav/eval/metrics.h"
#include "sinav/eval/record.h"
#include "sinav/sim/robot.h"

namespace sinav {

// A robot policy as the evaluator sees it: the normalised action for one env, given the env (for
// the baselines, which read the world) and its observation (for learned policies).
struct RobotPolicy {
  std::string name;
  std::function<void(const Env& env, const float* obs, const float* mask, float* action)> act;
  // The observation layout the policy reads; eval_env_config gives the env this layout, with
  // max_humans 0 meaning one row per human of the scenario (an LSTM or a baseline reads any
  // number of rows).
  ObservationConfig observation{/*history=*/0, /*max_humans=*/0};
  // Throws std::runtime_error saying what differs when the policy cannot act on this config's
  // observations (a trained model: history, row size, frame, scaling, kinematics).
  // run_eval_episode (and so evaluate) calls it, so the CLI and Python get the same check.
  // Empty: any config.
  std::function<void(const EnvConfig&)> check_fits;
};

RobotPolicy baseline_robot_policy(BaselinePolicy policy);

struct EvalOptions {
  int episodes = 100;
  uint64_t seed = 0;       // episode e uses mix_seed(seed, e)
  int record_episodes = 0; // keep an EpisodeRecord of the first this many episodes
  // Checked after every step: once set, the evaluation ends with the episodes finished so far
  // (a stop signal), the one it was in left out.
  const std::atomic<bool>* stop = nullptr;
  std::function<void(int done)> on_episode;  // after every episode (a progress line)
};

struct EvalResult {
  ScenarioMetrics summary;  // over `episodes`
  std::vector<EpisodeMetrics> episodes;
  std::vector<EpisodeRecord> records;
  bool interrupted = false;  // stopped by EvalOptions::stop before options.episodes
};

// The env config evaluation uses for a scenario: its scenario, the policy's observation layout
// (max_humans defaults to the scenario's number of humans). Throws std::invalid_argument when the
// scenario has more humans than the policy's max_humans.
EnvConfig eval_env_config(const ScenarioSpec& scenario, const RobotPolicy& policy);

// One episode; fills *record when not null.
EpisodeMetrics run_eval_episode(const EnvConfig& config, const RobotPolicy& policy, uint64_t seed,
                                EpisodeRecord* record);

EvalResult evaluate(const EnvConfig& config, const RobotPolicy& policy, const EvalOptions& options);

// The crowd alone (calibration, docs/calibration.md): the scene of `seed` with its robot moved
// kAbsentRobotDistance away on both axes, outside every neighbour radius, and the humans walked
// to their goals. Fills the human ratios and human-human counts; the robot's fields stay empty.
constexpr double kAbsentRobotDistance = 1.0e4;  // m
EpisodeMetrics run_humans_only_episode(const EnvConfig& config, uint64_t seed);

// Time limit for the humans' walk after the robot's success: the largest of the robot's limit and
// every human's agent_time_limit.
double human_time_limit(const Scene& scene);

}  // namespace sinav

namespace sinav {

class PolicyRunner;

// A learned policy (policy_runner.h) as a RobotPolicy: deterministic actions from the model on the
// env's observation. The observation history is the model's; rows follow the scenario.
RobotPolicy model_robot_policy(std::shared_ptr<PolicyRunner> runner, const std::string& name);

}  // namespace sinav

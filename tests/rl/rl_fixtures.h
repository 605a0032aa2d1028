// The tiny training task and run-directory helpers shared by the learning tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "sinav/config/experiment_config.h"

namespace sinav::rl::test {

// The tiny task: no crowd (one static human far away, so the observation has a real row
// carrying o_0), the goal 3 m ahead-left, the robot starting sideways.
inline ExperimentConfig tiny_config() {
  AgentParams robot;
  robot.start = {0.0, 0.0};
  robot.goal = {3.0, 0.0};
  robot.start_heading = 1.2;
  AgentParams human;
  human.start = human.goal = {-20.0, -20.0};
  human.policy = HumanPolicy::kStatic;
  ExperimentConfig c;
  c.env.scenario.name = "tiny";
  c.env.scenario.kind = FileScenario{"tiny", {robot, human}, 0.0};
  c.env.observation.history = 0;
  c.env.observation.max_humans = 1;
  c.policy.policy_layers = {64, 64};
  c.policy.value_layers = {64, 64};
  c.ppo.n_steps = 512;
  c.train.num_envs = 8;
  c.train.threads = 1;
  c.train.seed = 1;
  c.train.checkpoint_every = 1024;
  c.train.total_steps = 2048;
  return c;
}

inline std::string fresh_dir(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::path(::testing::TempDir()) / ("sinav_rl_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

// The whole file as bytes ("" when it cannot be read).
inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace sinav::rl::test

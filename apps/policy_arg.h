// Turns a --policy argument (orca | straight | MODEL.pt) into a RobotPolicy.
#pragma once

#include <string>

#include "sinav/evaluate.h"

namespace sinav::cli {

// Throws UsageError for an unknown name, std::runtime_error for a bad model file.
RobotPolicy load_robot_policy(const std::string& arg);

// For a model: checks that the env's observation layout and kinematics fit it (runtime_error
// naming what differs). No-op for the baselines.
void check_policy_fits(const std::string& arg, const EnvConfig& config);

}  // namespace sinav::cli

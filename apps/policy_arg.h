// Turns a --policy argument (orca | straight | MODEL.pt) into a RobotPolicy.
#pragma once

#include <string>

#include "sinav/eval/evaluate.h"

namespace sinav::cli {

// Throws UsageError for an unknown name, std::runtime_error for a bad model file. inference:
// how a model file acts, "fused" or "torchscript" (rl/policy_file.h); baselines ignore it.
RobotPolicy load_robot_policy(const std::string& arg, const std::string& inference = "fused");

}  // namespace sinav::cli

// The allowed range of every experiment-config value. Shared by the validate() functions
// (config_validate.cc) and the strict YAML reader (src/io/config_yaml.cc), so a value the reader
// accepts is one validate() accepts and both name the same range. Private to the library; the
// table of keys, defaults and ranges for users is docs/configs.md.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace sinav::config_ranges {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPositive = std::numeric_limits<double>::min();  // smallest normal: "> 0"
constexpr int64_t kInt64Max = std::numeric_limits<int64_t>::max();

struct Real {
  double lo, hi;
  const char* allowed;
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};

struct Int {
  int64_t lo, hi;
  bool contains(int64_t v) const { return v >= lo && v <= hi; }
  std::string allowed() const {
    return hi == kInt64Max ? ">= " + std::to_string(lo)
                           : std::to_string(lo) + " to " + std::to_string(hi);
  }
};

// scenario
constexpr Int kHumans{1, 4096};
constexpr Real kHumanVPref{kPositive, 10.0, "(0, 10] m/s"};
constexpr Real kCooperation{0.0, 1.0, "[0, 1]"};
constexpr Real kRProx{0.0, 10.0, "[0, 10] m"};
constexpr Real kAgentRadius{kPositive, 10.0, "(0, 10] m"};
constexpr Real kRobotVPref{kPositive, 10.0, "(0, 10] m/s"};
constexpr Real kCircleRadius{kPositive, 1000.0, "(0, 1000] m"};
constexpr Real kGoalNoise{0.0, 100.0, "[0, 100] m"};
constexpr Real kMinGoalDistance{0.0, 2000.0, "[0, 2000] m"};
constexpr Real kMinSeparation{0.0, 100.0, "[0, 100] m"};
constexpr Real kSquareWidth{kPositive, 1000.0, "(0, 1000] m"};

// observation
constexpr Int kHistory{0, 1000};
constexpr Int kMaxHumans{1, 4096};

// reward
constexpr Real kRewardWeight{0.0, kInf, ">= 0"};
constexpr Real kRSi{kPositive, kInf, "> 0 m"};
constexpr Real kRobotRProx{0.0, kInf, ">= 0 m"};

// policy
constexpr Int kLayerWidth{1, 65536};
constexpr Int kNumLayers{1, 16};
constexpr Real kLogStdInit{-20.0, 2.0, "[-20, 2]"};

// ppo
constexpr Real kLearningRate{kPositive, 1.0, "(0, 1]"};
constexpr Int kNSteps{1, int64_t{1} << 30};
constexpr Int kBatchSize{1, int64_t{1} << 30};
constexpr Int kNEpochs{1, 1000};
constexpr Real kUnit{0.0, 1.0, "[0, 1]"};  // gamma, gae_lambda
constexpr Real kClipRange{kPositive, 10.0, "(0, 10]"};
constexpr Real kLossCoef{0.0, 1000.0, "[0, 1000]"};  // vf_coef, ent_coef
constexpr Real kMaxGradNorm{kPositive, kInf, "> 0"};

// train
constexpr Int kTotalSteps{1, int64_t{1} << 50};
constexpr Int kNumEnvs{1, 4096};
constexpr Int kThreads{1, 1024};
constexpr Int kCheckpointEvery{1, int64_t{1} << 50};
constexpr Int kRewardWarmupSteps{0, int64_t{1} << 50};

}  // namespace sinav::config_ranges

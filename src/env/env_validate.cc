// validate() of the environment's config structs: every field in the range its field table
// gives (env/env_fields.h) plus the checks that span fields. Errors name the value by its config key
// path ("reward.r_si"), the same path the YAML file uses, so a message means the same thing
// whether the config came from a file or from code.
#include <sstream>
#include <stdexcept>
#include <variant>

#include "sinav/env/env_fields.h"

namespace sinav {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + " " + what);
}

constexpr IntRange kHumans{1, kMaxHumans};

void check_humans(int humans) {
  if (!kHumans.contains(humans)) {
    fail("scenario.humans", "= " + std::to_string(humans) + " is out of range (allowed: " +
                                kHumans.allowed() + ")");
  }
}

void validate_scenario(const ScenarioSpec& spec) {
  check_fields(spec, "scenario");
  if (const auto* c = find_kind<CircleCrossing>(spec)) {
    check_humans(c->num_humans);
    if (c->goals == CircleGoals::kUniform && c->min_goal_distance > 2.0 * c->radius) {
      std::ostringstream v;
      v << "= " << c->min_goal_distance << " is longer than the circle's diameter (allowed: <= 2 "
        << "scenario.circle_radius = " << 2.0 * c->radius << " m)";
      fail("scenario.min_goal_distance", v.str());
    }
  } else if (const auto* q = find_kind<SquareCrossing>(spec)) {
    check_humans(q->num_humans);
  } else if (const auto* f = std::get_if<FileScenario>(&spec.kind)) {
    if (f->agents.empty()) fail("scenario.name", "= " + f->path + ": the scene has no robot");
  }
  spec.sim.validate();
}

}  // namespace

void ObservationConfig::validate() const { check_fields(*this, "observation"); }

void RewardWeights::validate() const {
  RewardModel model = RewardModel::kSociallyIntegrated;
  RewardWeights w = *this;
  RangeCheck check("reward");
  for_each_reward_field(model, w, check);
}

void EnvConfig::validate() const {
  validate_scenario(scenario);
  observation.validate();
  RewardModel model = reward_model;
  RewardWeights w = reward;
  RangeCheck check("reward");
  for_each_reward_field(model, w, check);
  EnvConfig env = *this;
  RangeCheck env_check("env");
  for_each_env_field(env, env_check);
}

}  // namespace sinav

#include "policy_arg.h"

#include <filesystem>
#include <map>
#include <memory>

#include "commands.h"
#include "sinav/eval/shielded_policy.h"
#include "sinav/rl/policy_file.h"

namespace sinav::cli {
namespace {

bool is_baseline(const std::string& arg) { return baseline_policy_names().contains(arg); }

#ifdef SINAV_WITH_TORCH
// Models are loaded once per process and shared by every scenario evaluated.
std::shared_ptr<PolicyRunner> runner_for(const std::string& path, const std::string& inference) {
  static std::map<std::pair<std::string, std::string>, std::shared_ptr<PolicyRunner>> cache;
  const PolicyInference how = policy_inference_names().parse(inference);
  auto it = cache.find({path, inference});
  if (it == cache.end()) {
    it = cache.emplace(std::pair{path, inference}, load_policy_runner(path, how)).first;
  }
  return it->second;
}
#endif

// `arg` as a policy: a baseline's name or a model file.
RobotPolicy robot_policy(const std::string& arg, const std::string& inference) {
  if (is_baseline(arg)) return baseline_robot_policy(baseline_policy_names().parse(arg));
  if (arg.size() < 3 || arg.compare(arg.size() - 3, 3, ".pt") != 0) {
    throw UsageError(unknown_name_message("policy", arg, baseline_policy_names().names(),
                                          ", or a MODEL.pt file"));
  }
  std::error_code ec;
  if (std::filesystem::is_directory(arg, ec)) {
    throw std::runtime_error("policy model " + arg + " is a directory, not a model file");
  }
#ifdef SINAV_WITH_TORCH
  return model_robot_policy(runner_for(arg, inference), arg);
#else
  (void)inference;
  throw std::runtime_error("cannot load " + arg + ": this sinav was built without libtorch");
#endif
}

}  // namespace

void add_policy_options(CLI::App* sub, PolicyArgs* args) {
  sub->add_option("--policy", args->policy,
                  join_names(baseline_policy_names().names()) + ", or a trained MODEL.pt")
      ->capture_default_str();
  sub->add_flag("--shield", args->shield,
                "veto actions that a constant-velocity prediction says lead into someone within "
                "2 s (docs/recorded.md)");
  sub->add_option("--inference", args->inference,
                  "how a MODEL.pt computes its actions: fused (src/nn, as in training) or "
                  "torchscript (libtorch, the reference); docs/ppo.md")
      ->check(CLI::IsMember(policy_inference_names().names()))
      ->capture_default_str();
}

void check_planners_apply(const std::string& flag, const std::string& policy, bool shield,
                          const ScenarioSpec& spec) {
  const bool baseline = is_baseline(policy);
  const BaselinePolicy b = baseline ? baseline_policy_names().parse(policy) : BaselinePolicy::kOrca;
  const bool oracle =
      baseline && (b == BaselinePolicy::kOracle || b == BaselinePolicy::kOracleSeen);
  const bool plans = oracle || (baseline && b == BaselinePolicy::kPredictive);
  try {
    if (oracle) {
      std::string part;
      const ScenePeople people = scenario_people(spec, &part);
      check_oracle_applies(spec.sim.kinematics, people,
                           part == spec.name ? "scenario '" + part + "'"
                                             : "part '" + part + "' of '" + spec.name + "'");
    }
    if (plans || shield) check_plan_step(scenario_robot_v_pref(spec), spec.sim.dt);
  } catch (const std::invalid_argument& e) {
    // The world's keys are typed with --set: say how.
    const bool unicycle = oracle && spec.sim.kinematics != Kinematics::kHolonomic;
    throw UsageError((plans ? flag + " " + policy : std::string("--shield")) + ": " + e.what() +
                     (unicycle ? " (--set sim.kinematics=holonomic)" : ""));
  }
}

RobotPolicy load_robot_policy(const PolicyArgs& args) {
  const RobotPolicy policy = robot_policy(args.policy, args.inference);
  return args.shield ? shielded_policy(policy) : policy;
}

}  // namespace sinav::cli

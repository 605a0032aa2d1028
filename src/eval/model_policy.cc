// Adapts a loaded model (the PolicyRunner interface of env/policy_runner.h; rl implements it
// with libtorch) to the evaluator's RobotPolicy. The evaluator sees the interface only.
#include "sinav/env/policy_runner.h"
#include "sinav/eval/evaluate.h"

namespace sinav {

RobotPolicy model_robot_policy(std::shared_ptr<PolicyRunner> runner, const std::string& name) {
  RobotPolicy p;
  p.name = name;
  p.observation = runner->info().observation;
  p.observation.max_humans = 0;  // the LSTM reads any number of rows
  p.check_fits = [runner](const EnvConfig& config) {
    runner->check_compatible(config.observation, config.scenario.sim.kinematics);
  };
  p.act = [runner](const Env& env, const float* obs, const float* mask, float* action) {
    runner->act(obs, mask, 1, env.max_humans(), action);
  };
  return p;
}

}  // namespace sinav

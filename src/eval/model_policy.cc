// Adapts a loaded model (PolicyRunner, implemented with libtorch in src/rl) to the evaluator's
// RobotPolicy. Only the torch-free interface is used here.
#include "sinav/evaluate.h"
#include "sinav/policy_runner.h"

namespace sinav {

RobotPolicy model_robot_policy(std::shared_ptr<PolicyRunner> runner, const std::string& name) {
  RobotPolicy p;
  p.name = name;
  p.observation = runner->info().observation();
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

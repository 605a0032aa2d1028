#include "sinav/eval/shielded_policy.h"

#include <utility>

namespace sinav {

RobotPolicy shielded_policy(RobotPolicy inner, double policy_hold_seconds) {
  RobotPolicy p = inner;
  p.name = inner.name + "+shield";
  p.act = [inner = std::move(inner), policy_hold_seconds](const Env& env, const float* obs,
                                                          const float* mask, float* action) {
    inner.act(env, obs, mask, action);
    Vec2 replacement;
    if (shield_veto(env.scene(), env.world(), {action[0], action[1]}, policy_hold_seconds,
                    &replacement)) {
      action[0] = static_cast<float>(replacement.x);
      action[1] = static_cast<float>(replacement.y);
    }
  };
  return p;
}

}  // namespace sinav

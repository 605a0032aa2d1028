// The safety shield (plan/safety_shield.h) around a robot policy, for evaluation: `sinav eval
// --shield`, `sinav render --shield`, Python's evaluate(shield=True) and reproduce's shielded rows.
#pragma once

#include "sinav/eval/evaluate.h"
#include "sinav/plan/safety_shield.h"

namespace sinav {

// `inner` with the shield; its name gets "+shield".
RobotPolicy shielded_policy(RobotPolicy inner,
                            double policy_hold_seconds = kShieldPolicyHoldSeconds);

}  // namespace sinav

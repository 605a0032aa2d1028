// A safety shield for any robot policy (docs/recorded.md): the policy's action is kept when the
// robot, after it and then holding some action of a fixed fan, stays clear of the people
// predicted at constant velocity for the next kPredictHorizon seconds (the predictive robot's
// clearance, sim/oracle.h); otherwise the shield takes the fan's action closest to the policy's
// that does, or, when none does, the one that stays clear longest.
// The shield does not learn and does not know personal spaces; it only vetoes.
#pragma once

#include "sinav/eval/evaluate.h"

namespace sinav {

// `inner` with the shield; its name gets "+shield".
RobotPolicy shielded_policy(RobotPolicy inner);

}  // namespace sinav

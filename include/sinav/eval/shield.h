// A safety shield for any robot policy (docs/recorded.md): the policy's action is kept when the
// robot, after it and then holding some action of a fixed fan, stays clear of the people
// predicted at constant velocity for the next kPredictHorizon seconds (the predictive robot's
// clearance, sim/oracle.h); otherwise the shield takes the predictive robot's next move (its
// plan to the goal through the predicted people; a unicycle turns toward it).
// The shield does not learn and does not know personal spaces; it acts only when it vetoes.
#pragma once

#include "sinav/eval/evaluate.h"

namespace sinav {

// `inner` with the shield; its name gets "+shield".
RobotPolicy shielded_policy(RobotPolicy inner);

}  // namespace sinav

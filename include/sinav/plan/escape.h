// The planners' one escape (docs/recorded.md): when the robot cannot do what it would (the safety
// shield's replacement move, which a unicycle may not be able to follow clear of the people; the
// predictive robot hemmed in on every side), it takes the action of a fixed fan that stays clear
// of the people foreseen at constant velocity the longest. The fan is every combination of 5
// speeds and 9 turns of the action box (the unicycle's; for the holonomic robot the same grid is a
// set of velocities), the stop included.
#pragma once

#include <cstdint>
#include <vector>

#include "sinav/sim/world.h"

namespace sinav {

// s: how far ahead an escape, and the shield's veto test (plan/safety_shield.h), foresee people.
constexpr double kEscapeHorizon = 2.0;

// The people present now, foreseen at their current velocity with the predictive robot's growing
// clearance (plan/prediction.h): per step ahead (1..steps), where each one is and the distance the
// robot's centre must keep from it.
struct Foresight {
  int steps = 0;
  std::vector<std::vector<Vec2>> at;      // [step - 1][person]
  std::vector<std::vector<double>> keep;  // m
};
// Adds what it cost (people times steps, in operations) to *work.
Foresight foresee(const Scene& scene, const World& world, double horizon_seconds, int64_t* work);

// The fan's actions, in the env's action box.
const std::vector<Vec2>& escape_fan();

// The most steps of the foresight the robot stays clear, holding `first` for `hold` steps (at
// least one) and then the fan's best action (f.steps: clear for the whole horizon). Adds the
// foreseen positions it may test to *work.
int most_clear_steps(const Scene& scene, const World& world, const Foresight& f, Vec2 first,
                     int hold, int64_t* work);

// The escape from `preferred` (an action, held one step): `preferred` itself if it stays clear
// for the whole horizon, else the fan's action that stays clear longest, when longer than
// `preferred` does, the closest to `preferred` among equals.
Vec2 escape_action(const Scene& scene, const World& world, const Foresight& f, Vec2 preferred,
                   int64_t* work);

}  // namespace sinav

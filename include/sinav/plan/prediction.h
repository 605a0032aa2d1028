// How the planning robots and the safety shield know the people around the robot (docs/
// recorded.md): a recorded person where its track says (the oracles), or a person present now
// foreseen at its current velocity, with a clearance that grows with how far ahead it is
// foreseen (the predictive robot and the shield).
#pragma once

#include <cstdint>

#include "sinav/plan/crossing_search.h"
#include "sinav/sim/world.h"

namespace sinav {

// s: how far ahead the predictive robot's plan searches among the predicted people (nobody is
// foreseen beyond it; the plan goes straight on from there).
constexpr double kPredictHorizon = 3.0;
// m/s: the clearance kept from a predicted person grows by this with how far ahead it is
// predicted, beyond kPlanClearance.
constexpr double kPredictClearanceGrowth = 0.25;
// m/s: a recorded person at the step it appears has not been seen moving (its velocity is zero
// until its first step in the scene): it is predicted where it stands, its clearance growing by
// this much more, a walker who may go any way (ETH/UCY's people walk at 1.1-1.5 m/s).
constexpr double kUnseenWalkerSpeed = 1.3;

// kPredictHorizon in steps of the scene's dt.
int64_t predict_horizon_steps(const Scene& scene);

// Person i as foreseen `ahead` steps (1..predict_horizon_steps) after the world's step: at its
// current velocity, with kPlanClearance + growth * the time ahead to keep beyond touching
// (+ kUnseenWalkerSpeed * the time ahead for a recorded person who appears at this step). False
// when i is not in the scene now or `ahead` lies beyond the horizon.
bool predict_person(const Scene& scene, const World& world, int i, int64_t ahead, double growth,
                    Vec2* at, double* clearance);

// The people present in `world` as predict_person foresees them, for search_crossing.
PersonAt predicted_people(const Scene& scene, const World& world, double growth);

// Where recorded person i is at `step`, if it is present then, with kPlanClearance: what the
// oracles know.
bool recorded_person_at(const Scene& scene, int i, int64_t step, Vec2* at, double* clearance);

}  // namespace sinav

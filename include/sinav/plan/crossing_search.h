// The planners' one search (plan/planners.h, docs/recorded.md): the earliest collision-free
// crossing to the goal, as a reachability sweep over space-time. The robot's positions are the
// cells of a grid (kPlanCell) aligned with the line from where it plans to its goal, in a band
// around it; each step it moves to any cell within v_pref * dt (holonomic), never to a cell closer
// than the robot's and a person's radii plus the person's clearance to that person at that step.
// The first step at which a cell within the goal tolerance is reachable is the arrival; the path
// back is the plan. The band ends where the robot can get to in the steps searched, so a search
// to a short horizon costs the same for a goal 10 m or 100 km away.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "sinav/base/math.h"
#include "sinav/sim/world.h"

namespace sinav {

constexpr double kPlanCell = 0.05;       // m, grid spacing
constexpr double kPlanClearance = 0.02;  // m, kept beyond touching (float drift, the sim's <= 0)
constexpr double kPlanBehind = 2.0;      // m, the band reaches this far behind the start,
constexpr double kPlanBeyond = 2.0;      // m, beyond the goal,
constexpr double kPlanHalfWidth = 4.0;   // m, and to either side of the line
// The grid moves the robot fewer than this many cells a step (v_pref * dt < 3.2 m).
constexpr int kMaxPlanStepCells = 64;

// Throws std::invalid_argument naming the keys when a robot of v_pref (m/s) moves
// kMaxPlanStepCells cells or more in a step of dt.
void check_plan_step(double v_pref, double dt);

// A robot's plan: where it will be at each step.
struct RobotPlan {
  int64_t first_step = 0;       // the step positions[0] belongs to
  std::vector<Vec2> positions;  // m, per step from first_step (where the robot planned from)
  bool arrives = false;         // whether the last position is at the goal
  // What the search cost, counted in operations: 64-cell words combined or scanned, people and
  // rows placed, cells and positions visited (the planners' property test bounds it per step).
  int64_t work = 0;
};

// Where person i is (or is foreseen to be) at a step, and the clearance to keep from it beyond
// touching; false: nobody to avoid there.
using PersonAt = std::function<bool(int i, int64_t step, Vec2* at, double* clearance)>;

// The plan from `from` at from_step among the people where person_at says. After `known_until`
// nobody is known: the search stops there and the plan goes on in a straight line at v_pref from
// the reachable cell that reaches the goal first (the closer on a tie), if within the time limit.
// No arrival: the path to the reachable cell of the last step reached that is closest to the goal
// (the band's cells are all hemmed in after it).
RobotPlan search_crossing(const Scene& scene, Vec2 from, int64_t from_step,
                          const PersonAt& person_at, int64_t known_until);

}  // namespace sinav

#include "sinav/plan/planners.h"

#include <limits>
#include <utility>

#include "sinav/plan/escape.h"
#include "sinav/plan/prediction.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

// Who a scene's people are, for the oracles' check.
ScenePeople people_of(const Scene& scene) {
  if (scene.num_humans() == 0) return ScenePeople::kNobody;
  if (scene.tracks.empty()) return ScenePeople::kSimulated;
  for (int i = 1; i < scene.num_agents(); ++i) {
    if (scene.agents[i].policy != HumanPolicy::kReplay) return ScenePeople::kReactive;
  }
  return ScenePeople::kReplayed;
}

void check_oracle_scene(const Scene& scene) {
  check_oracle_applies(scene.config.kinematics, people_of(scene), "scene '" + scene.name + "'");
}

// Full speed away from the person foreseen nearest a step ahead (surface distance); at the goal
// when nobody is.
Vec2 away_from_nearest(const Scene& scene, const World& world, int64_t* work) {
  const Vec2 pos = world.pos[0];
  double nearest = std::numeric_limits<double>::infinity();
  Vec2 from = pos;
  for (int i = 1; i < scene.num_agents(); ++i) {
    Vec2 at;
    double clearance = 0.0;
    if (!predict_person(scene, world, i, 1, 0.0, &at, &clearance)) continue;
    const double gap = norm(at - pos) - scene.agents[i].radius;
    if (gap < nearest) {
      nearest = gap;
      from = at;
    }
  }
  *work += scene.num_agents();
  const Vec2 away = pos - from;
  if (norm(away) <= 0.0) return preferred_velocity(scene, world, 0);
  return away * (scene.agents[0].v_pref / norm(away));
}

// Hemmed in on every side: the escape from backing away from the nearest person, as the plan's
// one move.
void escape_hemmed_in(const Scene& scene, const World& world, RobotPlan* plan) {
  const Foresight f = foresee(scene, world, kEscapeHorizon, &plan->work);
  const Vec2 away = action_toward(scene, world, away_from_nearest(scene, world, &plan->work));
  const Vec2 action = escape_action(scene, world, f, away, &plan->work);
  const RobotMotion move = robot_motion_from_action(scene, world, action);
  plan->positions.push_back(world.pos[0] + move.velocity * scene.config.dt);
}

}  // namespace

void check_oracle_applies(Kinematics kinematics, ScenePeople people, const std::string& where) {
  // The oracle plans once and follows its plan without replanning: only the holonomic robot can
  // follow its sharp turns exactly.
  if (kinematics != Kinematics::kHolonomic) {
    throw std::invalid_argument(
        "the oracle robots (oracle, oracle_seen) move holonomically: evaluate them with "
        "sim.kinematics=holonomic");
  }
  if (people == ScenePeople::kReplayed) return;
  const char* why = people == ScenePeople::kNobody ? " has nobody in it"
                    : people == ScenePeople::kSimulated
                        ? " holds simulated people, not recorded ones"
                        : " holds people who react to the robot";
  throw std::invalid_argument(
      "the oracle robots (oracle, oracle_seen) plan among recorded people who replay their "
      "tracks (eth, hotel, univ, zara1, zara2); " +
      where + why);
}

RobotPlan plan_oracle(const Scene& scene) {
  check_oracle_scene(scene);
  return search_crossing(
      scene, scene.agents[0].start, 0,
      [&](int i, int64_t step, Vec2* at, double* clearance) {
        return recorded_person_at(scene, i, step, at, clearance);
      },
      std::numeric_limits<int64_t>::max());
}

bool someone_appeared(const Scene& scene, int64_t after, int64_t until) {
  for (size_t i = 1; i < scene.tracks.size(); ++i) {
    const int64_t first = scene.tracks[i].first_step;
    if (first > after && first <= until) return true;
  }
  return false;
}

RobotPlan plan_oracle_seen(const Scene& scene, const World& world) {
  check_oracle_scene(scene);
  const int64_t now = world.step;
  return search_crossing(
      scene, world.pos[0], now,
      [&](int i, int64_t step, Vec2* at, double* clearance) {
        return scene.tracks[i].first_step <= now &&
               recorded_person_at(scene, i, step, at, clearance);
      },
      std::numeric_limits<int64_t>::max());
}

RobotPlan plan_predictive(const Scene& scene, const World& world) {
  auto plan_with = [&](double growth) {
    return search_crossing(scene, world.pos[0], world.step, predicted_people(scene, world, growth),
                           world.step + predict_horizon_steps(scene));
  };
  // With the wide clearance no way to the goal stays clear of the predicted people: the narrow
  // one, if it finds a way or stays clear longer (a plan ends where it is hemmed in).
  RobotPlan plan = plan_with(kPredictClearanceGrowth);
  if (!plan.arrives) {
    RobotPlan narrow = plan_with(0.0);
    narrow.work += plan.work;
    if (narrow.arrives || narrow.positions.size() > plan.positions.size()) {
      plan = std::move(narrow);
    } else {
      plan.work = narrow.work;
    }
  }
  if (plan.positions.size() <= 1) escape_hemmed_in(scene, world, &plan);
  return plan;
}

Vec2 plan_desired_velocity(const RobotPlan& plan, const Scene& scene, const World& world) {
  const int64_t next = world.step + 1 - plan.first_step;
  if (next < 1 || next >= static_cast<int64_t>(plan.positions.size())) return {};
  return (plan.positions[next] - world.pos[0]) / scene.config.dt;
}

}  // namespace sinav

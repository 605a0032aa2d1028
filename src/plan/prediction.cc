#include "sinav/plan/prediction.h"

#include <cmath>

namespace sinav {

int64_t predict_horizon_steps(const Scene& scene) {
  return static_cast<int64_t>(std::lround(kPredictHorizon / scene.config.dt));
}

bool predict_person(const Scene& scene, const World& world, int i, int64_t ahead, double growth,
                    Vec2* at, double* clearance) {
  if (!agent_present(scene, world.step, i) || ahead > predict_horizon_steps(scene)) return false;
  const double seconds = static_cast<double>(ahead) * scene.config.dt;
  *at = world.pos[i] + world.vel[i] * seconds;
  *clearance = kPlanClearance + growth * seconds;
  if (is_recorded(scene, i) && world.step == scene.tracks[i].first_step) {
    *clearance += kUnseenWalkerSpeed * seconds;
  }
  return true;
}

PersonAt predicted_people(const Scene& scene, const World& world, double growth) {
  return [&scene, &world, growth](int i, int64_t step, Vec2* at, double* clearance) {
    return predict_person(scene, world, i, step - world.step, growth, at, clearance);
  };
}

bool recorded_person_at(const Scene& scene, int i, int64_t step, Vec2* at, double* clearance) {
  if (!agent_present(scene, step, i)) return false;
  const Track& t = scene.tracks[i];
  *at = t.pos[step - t.first_step];
  *clearance = kPlanClearance;
  return true;
}

}  // namespace sinav

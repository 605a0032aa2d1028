// libFuzzer target: the scene-file reader; a scene that reads is also simulated for a few steps
// (positions within the coordinate limit, finite speeds), so ORCA sees whatever a file can hold.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sinav/io/scenario_yaml.h"
#include "sinav/sim/sim.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sinav::Scene scene;
  try {
    scene = sinav::parse_scene_yaml(text, "fuzz.yaml");
    scene.config.validate();
  } catch (const std::invalid_argument&) {
    return 0;
  }
  if (scene.num_humans() > 64) return 0;  // keep each input fast
  sinav::World world = sinav::initial_world(scene);
  sinav::SimWorkspace ws;
  for (int t = 0; t < 5; ++t) sinav::step_world(scene, world, sinav::RobotMotion{}, ws);
  return 0;
}

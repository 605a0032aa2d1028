// libFuzzer target: a recording as the CLI meets it, through SINAV_DATA_DIR (io/eth_ucy.h). The
// input replaces eth_ucy/biwi_hotel.txt of a data directory of its own; its first byte picks
// `hotel` or `hotel_reactive` and the walks beyond the view. The scene reads or throws
// std::runtime_error naming the file (its contents: exit 1); one that reads gives episodes (or
// the error saying why none was found) that the predictive robot and the shield step through.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "sinav/env/scenario.h"
#include "sinav/io/eth_ucy.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/plan/baseline_driver.h"
#include "sinav/plan/safety_shield.h"
#include "sinav/sim/robot.h"

namespace {

// The data directory, made once per process.
const std::string& data_file() {
  static const std::string file = [] {
    char dir[] = "/tmp/sinav_fuzz_recording_XXXXXX";
    if (::mkdtemp(dir) == nullptr) __builtin_trap();
    std::filesystem::create_directories(std::string(dir) + "/eth_ucy");
    ::setenv("SINAV_DATA_DIR", dir, 1);
    return std::string(dir) + "/eth_ucy/biwi_hotel.txt";
  }();
  return file;
}

bool names(const std::exception& e, const std::string& what) {
  return std::string(e.what()).find(what) != std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const bool reactive = (data[0] & 1) != 0;
  const double walks = (data[0] & 2) != 0 ? 3.0 : 0.0;
  std::ofstream(data_file(), std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  const std::string name = reactive ? "hotel_reactive" : "hotel";
  sinav::ScenarioSpec spec;
  try {
    spec = sinav::named_scenario(name);
    sinav::set_walks_beyond_view(spec, walks);
  } catch (const std::runtime_error& e) {
    if (!names(e, "biwi_hotel.txt")) __builtin_trap();  // the file is named
    return 0;
  }
  for (uint64_t seed = 0; seed < 2; ++seed) {
    sinav::Scene scene;
    try {
      scene = sinav::make_scene(spec, seed);
    } catch (const std::runtime_error& e) {
      if (!names(e, name + ": no episode found")) __builtin_trap();
      return 0;
    }
    sinav::World world = sinav::initial_world(scene);
    sinav::SimWorkspace ws;
    sinav::BaselineDriver predictive(sinav::BaselinePolicy::kPredictive);
    for (int t = 0; t < 3; ++t) {
      const sinav::Vec2 v = predictive.desired_velocity(scene, world);
      sinav::Vec2 a = sinav::action_toward(scene, world, v), replacement;
      if (sinav::shield_veto(scene, world, a, sinav::kShieldPolicyHoldSeconds, &replacement)) {
        a = replacement;
      }
      if (!sinav::is_finite(a)) __builtin_trap();
      sinav::step_world(scene, world, sinav::robot_motion_from_action(scene, world, a), ws);
    }
  }
  return 0;
}

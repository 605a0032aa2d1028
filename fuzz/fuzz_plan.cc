// libFuzzer target: the calibration-plan reader, which shares the strict reader (io/yaml_strict)
// with the sweep plans. Any input must give a plan or a std::invalid_argument naming what is
// wrong: yaml-cpp's own exceptions (a missing key's "invalid node", a bad conversion) escaping
// it are bugs, and so is anything else thrown.
#include <yaml-cpp/exceptions.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "sinav/io/calibration_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sinav::CalibrationPlan plan = sinav::parse_calibration_plan(text, "fuzz.yaml");
    if (plan.worlds.empty() || plan.episodes < 1) __builtin_trap();  // the reader's own rules
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

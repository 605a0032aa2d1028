// libFuzzer target: the experiment-config reader (strict YAML -> ExperimentConfig). Any input
// must give a config or a std::invalid_argument, never a crash, a hang or a sanitizer report.
#include <yaml-cpp/exceptions.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "sinav/io/config_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sinav::ExperimentConfig c = sinav::parse_experiment_config(text, "fuzz.yaml");
    // What was read is written back and reads the same (the writer's shortest round trip).
    const std::string yaml = sinav::experiment_config_to_yaml(c);
    const sinav::ExperimentConfig again = sinav::parse_experiment_config(yaml, "again.yaml");
    if (sinav::experiment_config_to_yaml(again) != yaml) __builtin_trap();
  } catch (const std::invalid_argument&) {
  } catch (const YAML::Exception&) {
    __builtin_trap();  // yaml-cpp's own error escaped the strict reader (no file:line:key)
  } catch (const std::runtime_error&) {  // e.g. a scene file named in scenario.name is missing
  }
  return 0;
}

// libFuzzer target: `--set key.path=value` overrides. The input is split at newlines into
// overrides applied to the default config (the train flags take the same path).
#include <yaml-cpp/exceptions.h>

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sinav/io/config_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> overrides;
  for (std::string line; std::getline(in, line) && overrides.size() < 16;) {
    overrides.push_back(line);
  }
  try {
    (void)sinav::parse_experiment_config("", "defaults", overrides);
  } catch (const std::invalid_argument&) {
  } catch (const YAML::Exception&) {
    __builtin_trap();  // yaml-cpp's own error escaped the strict reader (no file:line:key)
  } catch (const std::runtime_error&) {  // a scene file that does not exist
  }
  return 0;
}

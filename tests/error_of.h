// Error-message assertions shared by the config, scene and plan tests: they check the exact
// words a user reads.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace sinav::test {

// The message of the std::invalid_argument that `f` throws ("" if it throws none).
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace sinav::test

// Error-message assertions shared by the config, scene and plan tests: they check the exact
// words a user reads.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace sinav::test {

// The message of the E (std::invalid_argument: what was typed or a file's key; std::runtime_error:
// a file's contents) that `f` throws ("" if it throws none).
template <class E = std::invalid_argument>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace sinav::test

// libFuzzer target: the ETH/UCY reader (io/eth_ucy.h). Any input is a recording or a
// std::invalid_argument naming a line; a recording's tracks are contiguous and finite.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sinav/io/eth_ucy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sinav::Recording r = sinav::parse_eth_ucy(text, "fuzz.txt");
    if (r.people.empty()) __builtin_trap();
    for (const sinav::RecordedPerson& p : r.people) {
      if (p.points.empty()) __builtin_trap();
      for (const sinav::Vec2& q : p.points) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) __builtin_trap();
      }
      const sinav::Vec2 mid =
          sinav::recorded_position(r, p, 0.5 * (r.first_time(p) + r.last_time(p)));
      if (!std::isfinite(mid.x) || !std::isfinite(mid.y)) __builtin_trap();
    }
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("fuzz.txt:", 0) != 0) __builtin_trap();
  }
  return 0;
}

// libFuzzer target: the sweep-plan reader. Any input gives a plan or a std::invalid_argument
// naming what is wrong; a plan's every cell lies in its own directory under the plan's `out`
// (a variant named ".." once mapped two cells to one directory).
#include <yaml-cpp/exceptions.h>

#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

#include "sinav/io/sweep_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sinav::SweepPlan plan = sinav::parse_sweep_plan(text, "fuzz/plan.yaml");
    if (plan.num_cells() < 1) __builtin_trap();
    std::set<std::string> dirs;
    const int64_t n = plan.num_cells() < 64 ? plan.num_cells() : 64;
    for (int64_t i = 0; i < n; ++i) {
      const sinav::SweepCell c = plan.cell(i);
      if (c.run_dir.compare(0, plan.out.size(), plan.out) != 0) __builtin_trap();
      if (c.run_dir.find("/../") != std::string::npos) __builtin_trap();
      if (!dirs.insert(c.run_dir).second) __builtin_trap();  // two cells, one directory
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

#include "sinav/orca.h"

#include <gtest/gtest.h>

namespace sinav {
namespace {

TEST(LinearProgram, UnconstrainedReturnsOptimumInsideDisc) {
  std::vector<OrcaLine> lines;
  Vec2 result;
  EXPECT_EQ(linear_program2(lines, 1.0, {0.3, 0.4}, false, &result), 0u);
  EXPECT_DOUBLE_EQ(result.x, 0.3);
  EXPECT_DOUBLE_EQ(result.y, 0.4);
}

}  // namespace
}  // namespace sinav

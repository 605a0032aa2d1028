#include "sinav/base/convex_hull.h"

#include <gtest/gtest.h>

#include <vector>

namespace sinav {
namespace {

TEST(ConvexHull, KeepsTheCornersCounterClockwise) {
  // A 4 x 2 rectangle's corners, a point on an edge and points inside, in no order.
  const std::vector<Vec2> hull =
      convex_hull({{1, 1}, {4, 2}, {0, 0}, {2, 0}, {4, 0}, {0, 2}, {3, 1.5}, {4, 2}});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], Vec2(0, 0));
  EXPECT_EQ(hull[1], Vec2(4, 0));
  EXPECT_EQ(hull[2], Vec2(4, 2));
  EXPECT_EQ(hull[3], Vec2(0, 2));
  EXPECT_LT(convex_hull({{0, 0}, {1, 1}, {2, 2}}).size(), 3u);  // all on one line
}

TEST(ConvexHull, TellsHowDeepAPointLies) {
  const std::vector<Vec2> square = convex_hull({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 4}});
  EXPECT_NEAR(depth_in_hull(square, {5, 5}), 5.0, 1e-12);
  EXPECT_NEAR(depth_in_hull(square, {9, 2}), 1.0, 1e-12);
  EXPECT_NEAR(depth_in_hull(square, {10, 3}), 0.0, 1e-12);
  EXPECT_NEAR(depth_in_hull(square, {12, 3}), -2.0, 1e-12);
  EXPECT_LT(depth_in_hull(square, {-1, -1}), 0.0);
}

}  // namespace
}  // namespace sinav

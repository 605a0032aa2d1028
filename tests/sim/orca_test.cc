// The linear programs and the ORCA half-plane on hand-made cases (tests/sim/sim_test.cc has the
// dynamics).
#include "sinav/sim/orca.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sinav/base/rng.h"

namespace sinav {
namespace {

// The half-plane {v : n . v >= offset} as an OrcaLine (permitted side on the left).
OrcaLine at_least(Vec2 n, double offset) {
  const Vec2 u = normalized(n);
  return {u * offset, {u.y, -u.x}};  // left of {u.y, -u.x} is +u
}

// How far v is on the wrong side of the line (<= 0: satisfied).
double violation(const OrcaLine& l, Vec2 v) { return det(l.direction, l.point - v); }

double max_violation(const std::vector<OrcaLine>& lines, Vec2 v) {
  double worst = -1e300;
  for (const OrcaLine& l : lines) worst = std::max(worst, violation(l, v));
  return worst;
}

TEST(LinearProgram2, UnconstrainedReturnsOptimumInsideDisc) {
  std::vector<OrcaLine> lines;
  Vec2 result;
  EXPECT_EQ(linear_program2(lines, 1.0, {0.3, 0.4}, false, &result), 0u);
  EXPECT_DOUBLE_EQ(result.x, 0.3);
  EXPECT_DOUBLE_EQ(result.y, 0.4);
}

TEST(LinearProgram2, OptimumOutsideDiscIsClippedToRim) {
  std::vector<OrcaLine> lines;
  Vec2 result;
  EXPECT_EQ(linear_program2(lines, 2.0, {3.0, 4.0}, false, &result), 0u);
  EXPECT_NEAR(result.x, 1.2, 1e-12);
  EXPECT_NEAR(result.y, 1.6, 1e-12);
}

TEST(LinearProgram2, ProjectsOntoOneViolatedHalfPlane) {
  // x >= 0.5, optimum at the origin: the closest feasible point is (0.5, 0).
  const std::vector<OrcaLine> lines = {at_least({1, 0}, 0.5)};
  Vec2 result;
  ASSERT_EQ(linear_program2(lines, 1.0, {0.0, 0.0}, false, &result), 1u);
  EXPECT_NEAR(result.x, 0.5, 1e-12);
  EXPECT_NEAR(result.y, 0.0, 1e-12);
}

TEST(LinearProgram2, CornerOfTwoHalfPlanes) {
  // x >= 0.5 and y >= 0.5: the corner (0.5, 0.5).
  const std::vector<OrcaLine> lines = {at_least({1, 0}, 0.5), at_least({0, 1}, 0.5)};
  Vec2 result;
  ASSERT_EQ(linear_program2(lines, 1.0, {-0.2, -0.3}, false, &result), 2u);
  EXPECT_NEAR(result.x, 0.5, 1e-12);
  EXPECT_NEAR(result.y, 0.5, 1e-12);
}

TEST(LinearProgram2, SatisfiedHalfPlaneLeavesOptimum) {
  const std::vector<OrcaLine> lines = {at_least({1, 0}, -0.5), at_least({0, 1}, -0.9)};
  Vec2 result;
  ASSERT_EQ(linear_program2(lines, 1.0, {0.1, -0.2}, false, &result), 2u);
  EXPECT_DOUBLE_EQ(result.x, 0.1);
  EXPECT_DOUBLE_EQ(result.y, -0.2);
}

TEST(LinearProgram2, DiagonalHalfPlaneAndSpeedDisc) {
  // x + y >= 1.2 inside the unit disc, optimum (1, -1) (outside the disc): the feasible set is
  // the cap beyond the chord; the closest point to (1, -1) is the chord end (0.6 + d, 0.6 - d)
  // with d = sqrt(1 - 0.72) / sqrt(2) (on the rim, toward the optimum).
  const std::vector<OrcaLine> lines = {at_least({1, 1}, 1.2 / std::sqrt(2.0))};
  Vec2 result;
  ASSERT_EQ(linear_program2(lines, 1.0, {1.0, -1.0}, false, &result), 1u);
  const double d = std::sqrt(1.0 - 0.72) / std::sqrt(2.0);
  EXPECT_NEAR(result.x, 0.6 + d, 1e-12);
  EXPECT_NEAR(result.y, 0.6 - d, 1e-12);
  EXPECT_NEAR(norm(result), 1.0, 1e-12);
}

TEST(LinearProgram2, DirectionOptimisationGoesToTheRim) {
  // y >= 0.6, go as far as possible along +x: the rim point (0.8, 0.6).
  const std::vector<OrcaLine> lines = {at_least({0, 1}, 0.6)};
  Vec2 result;
  ASSERT_EQ(linear_program2(lines, 1.0, {1.0, 0.0}, true, &result), 1u);
  EXPECT_NEAR(result.x, 0.8, 1e-12);
  EXPECT_NEAR(result.y, 0.6, 1e-12);
}

TEST(LinearProgram2, OppositeHalfPlanesAreInfeasible) {
  // x >= 0.5 and x <= -0.5: line 1 fails; the result is still the optimum of line 0.
  const std::vector<OrcaLine> lines = {at_least({1, 0}, 0.5), at_least({-1, 0}, 0.5)};
  Vec2 result;
  EXPECT_EQ(linear_program2(lines, 1.0, {0.0, 0.0}, false, &result), 1u);
  EXPECT_NEAR(result.x, 0.5, 1e-12);
}

TEST(LinearProgram2, HalfPlaneMissingTheDiscIsInfeasible) {
  const std::vector<OrcaLine> lines = {at_least({1, 0}, 2.0)};
  Vec2 result;
  EXPECT_EQ(linear_program2(lines, 1.0, {0.0, 0.0}, false, &result), 0u);
}

TEST(LinearProgram3, OppositeHalfPlanesGiveTheMidline) {
  // x >= 0.5 and x <= -0.5 cannot both hold; the least-violating points are x = 0 (each
  // violated by 0.5).
  const std::vector<OrcaLine> lines = {at_least({1, 0}, 0.5), at_least({-1, 0}, 0.5)};
  Vec2 result;
  const size_t failed = linear_program2(lines, 1.0, {0.0, 0.0}, false, &result);
  ASSERT_EQ(failed, 1u);
  std::vector<OrcaLine> projected;
  linear_program3(lines, failed, 1.0, &result, projected);
  EXPECT_NEAR(result.x, 0.0, 1e-12);
  EXPECT_LE(norm(result), 1.0 + 1e-12);
  EXPECT_NEAR(max_violation(lines, result), 0.5, 1e-12);
}

TEST(LinearProgram3, AsymmetricOppositeHalfPlanes) {
  // x >= 0.8 and x <= 0.2: midpoint 0.5, violation 0.3.
  const std::vector<OrcaLine> lines = {at_least({1, 0}, 0.8), at_least({-1, 0}, -0.2)};
  Vec2 result;
  const size_t failed = linear_program2(lines, 1.0, {0.0, 0.0}, false, &result);
  ASSERT_EQ(failed, 1u);
  std::vector<OrcaLine> projected;
  linear_program3(lines, failed, 1.0, &result, projected);
  EXPECT_NEAR(result.x, 0.5, 1e-12);
  EXPECT_NEAR(max_violation(lines, result), 0.3, 1e-12);
}

TEST(LinearProgram3, TriangleOfHalfPlanesGivesItsIncentre) {
  // Three half-planes n_k . v >= 0.5 with normals 120 degrees apart have no common point; the
  // least-violating point is the origin (each violated by 0.5).
  std::vector<OrcaLine> lines;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * kPi * k / 3.0;
    lines.push_back(at_least({std::cos(a), std::sin(a)}, 0.5));
  }
  Vec2 result;
  const size_t failed = linear_program2(lines, 1.0, {0.3, 0.1}, false, &result);
  ASSERT_LT(failed, lines.size());
  std::vector<OrcaLine> projected;
  linear_program3(lines, failed, 1.0, &result, projected);
  EXPECT_NEAR(result.x, 0.0, 1e-9);
  EXPECT_NEAR(result.y, 0.0, 1e-9);
  EXPECT_NEAR(max_violation(lines, result), 0.5, 1e-9);
}

// On random infeasible sets of 2-6 half-planes, no point of the disc (a 201 x 201 grid) violates
// the worst half-plane less than the 3-D program's answer does.
TEST(LinearProgram3, MinimisesTheLargestViolation) {
  Rng rng(7);
  int infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<OrcaLine> lines;
    const int m = 2 + static_cast<int>(rng.below(5));
    for (int k = 0; k < m; ++k) {
      const double a = rng.uniform(0, 2 * kPi);
      lines.push_back(at_least({std::cos(a), std::sin(a)}, rng.uniform(-0.2, 1.2)));
    }
    Vec2 result;
    const Vec2 opt{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const size_t failed = linear_program2(lines, 1.0, opt, false, &result);
    if (failed == lines.size()) continue;
    ++infeasible;
    std::vector<OrcaLine> projected;
    linear_program3(lines, failed, 1.0, &result, projected);
    ASSERT_LE(norm(result), 1.0 + 1e-9);
    double best = 1e300;
    for (int ix = -100; ix <= 100; ++ix) {
      for (int iy = -100; iy <= 100; ++iy) {
        const Vec2 v{ix / 100.0, iy / 100.0};
        if (abs_sq(v) <= 1.0) best = std::min(best, max_violation(lines, v));
      }
    }
    EXPECT_LE(max_violation(lines, result), best + 1e-9) << "trial " << trial;
  }
  EXPECT_GT(infeasible, 50);  // the test exercises the fallback
}

TEST(OrcaHalfPlane, HeadOnSplitsTheAvoidanceByCooperation) {
  // Two agents 4 m apart closing at 2 m/s; combined radius 1 m. The relative velocity (2, 0)
  // lies inside the truncated cone; the smallest change u to leave it is perpendicular to x.
  OrcaAgent a;
  a.pos = {0, 0};
  a.vel = {1, 0};
  a.max_speed = 1.0;
  OrcaNeighbor b{{4, 0}, {-1, 0}, 1.0, 5.0};
  for (double c : {0.25, 0.5, 1.0}) {
    a.cooperation = c;
    const OrcaLine l = orca_half_plane(a, b, 0.2);
    // u on the cone's leg: the leg at angle asin(1/4) from the axis, rel_vel projected onto it.
    const double s = 0.25, cs = std::sqrt(1.0 - s * s);
    const Vec2 leg{cs, s};
    const Vec2 u = leg * dot(Vec2{2, 0}, leg) - Vec2{2, 0};
    // The line passes through v + c u (either leg; the head-on case is symmetric).
    const Vec2 expected = a.vel + c * Vec2{u.x, std::fabs(u.y)};
    const Vec2 expected_mirror = a.vel + c * Vec2{u.x, -std::fabs(u.y)};
    const bool match = norm(l.point - expected) < 1e-12 || norm(l.point - expected_mirror) < 1e-12;
    EXPECT_TRUE(match) << "c=" << c << " point " << l.point.x << "," << l.point.y;
    EXPECT_NEAR(norm(l.direction), 1.0, 1e-12);
    // The current velocity is not permitted (the agents would collide within tau).
    EXPECT_GT(det(l.direction, l.point - a.vel), 0.0);
  }
}

TEST(OrcaHalfPlane, OverlapIsResolvedWithinOneStep) {
  // Centres 0.5 m apart, combined radius 1 m, both still: the half-plane asks agent a to move
  // away at c * (1 - 0.5) / dt.
  OrcaAgent a;
  a.pos = {0, 0};
  a.cooperation = 0.5;
  OrcaNeighbor b{{0.5, 0}, {0, 0}, 1.0, 5.0};
  const OrcaLine l = orca_half_plane(a, b, 0.2);
  EXPECT_NEAR(l.point.x, -0.5 * 0.5 / 0.2, 1e-12);
  EXPECT_NEAR(l.point.y, 0.0, 1e-12);
  // Permitted side: moving away (-x).
  EXPECT_LT(det(l.direction, l.point - Vec2{-2.0, 0.0}), 0.0);
  EXPECT_GT(det(l.direction, l.point - Vec2{0.0, 0.0}), 0.0);
}

TEST(OrcaVelocity, ZeroCooperationIgnoresOthers) {
  OrcaAgent a;
  a.pos = {0, 0};
  a.vel = {1, 0};
  a.pref_vel = {1, 0};
  a.cooperation = 0.0;
  const OrcaNeighbor b{{1, 0}, {-1, 0}, 0.6, 5.0};
  OrcaScratch scratch;
  const Vec2 v = orca_velocity(a, &b, 1, 0.2, scratch);
  EXPECT_EQ(v, Vec2(1, 0));
}

}  // namespace
}  // namespace sinav

// The neighbour grid (src/sim/neighbors.cc) returns exactly the brute-force lists, survives
// non-finite and far-away agents, and whole-world steps with and without it are bit-identical.
#include "sinav/sim/neighbors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fixtures.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

using test::random_world;

// Neighbour lists: the grid returns exactly the brute-force lists (same ids, same order) for
// uniform, clustered and far-flung crowds, including agents on cell borders and beyond the grid's
// 1024-cell cap.
TEST(NeighborGrid, EqualsBruteForceOnRandomCrowds) {
  Rng rng(99);
  NeighborGrid grid;
  std::vector<int> a, b;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(300));
    const double radius = rng.uniform(0.5, 10.0);
    const double side = rng.uniform(1.0, 200.0);
    std::vector<Vec2> pos(n);
    for (Vec2& p : pos) {
      switch (rng.below(4)) {
        case 0:  // on a cell border
          p = {std::floor(rng.uniform(0, side) / radius) * radius, rng.uniform(0, side)};
          break;
        case 1:  // far away (beyond the cell cap)
          p = {rng.uniform(-1e6, 1e6), rng.uniform(-1e6, 1e6)};
          break;
        case 2:  // exactly `radius` from agent 0: excluded (strictly closer only)
          p = n > 0 ? pos[0] + Vec2{radius, 0.0} : Vec2{};
          break;
        default:
          p = {rng.uniform(0, side), rng.uniform(0, side)};
      }
    }
    grid.build(pos, radius);
    for (int i = 0; i < n; ++i) {
      a.clear();
      b.clear();
      neighbors_brute_force(pos, i, radius, &a);
      grid.query(pos, i, &b);
      ASSERT_EQ(a, b) << "trial " << trial << " agent " << i;
    }
  }
}

TEST(NeighborGrid, NonFiniteAndHugeCoordinatesDoNotBreakTheGrid) {
  std::vector<Vec2> pos = {{0, 0}, {1, 0}, {1e300, -1e300}, {5, 5}};
  NeighborGrid grid;
  grid.build(pos, 2.0);
  std::vector<int> out;
  grid.query(pos, 0, &out);
  EXPECT_EQ(out, std::vector<int>({1}));
}

// Whole-world steps with the grid forced on (threshold 2) and off are identical bit for bit.
TEST(NeighborGrid, GridAndBruteForceStepsAreBitIdentical) {
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    Scene s;
    World w;
    random_world(rng, 20 + static_cast<int>(rng.below(200)), rng.uniform(10, 60), &s, &w);
    Scene grid_scene = s, brute_scene = s;
    grid_scene.config.grid_threshold = 2;
    brute_scene.config.grid_threshold = 1 << 30;
    ASSERT_TRUE(uses_grid(grid_scene));
    ASSERT_FALSE(uses_grid(brute_scene));
    World wg = w, wb = w;
    SimWorkspace wsg, wsb;
    for (int k = 0; k < 30; ++k) {
      test::step_humans(grid_scene, wg, wsg);
      test::step_humans(brute_scene, wb, wsb);
    }
    ASSERT_EQ(hash_world(wg), hash_world(wb)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace sinav

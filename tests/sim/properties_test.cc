// Properties of the ORCA step over many random worlds: the speed bound, finiteness, translation
// and rotation equivariance, permutation of humans (the neighbour grid: neighbors_test.cc).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>

#include "fixtures.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

using test::random_world;

// 10,000 random worlds of 2-12 agents in a 6 m square (dense: overlaps, personal space, the 3-D
// fallback all occur): every ORCA velocity is finite and within the agent's maximum speed.
TEST(OrcaProperties, SpeedBoundAndFiniteOverTenThousandWorlds) {
  Rng rng(2024);
  AgentScratch scratch;
  int checked = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    Scene s;
    World w;
    random_world(rng, 2 + static_cast<int>(rng.below(11)), 6.0, &s, &w);
    for (int i = 0; i < s.num_agents(); ++i) {
      const Vec2 v = orca_agent_velocity(s, w, i, nullptr, scratch);
      ASSERT_TRUE(is_finite(v)) << "trial " << trial << " agent " << i;
      ASSERT_LE(norm(v), s.agents[i].v_pref + 1e-5) << "trial " << trial << " agent " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 60000);
}

TEST(OrcaProperties, DegenerateInputsStayFinite) {
  // Coincident centres, equal velocities, zero preferred speed: no NaN anywhere.
  Scene s = test::scene_of({test::agent({0, 0}, {0, 0}), test::agent({0, 0}, {1, 0}),
                            test::agent({0, 0}, {0, 0}, 1.0, 1.0, 0.8),
                            test::agent({1e-300, 0}, {-1, 0})});
  World w = initial_world(s);
  SimWorkspace ws;
  for (int k = 0; k < 20; ++k) {
    test::step_humans(s, w, ws);
    for (int i = 0; i < s.num_agents(); ++i) {
      ASSERT_TRUE(is_finite(w.pos[i]));
      ASSERT_LE(norm(w.vel[i]), s.agents[i].v_pref + 1e-5);
    }
  }
}

// Velocities of every agent in `w`.
std::vector<Vec2> all_velocities(const Scene& s, const World& w) {
  AgentScratch scratch;
  std::vector<Vec2> v;
  for (int i = 0; i < s.num_agents(); ++i)
    v.push_back(orca_agent_velocity(s, w, i, nullptr, scratch));
  return v;
}

// Equivariance holds up to rounding: the step is a composition of continuous pieces except at
// measure-zero switches (overlap vs. no overlap, parallel-line epsilon), so a shifted or rotated
// world gives the same velocities to ~1e-12. 1e-6 m/s leaves room and still catches any real
// asymmetry. (Until 2026-12-18 a 50 m shift could move a velocity by up to 0.47 m/s: the 3-D
// fallback intersected nearly antiparallel constraints far outside the speed disc and lost the
// answer to cancellation; src/sim/orca.cc, linear_program3, and the regression test below.)
constexpr double kEquivarianceTol = 1e-6;

// The largest change of an agent's ORCA velocity when the random world of `seed` is shifted by
// up to 50 m.
double translation_error(uint64_t seed) {
  Rng rng(seed);
  Scene s;
  World w;
  random_world(rng, 2 + static_cast<int>(rng.below(10)), 6.0, &s, &w);
  const Vec2 shift{rng.uniform(-50, 50), rng.uniform(-50, 50)};
  Scene s2 = s;
  World w2 = w;
  for (int i = 0; i < s.num_agents(); ++i) {
    s2.agents[i].start += shift;
    s2.agents[i].goal += shift;
    w2.pos[i] += shift;
  }
  const std::vector<Vec2> a = all_velocities(s, w), b = all_velocities(s2, w2);
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, norm(a[i] - b[i]));
  return worst;
}

RC_GTEST_PROP(OrcaProperties, TranslationEquivariance, (uint64_t seed)) {
  RC_ASSERT(translation_error(seed) < kEquivarianceTol);
}

// Worlds a search found (CI's rapidcheck seed 2225359887397733277 shrank to the first; the second
// from a sweep of 10^6 worlds): two constraints nearly antiparallel (determinant 8.9e-6 and
// 1.6e-9) that meet 8.6e4 and 6.6e7 m/s from the origin, where linear_program3 placed their
// bisector's point. Before the fix the shift moved a velocity by 1.33e-6 and 0.47 m/s.
TEST(OrcaProperties, TranslationEquivarianceNearAntiparallelConstraints) {
  for (uint64_t seed : {23220366645051226ull, 637852ull}) {
    EXPECT_LT(translation_error(seed), kEquivarianceTol) << "world seed " << seed;
  }
  // The first world written out (hex floats: exact), so that the case outlives a change of the
  // random-world fixture: agent 1's constraints from agents 0 (overlapping it) and 2.
  struct Agent {
    Vec2 pos, goal;
    double v_pref, cooperation, r_prox;
    Vec2 vel;
  };
  const Agent agents[] = {
      {{0x1.0af08fda9dcaep+2, 0x1.6eba2b78a53c4p+2},
       {0x1.a264d5fd4d934p+1, 0x1.31470cd7561cap+2},
       0x1.b6a66ca35c214p-1,
       0x1.68cee913d524cp-1,
       0.0,
       {0x1.18ce80ba7ba55p-5, 0x1.62821ea04313ep-2}},
      {{0x1.e46ac1d9145cp+1, 0x1.5bb15217205f6p+2},
       {0x1.9c7b27ac33ebap+1, 0x1.61e136e54e49ep-1},
       0x1.ba84c850aa816p-1,
       0x1.f9e77565be2c4p-3,
       0x1.47fdbdbd11f03p-1,
       {0x1.07d3cedd26551p-4, -0x1.2b32d5027315fp-6}},
      {{0x1.6aaadb64642eep+0, 0x1.0acba07c1613ap+1},
       {0x1.3ec806a4ec195p+1, 0x1.6725377238b7ep+1},
       0x1.2b2f8c48a1e36p-1,
       0x1.37aca0d5f094dp-1,
       0x1.5796a9a169474p-2,
       {-0x1.32f79792f08a3p-5, 0x1.75b2b46c1f8eep-4}},
  };
  const Vec2 shift{0x1.716c26335465p+1, -0x1.f561f88ef9949p+4};
  auto world_at = [&](Vec2 offset, Scene* s, World* w) {
    std::vector<AgentParams> params;
    for (const Agent& a : agents) {
      params.push_back(
          test::agent(a.pos + offset, a.goal + offset, a.v_pref, a.cooperation, a.r_prox));
    }
    *s = test::scene_of(std::move(params));
    *w = initial_world(*s);
    for (size_t i = 0; i < std::size(agents); ++i) w->vel[i] = agents[i].vel;
  };
  Scene s, s2;
  World w, w2;
  world_at({0.0, 0.0}, &s, &w);
  world_at(shift, &s2, &w2);
  const std::vector<Vec2> a = all_velocities(s, w), b = all_velocities(s2, w2);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_LT(norm(a[i] - b[i]), kEquivarianceTol) << i;
}

RC_GTEST_PROP(OrcaProperties, RotationEquivariance, (uint64_t seed)) {
  Rng rng(seed);
  Scene s;
  World w;
  random_world(rng, 2 + static_cast<int>(rng.below(10)), 6.0, &s, &w);
  const double angle = rng.uniform(-kPi, kPi);
  Scene s2 = s;
  World w2 = w;
  for (int i = 0; i < s.num_agents(); ++i) {
    s2.agents[i].start = rotated(s.agents[i].start, angle);
    s2.agents[i].goal = rotated(s.agents[i].goal, angle);
    w2.pos[i] = rotated(w.pos[i], angle);
    w2.vel[i] = rotated(w.vel[i], angle);
  }
  const std::vector<Vec2> a = all_velocities(s, w), b = all_velocities(s2, w2);
  for (size_t i = 0; i < a.size(); ++i) {
    RC_ASSERT(norm(rotated(a[i], angle) - b[i]) < kEquivarianceTol);
  }
}

RC_GTEST_PROP(OrcaProperties, PermutingHumansPermutesTheStep, (uint64_t seed)) {
  Rng rng(seed);
  Scene s;
  World w;
  random_world(rng, 3 + static_cast<int>(rng.below(10)), 6.0, &s, &w);
  const int n = s.num_agents();
  // perm[k] = old index of the agent now at k; the robot stays agent 0.
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  for (int k = n - 1; k > 1; --k) std::swap(perm[k], perm[1 + rng.below(k)]);
  Scene s2 = s;
  World w2 = w;
  for (int k = 0; k < n; ++k) {
    s2.agents[k] = s.agents[perm[k]];
    w2.pos[k] = w.pos[perm[k]];
    w2.vel[k] = w.vel[perm[k]];
    w2.at_goal[k] = w.at_goal[perm[k]];
  }
  SimWorkspace ws;
  RobotMotion robot{{0.3, -0.2}, 0.1};
  step_world(s, w, robot, ws);
  step_world(s2, w2, robot, ws);
  for (int k = 0; k < n; ++k) {
    RC_ASSERT(norm(w2.pos[k] - w.pos[perm[k]]) < kEquivarianceTol);
    RC_ASSERT(norm(w2.vel[k] - w.vel[perm[k]]) < kEquivarianceTol);
    RC_ASSERT(w2.at_goal[k] == w.at_goal[perm[k]]);
  }
}

}  // namespace
}  // namespace sinav

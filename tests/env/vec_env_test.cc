#include "sinav/env/vec_env.h"

#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "sinav/base/rng.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

EnvConfig config(int history) {
  EnvConfig cfg;
  cfg.scenario = named_scenario("circle_crossing");
  cfg.observation.history = history;
  cfg.observation.max_humans = 7;
  return cfg;
}

std::vector<float> actions_for(Rng& rng, int n) {
  std::vector<float> a(2 * n);
  for (float& x : a) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  return a;
}

// Env 0 keeps the seed (a one-env run draws what a single env does); nearby seeds share no env
// streams (with seed + i, seeds s and s + 1 shared 15 of their 16), and no seed wraps onto
// another's env 0 (2^64 - 1 + 1 was 0).
TEST(VecEnv, EnvSeedsAreDistinctAcrossNearbySeeds) {
  EXPECT_EQ(vec_env_seed(7, 0), 7u);
  std::set<uint64_t> streams;
  size_t count = 0;
  for (uint64_t seed : {uint64_t{0}, uint64_t{1}, uint64_t{2}, ~uint64_t{0}}) {
    for (int i = 0; i < 16; ++i) {
      streams.insert(vec_env_seed(seed, i));
      ++count;
    }
  }
  EXPECT_EQ(streams.size(), count);
}

TEST(VecEnv, EqualsSingleEnvsWithTheSameSeeds) {
  const int n = 4;
  const uint64_t seed = 100;
  VecEnv vec(config(3), n, seed, 2);
  vec.reset();
  std::vector<Env> singles;
  std::vector<std::vector<float>> obs(n), mask(n);
  std::vector<uint64_t> episodes(n, 0);
  for (int i = 0; i < n; ++i) {
    singles.emplace_back(config(3));
    obs[i].resize(singles[i].obs_size());
    mask[i].resize(7);
    singles[i].reset(mix_seed(vec_env_seed(seed, i), episodes[i]++), obs[i].data(),
                     mask[i].data());
  }
  Rng rng(3);
  int finished = 0;
  for (int t = 0; t < 400; ++t) {
    const std::vector<float> a = actions_for(rng, n);
    vec.step(a.data());
    for (int i = 0; i < n; ++i) {
      const StepResult r = singles[i].step(&a[2 * i], obs[i].data(), mask[i].data());
      ASSERT_EQ(vec.rewards()[i], static_cast<float>(r.reward)) << "env " << i << " step " << t;
      ASSERT_EQ(vec.terminated()[i], r.terminated);
      const size_t off = static_cast<size_t>(i) * vec.obs_size();
      if (r.terminated) {
        ++finished;
        // The final observation is kept; the live buffer holds the next episode's first one.
        ASSERT_EQ(0, std::memcmp(vec.final_observations() + off, obs[i].data(),
                                 sizeof(float) * obs[i].size()));
        EXPECT_EQ(vec.info(i).end, singles[i].info().end);
        EXPECT_EQ(vec.info(i).episode.steps, singles[i].info().episode.steps);
        singles[i].reset(mix_seed(vec_env_seed(seed, i), episodes[i]++), obs[i].data(),
                         mask[i].data());
      }
      ASSERT_EQ(0, std::memcmp(vec.observations() + off, obs[i].data(),
                               sizeof(float) * obs[i].size()));
      ASSERT_EQ(0, std::memcmp(vec.masks() + i * 7, mask[i].data(), sizeof(float) * 7));
    }
  }
  EXPECT_GT(finished, 4);  // the comparison covered auto-resets
}

TEST(VecEnv, IdenticalForOneAndTwoThreads) {
  VecEnv one(config(15), 6, 7, 1), two(config(15), 6, 7, 2);
  one.reset();
  two.reset();
  Rng rng(9);
  for (int t = 0; t < 300; ++t) {
    const std::vector<float> a = actions_for(rng, 6);
    one.step(a.data());
    two.step(a.data());
    ASSERT_EQ(0, std::memcmp(one.observations(), two.observations(),
                             sizeof(float) * 6 * one.obs_size()));
    ASSERT_EQ(0, std::memcmp(one.rewards(), two.rewards(), sizeof(float) * 6));
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(hash_world(one.env(i).world()), hash_world(two.env(i).world()));
  }
}

TEST(VecEnv, SaveAndLoadStateResumesExactly) {
  VecEnv a(config(2), 3, 1, 1), b(config(2), 3, 1, 2);
  a.reset();
  b.reset();
  Rng rng(4);
  for (int t = 0; t < 60; ++t) a.step(actions_for(rng, 3).data());
  b.load_state(a.save_state());
  Rng rng_b = rng;
  for (int t = 0; t < 200; ++t) {
    a.step(actions_for(rng, 3).data());
    b.step(actions_for(rng_b, 3).data());
    ASSERT_EQ(0, std::memcmp(a.observations(), b.observations(), sizeof(float) * 3 * a.obs_size()));
  }
  VecEnv other(config(2), 4, 1, 1);
  EXPECT_THROW(other.load_state(a.save_state()), std::runtime_error);
  EXPECT_THROW(b.load_state(std::string("garbage")), std::runtime_error);
}

TEST(VecEnv, RejectsNonFiniteActionsBeforeStepping) {
  VecEnv v(config(0), 2, 1, 1);
  v.reset();
  const uint64_t before = hash_world(v.env(0).world());
  std::vector<float> a = {0.0f, 0.0f, 1.0f / 0.0f, 0.0f};
  EXPECT_THROW(v.step(a.data()), std::invalid_argument);
  EXPECT_EQ(hash_world(v.env(0).world()), before);
}

}  // namespace
}  // namespace sinav

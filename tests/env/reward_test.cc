// Golden reward tests on hand-built worlds: one per term and per model (SPEC §6).
#include "sinav/env/reward.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace sinav {
namespace {

using test::agent;
using test::scene_of;

// The robot at the origin moving at `robot_vel`; humans at the given positions and velocities.
struct HandWorld {
  Scene scene;
  World world;
  StepEvents events;  // of the world as built
};

HandWorld hand_world(Vec2 robot_vel, std::vector<std::pair<Vec2, Vec2>> humans,
                     std::vector<double> r_prox) {
  std::vector<AgentParams> agents{agent({0, 0}, {10, 0})};
  for (size_t k = 0; k < humans.size(); ++k) {
    agents.push_back(agent(humans[k].first, humans[k].first, 1.0, 0.5, r_prox[k]));
  }
  HandWorld hw{scene_of(agents), {}, {}};
  hw.world = initial_world(hw.scene);
  hw.world.vel[0] = robot_vel;
  for (size_t k = 0; k < humans.size(); ++k) hw.world.vel[k + 1] = humans[k].second;
  compute_events(hw.scene, hw.world, &hw.events);
  return hw;
}

const StepEvents kNoEvents;

TEST(SociallyIntegratedReward, OneHumanInsidePersonalSpace) {
  // Surface distance 0.5 m (centre 1.1 m), r_prox 0.8: a violation; speeds 1.0 vs 0.5.
  HandWorld hw = hand_world({1.0, 0.0}, {{{1.1, 0.0}, {0.0, 0.5}}}, {0.8});
  RewardWeights w;
  int m = 0;
  const double r_sa = socially_adaptive_reward(w, hw.scene, hw.world, hw.events, &m);
  EXPECT_EQ(m, 1);
  EXPECT_NEAR(r_sa, -0.052 * 0.5 - 1.1, 1e-12);
}

TEST(SociallyIntegratedReward, AveragesOverHumansInRange) {
  // Human 1 violated (as above); human 2 at centre 2.6 m (< r_SI), surface 2.0 > r_prox 0.3,
  // same speed as the robot; human 3 at 3.5 m is outside r_SI and does not count.
  HandWorld hw = hand_world({1.0, 0.0},
                            {{{1.1, 0.0}, {0.0, 0.5}},
                             {{0.0, 2.6}, {-1.0, 0.0}},
                             {{-3.5, 0.0}, {0.0, 0.0}}},
                            {0.8, 0.3, 0.8});
  RewardWeights w;
  int m = 0;
  const double r_sa = socially_adaptive_reward(w, hw.scene, hw.world, hw.events, &m);
  EXPECT_EQ(m, 2);
  EXPECT_NEAR(r_sa, (-0.052 * 0.5 - 1.1 + 0.0) / 2.0, 1e-12);
  const RewardTerms t = compute_reward(RewardModel::kSociallyIntegrated, w, hw.scene, hw.world,
                                       hw.events, EpisodeEnd::kRunning, 5.0, 5.0);
  EXPECT_NEAR(t.social, r_sa, 1e-15);
  EXPECT_EQ(t.velocity, 0.0);
  EXPECT_EQ(t.proxemic, 0.0);
  EXPECT_NEAR(t.total, r_sa, 1e-15);
}

TEST(SociallyIntegratedReward, ZeroWhenNobodyWithinRadius) {
  HandWorld hw = hand_world({1.0, 0.0}, {{{3.0, 0.0}, {0.0, 0.0}}, {{0.0, -4.0}, {1.0, 0.0}}},
                            {0.8, 0.8});
  RewardWeights w;
  int m = -1;
  EXPECT_EQ(socially_adaptive_reward(w, hw.scene, hw.world, hw.events, &m), 0.0);  // d = 3.0 is not < 3.0
  EXPECT_EQ(m, 0);
}

TEST(SociallyIntegratedReward, InverseDistanceWeighting) {
  // Centres at 1 and 2 m: lambda = 2 (1/1) / 1.5 = 4/3 and 2 (1/2) / 1.5 = 2/3.
  HandWorld hw = hand_world({1.0, 0.0}, {{{1.0, 0.0}, {0.0, 0.0}}, {{0.0, 2.0}, {0.0, 0.0}}},
                            {0.0, 0.0});
  RewardWeights w;
  w.weighting = SocialWeighting::kInverseDistance;
  const double r1 = -0.052 * 1.0, r2 = -0.052 * 1.0;
  EXPECT_NEAR(socially_adaptive_reward(w, hw.scene, hw.world, hw.events),
              (4.0 / 3.0 * r1 + 2.0 / 3.0 * r2) / 2.0, 1e-12);
  // Make only the close human differ: speed 1.0 like the robot.
  hw.world.vel[1] = {1.0, 0.0};
  EXPECT_NEAR(socially_adaptive_reward(w, hw.scene, hw.world, hw.events), (2.0 / 3.0 * r2) / 2.0, 1e-12);
}

TEST(NavigationReward, ProgressSignConvention) {
  HandWorld hw = hand_world({1.0, 0.0}, {}, {});
  RewardWeights w;
  const auto progress = [&](double before, double after) {
    return compute_reward(RewardModel::kCollisionAvoidance, w, hw.scene, hw.world, kNoEvents,
                          EpisodeEnd::kRunning, before, after)
        .progress;
  };
  EXPECT_NEAR(progress(5.0, 4.8), 0.1 * 0.2, 1e-12);    // toward the goal: +R_gd1 |dd|
  EXPECT_NEAR(progress(4.8, 5.0), -0.2 * 0.2, 1e-12);   // away: -R_gd2 |dd|
  EXPECT_EQ(progress(4.0, 4.0), 0.0);
}

TEST(NavigationReward, TerminalTermsReplaceProgress) {
  HandWorld hw = hand_world({1.0, 0.0}, {}, {});
  RewardWeights w;
  w.goal = 4.5;
  w.collision = 3.5;
  w.timeout = 2.5;
  const auto at_end = [&](EpisodeEnd end) {
    return compute_reward(RewardModel::kCollisionAvoidance, w, hw.scene, hw.world, kNoEvents, end,
                          1.0, 0.1);
  };
  EXPECT_EQ(at_end(EpisodeEnd::kSuccess).terminal, 4.5);
  EXPECT_EQ(at_end(EpisodeEnd::kCollision).terminal, -3.5);
  EXPECT_EQ(at_end(EpisodeEnd::kTimeout).terminal, -2.5);
  EXPECT_EQ(at_end(EpisodeEnd::kSuccess).progress, 0.0);
}

TEST(NavigationReward, AStepCostIsPaidOnEveryStepByEveryModel) {
  HandWorld hw = hand_world({1.0, 0.0}, {}, {});
  RewardWeights w;
  for (RewardModel model : {RewardModel::kSociallyIntegrated, RewardModel::kSociallyAware,
                            RewardModel::kCollisionAvoidance}) {
    EXPECT_EQ(compute_reward(model, w, hw.scene, hw.world, kNoEvents, EpisodeEnd::kRunning, 5.0,
                             4.8).time, 0.0);  // Table I has none
    w.step_cost = 0.03;
    for (EpisodeEnd end : {EpisodeEnd::kRunning, EpisodeEnd::kSuccess}) {
      const RewardTerms t =
          compute_reward(model, w, hw.scene, hw.world, kNoEvents, end, 5.0, 4.8);
      EXPECT_EQ(t.time, -0.03);
      EXPECT_NEAR(t.total, t.terminal + t.progress + t.time + t.social + t.velocity + t.proxemic,
                  1e-15);
    }
    w.step_cost = 0.0;
  }
}

TEST(SociallyAwareReward, FixedPersonalSpaceAndPreferredSpeed) {
  // Robot at 0.5 m/s (v_pref 1.0). Two humans in range: one at surface 0.1 < r_0prox 0.2 (its own
  // r_prox 0 is irrelevant), one at surface 1.0; a third outside r_SI.
  HandWorld hw = hand_world({0.5, 0.0},
                            {{{0.7, 0.0}, {0.0, 0.0}},
                             {{0.0, 1.6}, {0.0, 0.0}},
                             {{0.0, -5.0}, {0.0, 0.0}}},
                            {0.0, 0.8, 0.0});
  RewardWeights w;
  w.proxemic_payment = ProxemicPayment::kEveryStep;  // kNoEvents: no entries to pay
  const RewardTerms t = compute_reward(RewardModel::kSociallyAware, w, hw.scene, hw.world,
                                       kNoEvents, EpisodeEnd::kRunning, 5.0, 5.0);
  EXPECT_NEAR(t.velocity, -0.052 * 0.5, 1e-12);
  EXPECT_NEAR(t.proxemic, -1.1 * 1.0 / 2.0, 1e-12);
  EXPECT_EQ(t.humans_in_range, 2);
  EXPECT_EQ(t.social, 0.0);
  EXPECT_NEAR(t.total, -0.052 * 0.5 - 0.55, 1e-12);
}

TEST(CollisionAvoidanceReward, OnlyNavigationAndSpeed) {
  HandWorld hw = hand_world({0.25, 0.0}, {{{0.7, 0.0}, {0.0, 0.0}}}, {0.8});
  RewardWeights w;
  const RewardTerms t = compute_reward(RewardModel::kCollisionAvoidance, w, hw.scene, hw.world,
                                       kNoEvents, EpisodeEnd::kRunning, 5.0, 4.9);
  EXPECT_NEAR(t.velocity, -0.052 * 0.75, 1e-12);
  EXPECT_EQ(t.proxemic, 0.0);
  EXPECT_EQ(t.social, 0.0);
  EXPECT_NEAR(t.total, 0.1 * 0.1 - 0.052 * 0.75, 1e-12);
}

TEST(SociallyIntegratedReward, ReadsTheViolationsFromTheStepEvents) {
  // The reward counts the violations the events report (events.h: reward, termination and
  // metrics share one computation): clearing them removes the penalty, adding one adds it.
  HandWorld hw = hand_world({1.0, 0.0}, {{{1.1, 0.0}, {0.0, 1.0}}, {{0.0, 2.6}, {1.0, 0.0}}},
                            {0.8, 0.3});
  ASSERT_EQ(hw.events.robot_violations, std::vector<int>{1});
  RewardWeights w;
  w.proxemic_payment = ProxemicPayment::kEveryStep;
  EXPECT_NEAR(socially_adaptive_reward(w, hw.scene, hw.world, hw.events), -1.1 / 2.0, 1e-12);
  EXPECT_EQ(socially_adaptive_reward(w, hw.scene, hw.world, kNoEvents), 0.0);
  StepEvents both = hw.events;
  both.robot_violations.push_back(2);
  EXPECT_NEAR(socially_adaptive_reward(w, hw.scene, hw.world, both), -1.1, 1e-12);
}

// Paid per entry, R_prox is paid on the step the robot enters a space and not while it stays
// inside; for the socially aware robot the same rule applies to its own r_0prox.
TEST(ProxemicPayment, PerEntryPaysOncePerIntrusion) {
  // Human 1 at surface 0.5 m < r_prox 0.8, standing; the robot standing too (no speed gap).
  HandWorld hw = hand_world({0.0, 0.0}, {{{1.1, 0.0}, {0.0, 0.0}}}, {0.8});
  RewardWeights every, entry;
  every.proxemic_payment = ProxemicPayment::kEveryStep;
  entry.proxemic_payment = ProxemicPayment::kPerEntry;
  // First step of the episode: an entry, both pay.
  EXPECT_NEAR(socially_adaptive_reward(every, hw.scene, hw.world, hw.events), -1.1, 1e-12);
  EXPECT_NEAR(socially_adaptive_reward(entry, hw.scene, hw.world, hw.events), -1.1, 1e-12);
  // The next step, still inside: every_step pays again, per_entry does not.
  compute_events(hw.scene, hw.world, &hw.events);
  EXPECT_NEAR(socially_adaptive_reward(every, hw.scene, hw.world, hw.events), -1.1, 1e-12);
  EXPECT_EQ(socially_adaptive_reward(entry, hw.scene, hw.world, hw.events), 0.0);

  // Socially aware, r_0prox 0.2: a human at surface 0.1 m.
  HandWorld sa = hand_world({1.0, 0.0}, {{{0.7, 0.0}, {0.0, 0.0}}}, {0.0});
  auto proxemic = [&](const RewardWeights& w) {
    return compute_reward(RewardModel::kSociallyAware, w, sa.scene, sa.world, sa.events,
                          EpisodeEnd::kRunning, 5.0, 5.0)
        .proxemic;
  };
  EXPECT_NEAR(proxemic(every), -1.1, 1e-12);
  EXPECT_NEAR(proxemic(entry), -1.1, 1e-12);
  compute_events(sa.scene, sa.world, &sa.events);  // stays inside
  EXPECT_NEAR(proxemic(every), -1.1, 1e-12);
  EXPECT_EQ(proxemic(entry), 0.0);
  sa.world.pos[0] = {-1.0, 0.0};  // leaves...
  compute_events(sa.scene, sa.world, &sa.events);
  EXPECT_EQ(proxemic(entry), 0.0);
  sa.world.pos[0] = {0.0, 0.0};  // ...and comes back: paid again
  compute_events(sa.scene, sa.world, &sa.events);
  EXPECT_NEAR(proxemic(entry), -1.1, 1e-12);
}

TEST(SociallyIntegratedReward, OptionalPreferredSpeedTerm) {
  HandWorld hw = hand_world({0.25, 0.0}, {{{5.0, 0.0}, {0.0, 0.0}}}, {0.0});
  RewardWeights w;
  const auto velocity = [&] {
    return compute_reward(RewardModel::kSociallyIntegrated, w, hw.scene, hw.world, kNoEvents,
                          EpisodeEnd::kRunning, 5.0, 5.0)
        .velocity;
  };
  EXPECT_EQ(velocity(), 0.0);  // the paper's SI: no preferred speed
  w.nav_velocity = 0.04;
  EXPECT_NEAR(velocity(), -0.04 * 0.75, 1e-12);
}

TEST(RewardWarmup, FadesPersonalSpaceInAndPreferredSpeedOut) {
  RewardWeights w;
  w.nav_velocity = 0.01;
  const RewardWeights start = reward_warmup_weights(w, RewardModel::kSociallyIntegrated, 0.0);
  EXPECT_EQ(start.proxemic, 0.0);
  EXPECT_EQ(start.nav_velocity, w.velocity);  // the baselines' preferred-speed term
  EXPECT_EQ(start.velocity, w.velocity);      // the humans' speed matching stays
  const RewardWeights half = reward_warmup_weights(w, RewardModel::kSociallyIntegrated, 0.5);
  EXPECT_NEAR(half.proxemic, 0.55, 1e-15);
  EXPECT_NEAR(half.nav_velocity, 0.5 * 0.052 + 0.5 * 0.01, 1e-15);
  // At the end (and after it) the configured weights, bit for bit.
  for (double p : {1.0, 3.0}) {
    const RewardWeights end = reward_warmup_weights(w, RewardModel::kSociallyIntegrated, p);
    EXPECT_EQ(end.proxemic, w.proxemic);
    EXPECT_EQ(end.nav_velocity, w.nav_velocity);
  }
  // The socially aware baseline has its own speed term: only R_prox fades in.
  const RewardWeights sa = reward_warmup_weights(w, RewardModel::kSociallyAware, 0.25);
  EXPECT_NEAR(sa.proxemic, 0.275, 1e-15);
  EXPECT_EQ(sa.nav_velocity, w.nav_velocity);
}

TEST(RewardModelNames, ParseAndReject) {
  for (const std::string& n : reward_model_names().names()) {
    EXPECT_EQ(reward_model_name(reward_model_names().parse(n)), n);
  }
  try {
    reward_model_names().parse("social");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("socially_integrated"), std::string::npos);
  }
}

}  // namespace
}  // namespace sinav

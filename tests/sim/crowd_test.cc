// Crowd invariants over many seeded episodes (SPEC §2: state the measured tolerance and bound).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "fixtures.h"
#include "sinav/env/episode.h"
#include "sinav/env/scenario.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

struct CrowdStats {
  int episodes = 0;
  int episodes_with_overlap = 0;
  int not_all_arrived = 0;
  double worst_overlap = 0.0;       // m, largest penetration (-surface) seen
  long long hh_collisions = 0;      // (step, human pair) with surface <= 0
  long long hh_violations = 0;      // (step, ordered human pair) with surface < r_prox_i
  int episodes_with_violation = 0;  // episodes with at least one human-human violation
};

// Runs each scene with every agent (robot included, holonomic) on ORCA until all agents are at
// their goals or `max_time` has passed; checks every pair, the robot included.
CrowdStats run_crowd(const ScenarioSpec& spec, int episodes, double max_time) {
  CrowdStats st;
  SimWorkspace ws;
  StepEvents ev;
  AgentScratch robot_scratch;
  for (int e = 0; e < episodes; ++e) {
    const Scene scene = make_scene(spec, mix_seed(12345, e));
    World w = initial_world(scene);
    double worst = 0.0;
    bool violated = false;
    while (w.time < max_time - 1e-9) {
      RobotMotion m;
      m.velocity = orca_agent_velocity(scene, w, 0, nullptr, robot_scratch);
      step_world(scene, w, m, ws);
      compute_events(scene, w, &ev);
      st.hh_collisions += ev.human_collisions;
      st.hh_violations += ev.human_violations;
      violated = violated || ev.human_violations > 0;
      for (int i = 0; i < w.num_agents(); ++i) {
        for (int j = i + 1; j < w.num_agents(); ++j) {
          worst = std::max(worst, -surface_distance(scene, w, i, j));
        }
      }
      if (std::all_of(w.at_goal.begin(), w.at_goal.end(), [](uint8_t g) { return g != 0; })) break;
    }
    ++st.episodes;
    if (worst > 0.0) ++st.episodes_with_overlap;
    st.worst_overlap = std::max(st.worst_overlap, worst);
    if (!std::all_of(w.at_goal.begin(), w.at_goal.end(), [](uint8_t g) { return g != 0; })) {
      ++st.not_all_arrived;
    }
    if (violated) ++st.episodes_with_violation;
  }
  std::printf(
      "%s: %d episodes, %d with overlap (worst %.2e m), %d not all arrived, hh collisions %lld, "
      "hh violations %lld (%d episodes)\n",
      spec.name.c_str(), st.episodes, st.episodes_with_overlap, st.worst_overlap,
      st.not_all_arrived, st.hh_collisions, st.hh_violations, st.episodes_with_violation);
  return st;
}

// Under ASan+UBSan the step is 5-10x slower: a tenth of the episodes there.
constexpr int kEpisodes = test::kSanitized ? 100 : 1000;

// 8 ORCA agents (robot + 7 humans) on random circle crossings, c = 0.5 for all, no personal space,
// safety margin 0.01 m. The float32 reference showed tiny overlaps in ~10% of episodes (worst
// 7.4 mm) and ~0.4% unfinished within 20 s. Measured here (double, margin 0.01 m), 1000 episodes:
// 0 episodes with any overlap (worst penetration 0 m, every pair checked after every step, robot
// included); not all agents at their goals after 20 s: 10.6% (a human with v_pref 0.5 needs 16 s
// for the 8 m straight line), after 30 s: 1.0%, after 40 s: 0.2% (two jams at the centre that
// dissolve slowly), after 60 s: 0. Asserted: zero overlap (tolerance 0 m) and everyone at its
// goal within 60 s. (Under sanitizers: the first 100 episodes.)
TEST(CrowdInvariants, CircleCrossingOfEightOrcaAgentsHasNoOverlapAndEveryoneArrives) {
  ScenarioSpec spec = resolve_scenario("circle_crossing_he", 7);
  spec.name = "circle_crossing c=0.5 no personal space";
  spec.humans.cooperation_min = spec.humans.cooperation_max = 0.5;
  spec.humans.r_prox_min = spec.humans.r_prox_max = 0.0;
  spec.sim.robot_cooperation = 0.5;
  spec.sim.kinematics = Kinematics::kHolonomic;
  const CrowdStats st = run_crowd(spec, kEpisodes, 60.0);
  EXPECT_EQ(st.episodes_with_overlap, 0) << "worst overlap " << st.worst_overlap << " m";
  EXPECT_EQ(st.not_all_arrived, 0);
  EXPECT_EQ(st.hh_collisions, 0);
}

// The paper's sampled humans (HE: v_pref ~ U[0.5, 1], c ~ U[0.3, 0.7], r_prox ~ U[0, 0.8] each),
// robot on ORCA without personal space, 60 s. Measured, 1000 episodes: no collision and no
// overlap of any pair; 322 human-human violations ((step, ordered pair) with surface < r_prox_i)
// in 152 episodes. They are expected, not a defect: starts and goals are only 1 m apart while
// r_prox reaches 0.8 m, so two humans can start, or park at their goals, inside each other's
// space, and an infeasible ORCA program (the 3-D fallback) gives up some distance. For the same
// reason 44 episodes (4.4%) end with a human short of its goal: in 35 of the 36 still stuck after
// 200 s, a human parked at its goal blocks the other's goal with its personal space; one is a
// three-human jam. Asserted: zero collisions and overlaps, at most 1 violation per episode on
// average (3x the measured 0.32) and at most 25% of episodes with a violation (measured 15%),
// at most 8% of episodes unfinished (measured 4.4%).
TEST(CrowdInvariants, CircleCrossingHeterogeneousHumans) {
  ScenarioSpec spec = named_scenario("circle_crossing_he");
  spec.sim.kinematics = Kinematics::kHolonomic;
  const CrowdStats st = run_crowd(spec, kEpisodes, 60.0);
  EXPECT_EQ(st.hh_collisions, 0);
  EXPECT_EQ(st.episodes_with_overlap, 0) << "worst overlap " << st.worst_overlap << " m";
  EXPECT_LE(st.hh_violations, kEpisodes);
  EXPECT_LE(st.episodes_with_violation, kEpisodes / 4);
  EXPECT_LE(st.not_all_arrived, kEpisodes * 8 / 100);
}

}  // namespace
}  // namespace sinav

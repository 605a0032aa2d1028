// The adaptation benchmark (SPEC §8, docs/adaptation.md): does the robot's own clearance follow
// each person's hidden personal space? Scenes that differ only in the humans' r_prox, the
// robot's clearance from each human, and a line fitted through clearance over r_prox. A robot
// that keeps one bubble from everybody gives slope 0; one that keeps exactly each person's space
// gives slope 1.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sinav/env/scenario.h"
#include "sinav/eval/evaluate.h"
#include "sinav/eval/record.h"

namespace sinav {

// What the robot's clearance from a human is measured as.
enum class ClearanceMeasure {
  kClosest,    // the smallest robot-human surface distance while the robot is active (m)
  kDeviation,  // the robot's distance from its start-goal line at its closest approach to the
               // human (m): what the robot did where the humans give way themselves
  kFromStart,  // the smallest surface distance from the robot to where the human stood at the
               // start (m): the robot's own clearance from people who stand, whatever small
               // steps aside they take
};
const NameTable<ClearanceMeasure>& clearance_measure_names();  // closest, deviation, from_start

// Which humans of an episode are samples.
enum class PassedHumans {
  kAll,      // every human (the passing layout: the robot passes both)
  kNearest,  // the one the robot came closest to (the standing pair: it goes around one)
  kWithin,   // those the robot came within AdaptationOptions::near of (the circle crossing)
};

// One human of one episode, as the robot met it.
struct HumanClearance {
  double r_prox = 0.0;     // m, the human's hidden personal space
  double closest = 0.0;    // m, surface distance, while the robot is active
  double deviation = 0.0;  // m, the robot's distance from its start-goal line at `closest`
  double from_start = 0.0; // m, surface distance from the human's start position, smallest
  int entries = 0;         // entries into this human's space
};
// Every human of a recorded episode (its steps' robot_entries count the entries).
std::vector<HumanClearance> human_clearances(const EpisodeRecord& record);

// y = intercept + slope x by least squares, with the coefficient of determination. With fewer
// than two distinct x or no spread in y, slope and r2 are 0 (a constant clearance explains
// nothing and is the fixed bubble).
struct LineFit {
  double slope = 0.0, intercept = 0.0, r2 = 0.0;
  int n = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// A family of scenes: a scenario whose two humans' r_prox is swept over every pair of the grid
// (Passing, or a scene file with two humans), or one drawn at random `episodes` times (the
// circle crossing HE, whose humans draw their own r_prox).
struct AdaptationFamily {
  std::string name;  // passing, standing, circle_he
  ScenarioSpec scenario;
  ClearanceMeasure measure = ClearanceMeasure::kClosest;
  PassedHumans passed = PassedHumans::kAll;
  bool sweep = true;  // false: random episodes of the scenario as it is
};

// The benchmark's three families (docs/adaptation.md): passing (the layout of passing_prox,
// deviation, both humans), standing (standing_prox, from_start, the nearer human) and circle_he
// (circle_crossing_he, closest, the humans within `near`). `in_world` makes a built-in scenario
// in the caller's world (its --set keys, or a trained run's config).
std::vector<AdaptationFamily> adaptation_families(
    const std::function<ScenarioSpec(const std::string& name)>& in_world);

struct AdaptationOptions {
  std::vector<double> grid{0.0, 0.2, 0.4, 0.6, 0.8};  // m, the swept r_prox values
  int episodes = 200;  // random episodes of a family without a sweep
  uint64_t seed = 0;   // its episode e uses mix_seed(seed, e)
  double near = 1.5;   // m, PassedHumans::kWithin
  const std::atomic<bool>* stop = nullptr;  // checked after every episode
  // After every episode: the family, its episodes done and its episodes in all (a progress line).
  std::function<void(const std::string& family, int done, int total)> on_episode;
};

// Humans per grid value (a sample belongs to the grid value nearest its r_prox).
struct AdaptationBin {
  double r_prox = 0.0;          // m, the grid value
  int humans = 0;               // samples
  double clearance = 0.0;       // m, their mean clearance (0 without samples)
  int entries = 0;              // their entries
};

// One human of the benchmark: its space and the robot's clearance from it.
struct AdaptationSample {
  double r_prox = 0.0;     // m
  double clearance = 0.0;  // m, by the family's measure
  int entries = 0;
};

struct AdaptationFamilyResult {
  std::string name;
  ClearanceMeasure measure = ClearanceMeasure::kClosest;
  int episodes = 0, collisions = 0;
  std::vector<AdaptationSample> samples;
  LineFit fit;                      // clearance over r_prox (finish_adaptation_family)
  std::vector<AdaptationBin> bins;  // one per grid value (finish_adaptation_family)
};

struct AdaptationResult {
  std::string policy;
  std::vector<AdaptationFamilyResult> families;
  bool interrupted = false;  // AdaptationOptions::stop ended it
};

// Runs `policy` on every family (the policy's observation layout, eval_env_config) and fits.
AdaptationResult evaluate_adaptation(const std::vector<AdaptationFamily>& families,
                                     const RobotPolicy& policy, const AdaptationOptions& options);

// The samples of one episode of `family` (the policy's record), appended to *result.
void add_adaptation_episode(const AdaptationFamily& family, const EpisodeRecord& record,
                            const AdaptationOptions& options, AdaptationFamilyResult* result);
// The fit and the bins of result->samples over options.grid.
void finish_adaptation_family(const AdaptationOptions& options, AdaptationFamilyResult* result);

}  // namespace sinav

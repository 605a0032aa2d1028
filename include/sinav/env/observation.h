// The robot's observation (SPEC §5, layout index by index in docs/observation.md).
//
// One row per human, [o_0, o_i]:
//   o_0 (6)   robot part     d_g, dp_g.x, dp_g.y, theta, v_pref, r_0          (dp_g = p_g - p_0)
//   (2)       human constant r_i, r_i + r_0
//   (5)(k+1)  human temporal d, dp.x, dp.y, dv.x, dv.y for t, t-1, ..., t-k   (dp = p_0 - p_i,
//                                                                             dv = v_0 - v_i)
// Two options beyond the paper, for the adaptation study (docs/adaptation.md), add a value: the
// human's hidden r_prox after its constant part (privileged), and its surface distance to its
// nearest other human after each temporal part (a human-human cue).
// Rows are sorted by centre distance, farthest first and closest last. With fewer humans than
// max_humans the padding rows come first (mask 0; the robot part o_0 filled in, the human part
// zero), so the real rows always end at the last row, an LSTM reading the rows in order finishes
// on the closest human, and o_0 can be read from the last row even when there are no humans.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/base/binary.h"
#include "sinav/base/name_table.h"
#include "sinav/sim/world.h"

namespace sinav {

constexpr int kRobotFeatures = 6;
constexpr int kHumanConstantFeatures = 2;
constexpr int kTemporalFeatures = 5;

// The frame the observation's vectors (dp_g, dp, dv) are written in (SPEC §5; the paper lists
// the quantities, not their frame; docs/observation.md). The history is kept in the world frame
// and rotated with the current frame when written, so every row of one observation shares it.
enum class ObservationFrame {
  kWorld,    // as the world has them; theta the world heading
  kHeading,  // rotated by -theta into the robot's heading frame; theta the world heading
  kGoal,     // gym-collision-avoidance's: x axis toward the goal (dp_g = (d_g, 0)), theta the
             // heading relative to the goal direction, in (-pi, pi]
};
const NameTable<ObservationFrame>& observation_frame_names();  // world, heading, goal

struct ObservationConfig;
// The options beyond the paper's rows that a config turns on, as a model file names them:
// "r_prox" and "neighbour_gap", comma separated ("" for the paper's rows).
std::string observation_cues(const ObservationConfig& config);
// Sets them from such a text; throws std::invalid_argument naming an unknown cue.
void set_observation_cues(const std::string& cues, ObservationConfig* config);
inline const char* observation_frame_name(ObservationFrame f) {
  return observation_frame_names().c_str(f);
}

struct ObservationConfig {
  int history = 15;     // k >= 0: past temporal parts kept per human (paper: 0 or 15)
  int max_humans = 7;   // rows per observation, >= 1; scenes with more humans keep the closest
  ObservationFrame frame = ObservationFrame::kGoal;  // docs/learning.md
  // Scale distances and relative positions by 1 / kPositionScale and the heading by 1 / pi, as
  // gym-collision-avoidance (the paper's env's model) normalises its observations; velocities and
  // radii stay in m/s and m.
  bool normalize = false;
  static constexpr double kPositionScale = 5.0;  // m
  // The human's hidden r_prox in its row (the upper bound of the adaptation study: what a robot
  // that knew each personal space would do); not the paper's robot.
  bool reveal_r_prox = false;
  // Each temporal part also holds the human's surface distance to its nearest other human, at
  // most kNeighbourGapCap (how humans space themselves shows their personal spaces).
  bool neighbour_gap = false;
  static constexpr double kNeighbourGapCap = 5.0;  // m, also with nobody else present

  int constant_size() const { return kHumanConstantFeatures + (reveal_r_prox ? 1 : 0); }
  int temporal_size() const { return kTemporalFeatures + (neighbour_gap ? 1 : 0); }
  int row_size() const {
    return kRobotFeatures + constant_size() + temporal_size() * (history + 1);
  }
  int obs_size() const { return max_humans * row_size(); }
  void validate() const;
};

// Keeps each human's temporal history and writes observations. One per env; no allocation after
// reset for a given number of humans.
class ObservationBuilder {
 public:
  explicit ObservationBuilder(const ObservationConfig& config);

  // Starts an episode: the history is filled with copies of the first temporal part.
  void reset(const Scene& scene, const World& world);
  // Shifts the history by one step (call after every world step).
  void update(const Scene& scene, const World& world);
  // Writes obs (max_humans x row_size) and mask (max_humans), float32, for the current state.
  void write(const Scene& scene, const World& world, float* obs, float* mask) const;
  // Writes the hidden r_prox of the human of each row that write() fills for this state
  // (max_humans floats, 0 for padding): a training target (the aux head), not an observation.
  void write_row_r_prox(const Scene& scene, const World& world, float* out) const;

  const ObservationConfig& config() const { return config_; }

  // The history, for checkpoints.
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

 private:
  // Writes human's temporal part (temporal_size() values) at `out`.
  void temporal(const Scene& scene, const World& world, int human, float* out) const;
  // The humans of the rows, farthest first (order_[skipped, present)), for write(): returns
  // present; the farthest `present - max_humans` are left out.
  int sort_rows(const Scene& scene, const World& world) const;
  // Each human's gap to its nearest other human (neighbour_gap), into gaps_.
  void measure_gaps(const Scene& scene, const World& world) const;

  ObservationConfig config_;
  int num_humans_ = 0;
  int newest_ = 0;             // ring index of the newest temporal part
  std::vector<float> history_; // (num_humans, history + 1, 5), ring over the middle axis
  std::vector<float> column_scale_;  // (row_size), 1 unless config_.normalize
  mutable std::vector<int> order_;
  mutable std::vector<double> dist_;
  mutable std::vector<double> gaps_;  // (num_humans), measure_gaps
};

}  // namespace sinav

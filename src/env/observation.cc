#include "sinav/env/observation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace sinav {

const NameTable<ObservationFrame>& observation_frame_names() {
  static const NameTable<ObservationFrame> names("observation frame", {"world", "heading", "goal"});
  return names;
}

std::string observation_cues(const ObservationConfig& config) {
  std::string cues;
  if (config.reveal_r_prox) cues = "r_prox";
  if (config.neighbour_gap) cues += std::string(cues.empty() ? "" : ",") + "neighbour_gap";
  return cues;
}

void set_observation_cues(const std::string& cues, ObservationConfig* config) {
  config->reveal_r_prox = config->neighbour_gap = false;
  size_t start = 0;
  while (start < cues.size()) {
    const size_t end = std::min(cues.find(',', start), cues.size());
    const std::string cue = cues.substr(start, end - start);
    if (cue == "r_prox") {
      config->reveal_r_prox = true;
    } else if (cue == "neighbour_gap") {
      config->neighbour_gap = true;
    } else {
      throw std::invalid_argument("unknown observation cue '" + cue +
                                  "' (valid: r_prox, neighbour_gap)");
    }
    start = end + 1;
  }
}

ObservationBuilder::ObservationBuilder(const ObservationConfig& config) : config_(config) {
  column_scale_.assign(config_.row_size(), 1.0f);
  if (!config_.normalize) return;
  const float position = static_cast<float>(1.0 / ObservationConfig::kPositionScale);
  for (int k : {0, 1, 2}) column_scale_[k] = position;  // d_g, dp_g
  column_scale_[3] = static_cast<float>(1.0 / kPi);      // theta
  for (int j = 0; j <= config_.history; ++j) {
    const int t = kRobotFeatures + config_.constant_size() + j * config_.temporal_size();
    for (int k : {0, 1, 2}) column_scale_[t + k] = position;  // d, dp
    if (config_.neighbour_gap) column_scale_[t + kTemporalFeatures] = position;
  }
}

void ObservationBuilder::measure_gaps(const Scene& scene, const World& world) const {
  gaps_.assign(num_humans_, ObservationConfig::kNeighbourGapCap);
  for (int a = 0; a < num_humans_; ++a) {
    if (!agent_present(scene, world.step, a + 1)) continue;
    for (int b = a + 1; b < num_humans_; ++b) {
      if (!agent_present(scene, world.step, b + 1)) continue;
      const double gap = surface_distance(scene, world, a + 1, b + 1);
      gaps_[a] = std::min(gaps_[a], gap);
      gaps_[b] = std::min(gaps_[b], gap);
    }
  }
}

void ObservationBuilder::temporal(const Scene&, const World& world, int human, float* out) const {
  const Vec2 dp = world.pos[0] - world.pos[human];
  const Vec2 dv = world.vel[0] - world.vel[human];
  out[0] = static_cast<float>(norm(dp));
  out[1] = static_cast<float>(dp.x);
  out[2] = static_cast<float>(dp.y);
  out[3] = static_cast<float>(dv.x);
  out[4] = static_cast<float>(dv.y);
  if (config_.neighbour_gap) out[5] = static_cast<float>(gaps_[human - 1]);
}

void ObservationBuilder::reset(const Scene& scene, const World& world) {
  num_humans_ = scene.num_humans();
  const int slots = config_.history + 1;
  const int width = config_.temporal_size();
  history_.assign(static_cast<size_t>(num_humans_) * slots * width, 0.0f);
  newest_ = 0;
  if (config_.neighbour_gap) measure_gaps(scene, world);
  for (int h = 0; h < num_humans_; ++h) {
    float* base = &history_[static_cast<size_t>(h) * slots * width];
    temporal(scene, world, h + 1, base);
    // The history starts as copies of the first observation.
    for (int s = 1; s < slots; ++s) {
      std::memcpy(base + s * width, base, width * sizeof(float));
    }
  }
  order_.resize(num_humans_);
  dist_.resize(num_humans_);
}

void ObservationBuilder::update(const Scene& scene, const World& world) {
  const int slots = config_.history + 1;
  const int width = config_.temporal_size();
  newest_ = (newest_ + 1) % slots;  // overwrite the oldest slot
  if (config_.neighbour_gap) measure_gaps(scene, world);
  for (int h = 0; h < num_humans_; ++h) {
    float* base = &history_[static_cast<size_t>(h) * slots * width];
    temporal(scene, world, h + 1, base + newest_ * width);
    // A recorded person who has just come into the scene: its history starts as copies of this
    // first observation, as everyone's does at an episode's start.
    if (is_recorded(scene, h + 1) && scene.tracks[h + 1].first_step == world.step) {
      for (int s = 0; s < slots; ++s) {
        if (s != newest_) {
          std::memcpy(base + s * width, base + newest_ * width, width * sizeof(float));
        }
      }
    }
  }
}

int ObservationBuilder::sort_rows(const Scene& scene, const World& world) const {
  // Farthest first, closest last; ties by index so the order is deterministic. Recorded people
  // not in the scene at this step are left out.
  int present = 0;
  for (int h = 0; h < num_humans_; ++h) {
    if (!agent_present(scene, world.step, h + 1)) continue;
    order_[present++] = h;
    dist_[h] = abs_sq(world.pos[0] - world.pos[h + 1]);
  }
  std::sort(order_.begin(), order_.begin() + present, [&](int a, int b) {
    return dist_[a] != dist_[b] ? dist_[a] > dist_[b] : a < b;
  });
  return present;
}

void ObservationBuilder::write_row_r_prox(const Scene& scene, const World& world,
                                          float* out) const {
  const int present = sort_rows(scene, world);
  const int used = std::min(present, config_.max_humans);
  const int pad = config_.max_humans - used;
  std::fill_n(out, pad, 0.0f);
  for (int r = 0; r < used; ++r) {
    out[pad + r] = static_cast<float>(scene.agents[order_[present - used + r] + 1].r_prox);
  }
}

void ObservationBuilder::write(const Scene& scene, const World& world, float* obs,
                               float* mask) const {
  const int slots = config_.history + 1;
  const int row = config_.row_size();
  const int max_rows = config_.max_humans;
  const AgentParams& robot = scene.agents[0];
  const double theta = world.robot_heading;
  const Vec2 dp_goal = robot.goal - world.pos[0];
  // The frame's angle: every vector is rotated by -angle (the world frame: no rotation).
  double angle = 0.0;
  if (config_.frame == ObservationFrame::kHeading) angle = theta;
  if (config_.frame == ObservationFrame::kGoal) angle = std::atan2(dp_goal.y, dp_goal.x);
  const bool rotate = config_.frame != ObservationFrame::kWorld;
  const double c = std::cos(-angle), s = std::sin(-angle);
  auto frame = [&](float x, float y, float* out) {
    if (rotate) {
      out[0] = static_cast<float>(c * x - s * y);
      out[1] = static_cast<float>(s * x + c * y);
    } else {
      out[0] = x;
      out[1] = y;
    }
  };

  const int present = sort_rows(scene, world);
  const int used = std::min(present, max_rows);
  const int skipped = present - used;  // the farthest humans beyond max_humans
  const int pad = max_rows - used;

  float robot_part[kRobotFeatures];
  robot_part[0] = static_cast<float>(norm(dp_goal));
  frame(static_cast<float>(dp_goal.x), static_cast<float>(dp_goal.y), &robot_part[1]);
  robot_part[3] = static_cast<float>(config_.frame == ObservationFrame::kGoal
                                         ? wrap_angle(theta - angle)
                                         : theta);
  robot_part[4] = static_cast<float>(robot.v_pref);
  robot_part[5] = static_cast<float>(robot.radius);

  // Padding rows carry the robot part (so o_0 is in every row, even with no humans) and zeros
  // for the human part; their mask is 0.
  for (int r = 0; r < pad; ++r) {
    float* out = obs + static_cast<size_t>(r) * row;
    std::memcpy(out, robot_part, sizeof(robot_part));
    std::memset(out + kRobotFeatures, 0, sizeof(float) * (row - kRobotFeatures));
    mask[r] = 0.0f;
  }
  for (int r = 0; r < used; ++r) {
    const int h = order_[skipped + r];
    float* out = obs + static_cast<size_t>(pad + r) * row;
    mask[pad + r] = 1.0f;
    std::memcpy(out, robot_part, sizeof(robot_part));
    const double r_i = scene.agents[h + 1].radius;
    out[kRobotFeatures] = static_cast<float>(r_i);
    out[kRobotFeatures + 1] = static_cast<float>(r_i + robot.radius);
    if (config_.reveal_r_prox) {
      out[kRobotFeatures + kHumanConstantFeatures] = static_cast<float>(scene.agents[h + 1].r_prox);
    }
    float* t = out + kRobotFeatures + config_.constant_size();
    const int width = config_.temporal_size();
    const float* hist = &history_[static_cast<size_t>(h) * slots * width];
    for (int j = 0; j < slots; ++j) {  // newest first: t, t-1, ..., t-k
      const float* src = hist + ((newest_ - j + slots) % slots) * width;
      t[0] = src[0];
      frame(src[1], src[2], &t[1]);
      frame(src[3], src[4], &t[3]);
      if (config_.neighbour_gap) t[kTemporalFeatures] = src[kTemporalFeatures];
      t += width;
    }
  }
  if (config_.normalize) {
    for (int r = 0; r < max_rows; ++r) {
      float* out = obs + static_cast<size_t>(r) * row;
      for (int k = 0; k < row; ++k) out[k] *= column_scale_[k];
    }
  }
}

void ObservationBuilder::save(BinaryWriter& out) const {
  out.put<int32_t>(num_humans_);
  out.put<int32_t>(newest_);
  out.put_vector(history_);
}

void ObservationBuilder::load(BinaryReader& in) {
  num_humans_ = in.get<int32_t>();
  newest_ = in.get<int32_t>();
  in.get_vector(&history_);
  const size_t expected =
      static_cast<size_t>(num_humans_) * (config_.history + 1) * config_.temporal_size();
  if (num_humans_ < 0 || newest_ < 0 || newest_ > config_.history || history_.size() != expected) {
    throw std::runtime_error("observation state does not match the observation config");
  }
  order_.resize(num_humans_);
  dist_.resize(num_humans_);
}

}  // namespace sinav

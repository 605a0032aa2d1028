#include "sinav/env/observation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace sinav {

const std::vector<std::string>& observation_frame_names() {
  static const std::vector<std::string> names = {"world", "heading", "goal"};
  return names;
}

ObservationBuilder::ObservationBuilder(const ObservationConfig& config) : config_(config) {
  column_scale_.assign(config_.row_size(), 1.0f);
  if (!config_.normalize) return;
  const float position = static_cast<float>(1.0 / ObservationConfig::kPositionScale);
  for (int k : {0, 1, 2}) column_scale_[k] = position;  // d_g, dp_g
  column_scale_[3] = static_cast<float>(1.0 / kPi);      // theta
  for (int j = 0; j <= config_.history; ++j) {
    const int t = kRobotFeatures + kHumanConstantFeatures + j * kTemporalFeatures;
    for (int k : {0, 1, 2}) column_scale_[t + k] = position;  // d, dp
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
}

void ObservationBuilder::reset(const Scene& scene, const World& world) {
  num_humans_ = scene.num_humans();
  const int slots = config_.history + 1;
  history_.assign(static_cast<size_t>(num_humans_) * slots * kTemporalFeatures, 0.0f);
  newest_ = 0;
  for (int h = 0; h < num_humans_; ++h) {
    float* base = &history_[static_cast<size_t>(h) * slots * kTemporalFeatures];
    temporal(scene, world, h + 1, base);
    // The history starts as copies of the first observation.
    for (int s = 1; s < slots; ++s) {
      std::memcpy(base + s * kTemporalFeatures, base, kTemporalFeatures * sizeof(float));
    }
  }
  order_.resize(num_humans_);
  dist_.resize(num_humans_);
}

void ObservationBuilder::update(const Scene& scene, const World& world) {
  const int slots = config_.history + 1;
  newest_ = (newest_ + 1) % slots;  // overwrite the oldest slot
  for (int h = 0; h < num_humans_; ++h) {
    float* base = &history_[static_cast<size_t>(h) * slots * kTemporalFeatures];
    temporal(scene, world, h + 1, base + newest_ * kTemporalFeatures);
    // A recorded person who has just come into the scene: its history starts as copies of this
    // first observation, as everyone's does at an episode's start.
    if (is_recorded(scene, h + 1) && scene.tracks[h + 1].first_step == world.step) {
      for (int s = 0; s < slots; ++s) {
        if (s != newest_) {
          std::memcpy(base + s * kTemporalFeatures, base + newest_ * kTemporalFeatures,
                      kTemporalFeatures * sizeof(float));
        }
      }
    }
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
    float* t = out + kRobotFeatures + kHumanConstantFeatures;
    const float* hist = &history_[static_cast<size_t>(h) * slots * kTemporalFeatures];
    for (int j = 0; j < slots; ++j) {  // newest first: t, t-1, ..., t-k
      const float* src = hist + ((newest_ - j + slots) % slots) * kTemporalFeatures;
      t[0] = src[0];
      frame(src[1], src[2], &t[1]);
      frame(src[3], src[4], &t[3]);
      t += kTemporalFeatures;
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
      static_cast<size_t>(num_humans_) * (config_.history + 1) * kTemporalFeatures;
  if (num_humans_ < 0 || newest_ < 0 || newest_ > config_.history || history_.size() != expected) {
    throw std::runtime_error("observation state does not match the observation config");
  }
  order_.resize(num_humans_);
  dist_.resize(num_humans_);
}

}  // namespace sinav

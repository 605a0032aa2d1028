// Saving and restoring the env state (checkpoints). Every field of Scene and World is written, so
// a restored env continues bit for bit.
#include <stdexcept>

#include "sinav/env.h"
#include "sinav/io/binary.h"
#include "sinav/vec_env.h"

namespace sinav {
namespace {

constexpr uint32_t kEnvTag = 0x53454E56;     // "SENV"
constexpr uint32_t kVecEnvTag = 0x53564543;  // "SVEC"
constexpr uint32_t kStateVersion = 2;  // 2: World::legs, SimConfig's human rules

void save_scene(const Scene& s, BinaryWriter& out) {
  out.put_string(s.name);
  out.put(s.config);
  out.put_vector(s.agents);
  out.put(s.time_limit);
}

void load_scene(Scene* s, BinaryReader& in) {
  s->name = in.get_string();
  s->config = in.get<SimConfig>();
  in.get_vector(&s->agents, 1 << 20);
  s->time_limit = in.get<double>();
  if (s->agents.empty()) throw std::runtime_error("env state is corrupt (no robot)");
}

void save_world(const World& w, BinaryWriter& out) {
  out.put(w.time);
  out.put(w.step);
  out.put_vector(w.pos);
  out.put_vector(w.vel);
  out.put_vector(w.at_goal);
  out.put_vector(w.path_length);
  out.put_vector(w.arrival_time);
  out.put_vector(w.legs);
  out.put(w.robot_heading);
}

void load_world(World* w, BinaryReader& in) {
  w->time = in.get<double>();
  w->step = in.get<int64_t>();
  in.get_vector(&w->pos);
  in.get_vector(&w->vel);
  in.get_vector(&w->at_goal);
  in.get_vector(&w->path_length);
  in.get_vector(&w->arrival_time);
  in.get_vector(&w->legs);
  w->robot_heading = in.get<double>();
  const size_t n = w->pos.size();
  if (w->vel.size() != n || w->at_goal.size() != n || w->path_length.size() != n ||
      w->arrival_time.size() != n || w->legs.size() != n) {
    throw std::runtime_error("env state is corrupt (world columns differ in length)");
  }
}

void save_info(const StepInfo& info, BinaryWriter& out) {
  out.put(info.reward);
  out.put_vector(info.events.robot_collisions);
  out.put_vector(info.events.robot_violations);
  out.put(info.events.human_collisions);
  out.put(info.events.human_violations);
  out.put(info.events.robot_at_goal);
  out.put(info.events.min_robot_surface);
  out.put(info.end);
  out.put(info.invalid_action_components);
  out.put(info.episode);
}

void load_info(StepInfo* info, BinaryReader& in) {
  info->reward = in.get<RewardTerms>();
  in.get_vector(&info->events.robot_collisions);
  in.get_vector(&info->events.robot_violations);
  info->events.human_collisions = in.get<int>();
  info->events.human_violations = in.get<int>();
  info->events.robot_at_goal = in.get<bool>();
  info->events.min_robot_surface = in.get<double>();
  info->end = in.get<EpisodeEnd>();
  info->invalid_action_components = in.get<int>();
  info->episode = in.get<EpisodeSummary>();
}

}  // namespace

void Env::save_state(BinaryWriter& out) const {
  out.put(kEnvTag);
  out.put<int32_t>(config_.observation.history);
  out.put<int32_t>(config_.observation.max_humans);
  save_scene(scene_, out);
  save_world(world_, out);
  observation_.save(out);
  save_info(info_, out);
  out.put(goal_dist_);
}

void Env::load_state(BinaryReader& in) {
  in.expect_tag(kEnvTag, "env tag");
  const int history = in.get<int32_t>();
  const int max_humans = in.get<int32_t>();
  if (history != config_.observation.history || max_humans != config_.observation.max_humans) {
    throw std::runtime_error("env state was saved with observation history " +
                             std::to_string(history) + ", max_humans " +
                             std::to_string(max_humans) + "; this env has " +
                             std::to_string(config_.observation.history) + ", " +
                             std::to_string(config_.observation.max_humans));
  }
  load_scene(&scene_, in);
  load_world(&world_, in);
  if (world_.num_agents() != scene_.num_agents()) {
    throw std::runtime_error("env state is corrupt (world and scene differ in agents)");
  }
  observation_.load(in);
  load_info(&info_, in);
  goal_dist_ = in.get<double>();
}

std::string VecEnv::save_state() const {
  BinaryWriter out;
  out.put(kVecEnvTag);
  out.put(kStateVersion);
  out.put<int32_t>(num_envs());
  out.put_vector(seeds_);
  out.put_vector(episodes_);
  for (int i = 0; i < num_envs(); ++i) {
    envs_[i].save_state(out);
    save_info(infos_[i], out);  // may be the final info of an episode that auto-reset
  }
  out.put_vector(obs_);
  out.put_vector(mask_);
  out.put_vector(final_obs_);
  out.put_vector(final_mask_);
  out.put_vector(reward_);
  out.put_vector(terminated_);
  out.put_vector(truncated_);
  return out.data();
}

void VecEnv::load_state(const std::string& state) {
  BinaryReader in(state);
  in.expect_tag(kVecEnvTag, "vec env tag");
  if (in.get<uint32_t>() != kStateVersion) throw std::runtime_error("env state has another version");
  const int n = in.get<int32_t>();
  if (n != num_envs()) {
    throw std::runtime_error("env state holds " + std::to_string(n) + " envs; this run has " +
                             std::to_string(num_envs()));
  }
  in.get_vector(&seeds_);
  in.get_vector(&episodes_);
  for (int i = 0; i < n; ++i) {
    envs_[i].load_state(in);
    load_info(&infos_[i], in);
  }
  const size_t obs = obs_.size(), rows = mask_.size();
  in.get_vector(&obs_);
  in.get_vector(&mask_);
  in.get_vector(&final_obs_);
  in.get_vector(&final_mask_);
  in.get_vector(&reward_);
  in.get_vector(&terminated_);
  in.get_vector(&truncated_);
  if (obs_.size() != obs || mask_.size() != rows || final_obs_.size() != obs ||
      seeds_.size() != static_cast<size_t>(n) || episodes_.size() != static_cast<size_t>(n) ||
      !in.at_end()) {
    throw std::runtime_error("env state is corrupt (buffer sizes)");
  }
}

}  // namespace sinav

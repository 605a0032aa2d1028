// Saving and restoring the env state (checkpoints). Every field of Scene and World is written, so
// a restored env continues bit for bit. Fields go one by one (never a struct's raw bytes, whose
// padding is undefined), so two identical runs write identical bytes; enums are range-checked on
// load.
#include <stdexcept>

#include "sinav/base/binary.h"
#include "sinav/base/binary_fields.h"
#include "sinav/env/env.h"
#include "sinav/env/vec_env.h"

namespace sinav {
namespace {

constexpr uint32_t kEnvTag = 0x53454E56;     // "SENV"
// An env whose scene has recorded tracks (Scene::tracks) after its agents: the other scenes'
// bytes stay what they were.
constexpr uint32_t kRecordedEnvTag = 0x53454E52;  // "SENR"
constexpr uint32_t kVecEnvTag = 0x53564543;  // "SVEC"
constexpr uint32_t kStateVersion = 6;  // 6: the reward's time term; 5: SimConfig by its field
                                       // table, the ledger by its member list; 4: entries and
                                       // robot-human distances in the events; 3: field by field;
                                       // 2: World::legs

template <typename E>
void put_enum(BinaryWriter& out, E e) {
  out.put<int32_t>(static_cast<int32_t>(e));
}

template <typename E>
E get_enum(BinaryReader& in, E last, const char* what) {
  const int32_t v = in.get<int32_t>();
  if (v < 0 || v > static_cast<int32_t>(last)) {
    throw std::runtime_error(std::string("env state is corrupt (") + what + ")");
  }
  return static_cast<E>(v);
}

void save_scene(const Scene& s, BinaryWriter& out) {
  out.put_string(s.name);
  write_fields(s.config, out);  // SimConfig and AgentParams by their field tables
  out.put<uint64_t>(s.agents.size());
  for (const AgentParams& a : s.agents) write_fields(a, out);
  out.put(s.time_limit);
}

void save_tracks(const std::vector<Track>& tracks, BinaryWriter& out) {
  out.put<uint64_t>(tracks.size());
  for (const Track& t : tracks) {
    out.put(t.first_step);
    out.put_vector(t.pos);
  }
}

void load_tracks(std::vector<Track>* tracks, size_t agents, BinaryReader& in) {
  const uint64_t n = in.get<uint64_t>();
  if (n != agents) throw std::runtime_error("env state is corrupt (track count)");
  tracks->assign(n, Track{});
  for (Track& t : *tracks) {
    t.first_step = in.get<int64_t>();
    in.get_vector(&t.pos);
    if (t.first_step < 0) throw std::runtime_error("env state is corrupt (track start)");
  }
}

void load_scene(Scene* s, BinaryReader& in) {
  s->name = in.get_string();
  s->config = read_fields<SimConfig>(in);
  const uint64_t n = in.get<uint64_t>();
  if (n == 0 || n > (1u << 20)) throw std::runtime_error("env state is corrupt (agent count)");
  s->agents.clear();
  for (uint64_t i = 0; i < n; ++i) s->agents.push_back(read_fields<AgentParams>(in));
  s->time_limit = in.get<double>();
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

void save_reward_terms(const RewardTerms& t, BinaryWriter& out) {
  for (double v : {t.terminal, t.progress, t.time, t.social, t.velocity, t.proxemic, t.total}) {
    out.put(v);
  }
  out.put<int32_t>(t.humans_in_range);
}

RewardTerms load_reward_terms(BinaryReader& in) {
  RewardTerms t;
  for (double* v :
       {&t.terminal, &t.progress, &t.time, &t.social, &t.velocity, &t.proxemic, &t.total}) {
    *v = in.get<double>();
  }
  t.humans_in_range = in.get<int32_t>();
  return t;
}

// The ledger by its member list (env/episode.h).
void put_member(BinaryWriter& out, EpisodeEnd v) { put_enum(out, v); }
void put_member(BinaryWriter& out, int v) { out.put<int32_t>(v); }
void put_member(BinaryWriter& out, double v) { out.put(v); }
void get_member(BinaryReader& in, EpisodeEnd* v) {
  *v = get_enum(in, EpisodeEnd::kTimeout, "episode end");
}
void get_member(BinaryReader& in, int* v) { *v = in.get<int32_t>(); }
void get_member(BinaryReader& in, double* v) { *v = in.get<double>(); }

void save_ledger(const EpisodeLedger& e, BinaryWriter& out) {
#define SINAV_MEMBER(type, member, name) put_member(out, e.member);
  SINAV_EPISODE_LEDGER_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
}

EpisodeLedger load_ledger(BinaryReader& in) {
  EpisodeLedger e;
#define SINAV_MEMBER(type, member, name) get_member(in, &e.member);
  SINAV_EPISODE_LEDGER_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
  return e;
}

void save_info(const StepInfo& info, BinaryWriter& out) {
  save_reward_terms(info.reward, out);
  out.put_vector(info.events.robot_collisions);
  out.put_vector(info.events.robot_violations);
  out.put_vector(info.events.robot_entries);
  out.put_vector(info.events.robot_surface);
  out.put_vector(info.events.robot_surface_before);
  out.put(info.events.human_collisions);
  out.put(info.events.human_violations);
  out.put<uint8_t>(info.events.robot_at_goal ? 1 : 0);
  out.put(info.events.min_robot_surface);
  put_enum(out, info.end);
  out.put<int32_t>(info.invalid_action_components);
  save_ledger(info.episode, out);
}

void load_info(StepInfo* info, BinaryReader& in) {
  info->reward = load_reward_terms(in);
  in.get_vector(&info->events.robot_collisions);
  in.get_vector(&info->events.robot_violations);
  in.get_vector(&info->events.robot_entries);
  in.get_vector(&info->events.robot_surface);
  in.get_vector(&info->events.robot_surface_before);
  info->events.human_collisions = in.get<int>();
  info->events.human_violations = in.get<int>();
  info->events.robot_at_goal = in.get<uint8_t>() != 0;
  info->events.min_robot_surface = in.get<double>();
  info->end = get_enum(in, EpisodeEnd::kTimeout, "episode end");
  info->invalid_action_components = in.get<int32_t>();
  info->episode = load_ledger(in);
}

}  // namespace

void Env::save_state(BinaryWriter& out) const {
  out.put(scene_.tracks.empty() ? kEnvTag : kRecordedEnvTag);
  out.put<int32_t>(config_.observation.history);
  out.put<int32_t>(config_.observation.max_humans);
  save_scene(scene_, out);
  if (!scene_.tracks.empty()) save_tracks(scene_.tracks, out);
  save_world(world_, out);
  observation_.save(out);
  save_info(info_, out);
  out.put(goal_dist_);
}

void Env::load_state(BinaryReader& in) {
  const uint32_t tag = in.get<uint32_t>();
  if (tag != kEnvTag && tag != kRecordedEnvTag) {
    throw std::runtime_error("state data is corrupt (env tag)");
  }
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
  scene_.tracks.clear();
  if (tag == kRecordedEnvTag) load_tracks(&scene_.tracks, scene_.agents.size(), in);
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

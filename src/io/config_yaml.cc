// Strict reading of experiment configs (docs/configs.md). The file is parsed into a YAML tree,
// the --set overrides are written into that tree (their nodes labelled, so errors name the
// override), and then every section is read by a StrictMap: unknown keys, wrong types and values
// outside the ranges of config_ranges.h are errors naming the place, the key path and what is
// allowed. Last, ExperimentConfig::validate() checks what spans fields.
#include "sinav/io/config_yaml.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "../env/config_ranges.h"
#include "sim_config_yaml.h"
#include "yaml_strict.h"

namespace sinav {
namespace {

namespace cr = config_ranges;
using io::NodeOrigins;
using io::StrictMap;

const std::vector<std::string> kSections = {"scenario", "sim",    "observation", "reward",
                                            "env",      "policy", "ppo",         "train"};

const char* weighting_name(SocialWeighting w) {
  return w == SocialWeighting::kUniform ? "uniform" : "inverse_distance";
}

const char* invalid_action_name(InvalidActionPolicy p) {
  return p == InvalidActionPolicy::kReject ? "reject" : "zero";
}

bool is_scene_path(const std::string& name) {
  auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends_with(".yaml") || ends_with(".yml");
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  return n.IsSequence() ? "a list" : "a map";
}

// ---------------------------------------------------------------------------------------------
// Typed readers on top of StrictMap (absent or null keys keep the fallback).

double real(StrictMap& m, const char* key, double fallback, const cr::Real& r) {
  return m.number(key, fallback, r.lo, r.hi, r.allowed);
}

enum class IntParse { kOk, kNotInteger, kTooLarge };

// A plain integer, or a number with an integral value (2e6, 2048.0).
IntParse to_int64(const std::string& s, int64_t* out) {
  if (s.empty()) return IntParse::kNotInteger;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() && *end == '\0') {
    if (errno == ERANGE) return IntParse::kTooLarge;
    *out = v;
    return IntParse::kOk;
  }
  const double d = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(d) || d != std::floor(d)) {
    return IntParse::kNotInteger;
  }
  if (std::fabs(d) > 9.0e15) return IntParse::kTooLarge;
  *out = static_cast<int64_t>(d);
  return IntParse::kOk;
}

int64_t integer(StrictMap& m, const char* key, int64_t fallback, const cr::Int& r) {
  const YAML::Node n = m.node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  int64_t v = 0;
  const IntParse p = n.IsScalar() ? to_int64(n.Scalar(), &v) : IntParse::kNotInteger;
  if (p == IntParse::kNotInteger) m.fail(n, key, "expected an integer, got '" + describe(n) + "'");
  if (p == IntParse::kTooLarge || !r.contains(v)) {
    m.fail(n, key, n.Scalar() + " is out of range (allowed: " + r.allowed() + ")");
  }
  return v;
}

int integer32(StrictMap& m, const char* key, int fallback, const cr::Int& r) {
  return static_cast<int>(integer(m, key, fallback, r));
}

// Any unsigned 64-bit value.
uint64_t unsigned64(StrictMap& m, const char* key, uint64_t fallback) {
  const YAML::Node n = m.node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  if (digits) {
    errno = 0;
    const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
    if (errno == ERANGE) m.fail(n, key, s + " is out of range (allowed: 0 to 2^64 - 1)");
    return v;
  }
  int64_t v = 0;
  const IntParse p = n.IsScalar() ? to_int64(s, &v) : IntParse::kNotInteger;
  if (p == IntParse::kNotInteger) m.fail(n, key, "expected an integer, got '" + describe(n) + "'");
  if (p == IntParse::kTooLarge || v < 0) {
    m.fail(n, key, s + " is out of range (allowed: 0 to 2^64 - 1)");
  }
  return static_cast<uint64_t>(v);
}

// [min, max], both in range.
void interval(StrictMap& m, const char* key, const cr::Real& r, double* lo, double* hi) {
  const YAML::Node n = m.node(key);
  if (!n.IsDefined() || n.IsNull()) return;
  double a = 0.0, b = 0.0;
  if (!n.IsSequence() || n.size() != 2 || !YAML::convert<double>::decode(n[0], a) ||
      !YAML::convert<double>::decode(n[1], b) || !std::isfinite(a) || !std::isfinite(b)) {
    m.fail(n, key, "expected a list [min, max] of two numbers, got '" + describe(n) + "'");
  }
  std::ostringstream value;
  value << "[" << a << ", " << b << "]";
  if (!r.contains(a) || !r.contains(b)) {
    m.fail(n, key, value.str() + " is out of range (allowed: min and max in " + r.allowed + ")");
  }
  if (a > b) m.fail(n, key, value.str() + " has min > max (allowed: [min, max] with min <= max)");
  *lo = a;
  *hi = b;
}

std::vector<int> layers(StrictMap& m, const char* key, const std::vector<int>& fallback) {
  const YAML::Node n = m.node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsSequence()) {
    m.fail(n, key, "expected a list of layer widths like [256, 256], got '" + describe(n) + "'");
  }
  if (!cr::kNumLayers.contains(static_cast<int64_t>(n.size()))) {
    m.fail(
        n, key,
        "has " + std::to_string(n.size()) + " layers (allowed: " + cr::kNumLayers.allowed() + ")");
  }
  std::vector<int> out;
  for (size_t i = 0; i < n.size(); ++i) {
    int64_t w = 0;
    const IntParse p = n[i].IsScalar() ? to_int64(n[i].Scalar(), &w) : IntParse::kNotInteger;
    if (p != IntParse::kOk || !cr::kLayerWidth.contains(w)) {
      m.fail(n[i], key,
             "layer " + std::to_string(i) + " is '" + describe(n[i]) +
                 "' (allowed: integer widths " + cr::kLayerWidth.allowed() + ")");
    }
    out.push_back(static_cast<int>(w));
  }
  return out;
}

// Keys that make no sense for the chosen scenario are errors, not silently ignored.
void reject(StrictMap& m, const std::vector<const char*>& keys, const std::string& why) {
  for (const char* key : keys) {
    const YAML::Node n = m.node(key);
    if (n.IsDefined() && !n.IsNull()) m.fail(n, key, why);
  }
}

// ---------------------------------------------------------------------------------------------
// Sections.

void read_scenario(StrictMap& m, const std::string& source, ScenarioSpec* spec) {
  const YAML::Node name_node = m.node("name");
  const std::string name = m.text("name", "circle_crossing");
  const bool humans_given = m.has("humans");
  const int humans = integer32(m, "humans", -1, cr::kHumans);

  if (is_scene_path(name)) {
    // Relative to the config file; an override's path is relative to the working directory.
    std::filesystem::path path(name);
    const bool from_override = m.origins() != nullptr && m.origins()->find(name_node) != nullptr;
    if (path.is_relative() && !from_override) {
      path = std::filesystem::path(source).parent_path() / path;
    }
    path = std::filesystem::absolute(path).lexically_normal();
    try {
      *spec = scenario_by_name(path.string());
    } catch (const std::exception& e) {
      m.fail(name_node, "name", std::string("cannot use the scene file: ") + e.what());
    }
    const int file_humans = scenario_num_humans(*spec);
    if (humans_given && humans != file_humans) {
      m.fail(m.node("humans"), "humans",
             std::to_string(humans) + " does not match the scene file, which has " +
                 std::to_string(file_humans) + " humans");
    }
    reject(m,
           {"humans_distribution", "robot", "circle_radius", "goals", "goal_noise",
            "min_goal_distance", "min_separation", "square_width"},
           "does not apply to a scene file (the file fixes every agent)");
    m.finish();
    return;
  }

  bool known = false;
  for (const std::string& n : scenario_names()) known = known || n == name;
  if (!known) {
    m.fail(name_node, "name",
           "'" + name + "' is not allowed (allowed: " + join(scenario_names()) +
               ", or a scene file path ending in .yaml)");
  }
  *spec = scenario_by_name(name);

  StrictMap hd = m.child("humans_distribution");
  HumanDistribution& h = spec->humans;
  interval(hd, "v_pref", cr::kHumanVPref, &h.v_pref_min, &h.v_pref_max);
  interval(hd, "cooperation", cr::kCooperation, &h.cooperation_min, &h.cooperation_max);
  interval(hd, "r_prox", cr::kRProx, &h.r_prox_min, &h.r_prox_max);
  h.radius = real(hd, "radius", h.radius, cr::kAgentRadius);
  hd.finish();

  StrictMap robot = m.child("robot");
  spec->robot.radius = real(robot, "radius", spec->robot.radius, cr::kAgentRadius);
  spec->robot.v_pref = real(robot, "v_pref", spec->robot.v_pref, cr::kRobotVPref);
  robot.finish();

  const std::string for_what = " (scenario.name is '" + name + "')";
  if (auto* c = std::get_if<CircleCrossing>(&spec->kind)) {
    if (humans_given) c->num_humans = humans;
    c->radius = real(m, "circle_radius", c->radius, cr::kCircleRadius);
    const std::string goals = m.text("goals", circle_goals_name(c->goals), {"antipodal", "uniform"});
    c->goals = goals == "antipodal" ? CircleGoals::kAntipodal : CircleGoals::kUniform;
    c->goal_noise = real(m, "goal_noise", c->goal_noise, cr::kGoalNoise);
    c->min_goal_distance =
        real(m, "min_goal_distance", c->min_goal_distance, cr::kMinGoalDistance);
    c->min_separation = real(m, "min_separation", c->min_separation, cr::kMinSeparation);
    reject(m, {"square_width"}, "applies only to square_crossing" + for_what);
  } else if (auto* s = std::get_if<SquareCrossing>(&spec->kind)) {
    if (humans_given) s->num_humans = humans;
    s->width = real(m, "square_width", s->width, cr::kSquareWidth);
    s->min_separation = real(m, "min_separation", s->min_separation, cr::kMinSeparation);
    reject(m, {"circle_radius", "goals", "goal_noise", "min_goal_distance"},
           "applies only to circle_crossing*" + for_what);
  } else {  // passing: a fixed layout
    if (humans_given && humans != 2) {
      m.fail(m.node("humans"), "humans",
             std::to_string(humans) + " is not allowed (allowed: 2; " + name +
                 " has exactly 2 humans)");
    }
    reject(m,
           {"circle_radius", "goals", "goal_noise", "min_goal_distance", "min_separation",
            "square_width"},
           "does not apply to the fixed passing layout" + for_what);
  }
  m.finish();
}

void read_observation(StrictMap& m, int num_humans, ObservationConfig* o) {
  o->history = integer32(m, "history", o->history, cr::kHistory);
  o->max_humans = integer32(m, "max_humans", std::max(1, num_humans), cr::kMaxHumans);
  o->ego_frame = m.boolean("ego_frame", o->ego_frame);
  o->normalize = m.boolean("normalize", o->normalize);
  m.finish();
}

void read_reward(StrictMap& m, RewardModel* model, RewardWeights* w) {
  *model = parse_reward_model(m.text("model", reward_model_name(*model), reward_model_names()));
  const std::string weighting =
      m.text("weighting", weighting_name(w->weighting), {"uniform", "inverse_distance"});
  w->weighting =
      weighting == "uniform" ? SocialWeighting::kUniform : SocialWeighting::kInverseDistance;
  w->goal = real(m, "R_g", w->goal, cr::kRewardWeight);
  w->collision = real(m, "R_c", w->collision, cr::kRewardWeight);
  w->timeout = real(m, "R_time", w->timeout, cr::kRewardWeight);
  w->progress_gain = real(m, "R_gd1", w->progress_gain, cr::kRewardWeight);
  w->progress_loss = real(m, "R_gd2", w->progress_loss, cr::kRewardWeight);
  w->velocity = real(m, "R_v", w->velocity, cr::kRewardWeight);
  w->proxemic = real(m, "R_prox", w->proxemic, cr::kRewardWeight);
  w->r_si = real(m, "r_si", w->r_si, cr::kRSi);
  w->robot_r_prox = real(m, "r_0prox", w->robot_r_prox, cr::kRobotRProx);
  w->nav_velocity = real(m, "R_vpref", w->nav_velocity, cr::kRewardWeight);
  m.finish();
}

void read_env(StrictMap& m, InvalidActionPolicy* p) {
  const std::string v = m.text("invalid_action", invalid_action_name(*p), {"reject", "zero"});
  *p = v == "reject" ? InvalidActionPolicy::kReject : InvalidActionPolicy::kZero;
  m.finish();
}

void read_policy(StrictMap& m, PolicyConfig* p) {
  p->lstm_hidden = integer32(m, "lstm_hidden", p->lstm_hidden, cr::kLayerWidth);
  p->policy_layers = layers(m, "policy_layers", p->policy_layers);
  p->value_layers = layers(m, "value_layers", p->value_layers);
  p->activation = m.text("activation", p->activation, {"relu", "tanh"});
  p->log_std_init = real(m, "log_std_init", p->log_std_init, cr::kLogStdInit);
  m.finish();
}

void read_ppo(StrictMap& m, PpoConfig* p) {
  p->learning_rate = real(m, "learning_rate", p->learning_rate, cr::kLearningRate);
  p->n_steps = integer32(m, "n_steps", p->n_steps, cr::kNSteps);
  p->batch_size = integer32(m, "batch_size", p->batch_size, cr::kBatchSize);
  p->n_epochs = integer32(m, "n_epochs", p->n_epochs, cr::kNEpochs);
  p->gamma = real(m, "gamma", p->gamma, cr::kUnit);
  p->gae_lambda = real(m, "gae_lambda", p->gae_lambda, cr::kUnit);
  p->clip_range = real(m, "clip_range", p->clip_range, cr::kClipRange);
  p->vf_coef = real(m, "vf_coef", p->vf_coef, cr::kLossCoef);
  p->ent_coef = real(m, "ent_coef", p->ent_coef, cr::kLossCoef);
  p->max_grad_norm = real(m, "max_grad_norm", p->max_grad_norm, cr::kMaxGradNorm);
  p->normalize_advantage = m.boolean("normalize_advantage", p->normalize_advantage);
  m.finish();
}

void read_train(StrictMap& m, TrainConfig* t) {
  t->total_steps = integer(m, "total_steps", t->total_steps, cr::kTotalSteps);
  t->num_envs = integer32(m, "num_envs", t->num_envs, cr::kNumEnvs);
  t->threads = integer32(m, "threads", t->threads, cr::kThreads);
  t->seed = unsigned64(m, "seed", t->seed);
  t->checkpoint_every = integer(m, "checkpoint_every", t->checkpoint_every, cr::kCheckpointEvery);
  t->reward_warmup_steps =
      integer(m, "reward_warmup_steps", t->reward_warmup_steps, cr::kRewardWarmupSteps);
  t->world_warmup_steps =
      integer(m, "world_warmup_steps", t->world_warmup_steps, cr::kRewardWarmupSteps);
  t->world_warmup_start =
      integer(m, "world_warmup_start", t->world_warmup_start, cr::kRewardWarmupSteps);
  const std::string backend =
      m.text("backend", train_backend_name(t->backend), {"fused", "torch"});
  t->backend = backend == "fused" ? TrainBackend::kFused : TrainBackend::kTorch;
  m.finish();
}

// ---------------------------------------------------------------------------------------------
// Overrides.

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

YAML::Node const_child(const YAML::Node& map, const std::string& key) {
  return map[key];  // const operator[]: never inserts
}

void label_key(const YAML::Node& map, const std::string& key, const std::string& label,
               NodeOrigins* origins) {
  for (const auto& kv : map) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) origins->add(kv.first, label);
  }
}

// Writes one "a.b.c=value" into the tree, creating the maps on the way.
void apply_override(YAML::Node root, const std::string& file, const std::string& text,
                    NodeOrigins* origins) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) {
    throw std::invalid_argument("--set " + text + ": expected key.path=value");
  }
  const std::string key = trim(text.substr(0, eq));
  const std::string value = trim(text.substr(eq + 1));
  const std::string label = "--set " + key;
  std::vector<std::string> parts;
  for (size_t b = 0;;) {
    const size_t dot = key.find('.', b);
    parts.push_back(key.substr(b, dot == std::string::npos ? std::string::npos : dot - b));
    if (dot == std::string::npos) break;
    b = dot + 1;
  }
  for (const std::string& p : parts) {
    if (p.empty()) throw std::invalid_argument(label + ": empty key in '" + key + "'");
  }
  if (value.empty())
    throw std::invalid_argument(label + ": missing value (write " + key + "=VALUE)");
  YAML::Node value_node;
  try {
    value_node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(label + ": malformed value '" + value + "': " + e.msg);
  }
  origins->add(value_node, label);

  YAML::Node cur = root;
  std::string prefix;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    prefix += (prefix.empty() ? "" : ".") + parts[i];
    const YAML::Node existing = const_child(cur, parts[i]);
    if (existing.IsDefined() && !existing.IsNull() && !existing.IsMap()) {
      throw std::invalid_argument(label + ": cannot set '" + key + "': '" + prefix +
                                  "' is not a map (" +
                                  io::located(file, existing, "'" + describe(existing) + "')"));
    }
    if (!existing.IsDefined() || existing.IsNull()) {
      const bool new_key = !existing.IsDefined();
      YAML::Node map(YAML::NodeType::Map);
      origins->add(map, label);
      cur[parts[i]] = map;
      if (new_key) label_key(cur, parts[i], label, origins);
    }
    YAML::Node next = cur[parts[i]];
    cur.reset(next);  // rebind the handle; `cur = next` would overwrite the tree
  }
  const bool new_key = !const_child(cur, parts.back()).IsDefined();
  cur[parts.back()] = value_node;
  if (new_key) label_key(cur, parts.back(), label, origins);
}

// The node at "a.b.c" (for placing an error of validate()), if there is one.
std::optional<YAML::Node> find_path(const YAML::Node& root, const std::string& path) {
  YAML::Node cur = root;
  size_t b = 0;
  while (true) {
    if (!cur.IsMap()) return std::nullopt;
    const size_t dot = path.find('.', b);
    const YAML::Node next =
        const_child(cur, path.substr(b, dot == std::string::npos ? std::string::npos : dot - b));
    if (!next.IsDefined()) return std::nullopt;
    cur.reset(next);
    if (dot == std::string::npos) return cur;
    b = dot + 1;
  }
}

// ---------------------------------------------------------------------------------------------
// Writing.

// The shortest text that reads back as the same double.
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string int_list(const std::vector<int>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "]";
}

std::string pair(double a, double b) { return "[" + num(a) + ", " + num(b) + "]"; }

void write_scenario(std::ostream& o, const ScenarioSpec& spec) {
  const auto* file = std::get_if<FileScenario>(&spec.kind);
  o << "scenario:\n";
  o << "  name: " << (file ? quoted(file->path) : spec.name) << "\n";
  o << "  humans: " << scenario_num_humans(spec) << "\n";
  if (file) return;  // the file fixes every agent
  const HumanDistribution& h = spec.humans;
  o << "  humans_distribution:\n";
  o << "    v_pref: " << pair(h.v_pref_min, h.v_pref_max) << "  # m/s, U[min, max]\n";
  o << "    cooperation: " << pair(h.cooperation_min, h.cooperation_max) << "  # U[min, max]\n";
  o << "    r_prox: " << pair(h.r_prox_min, h.r_prox_max) << "  # m, U[min, max]\n";
  o << "    radius: " << num(h.radius) << "  # m\n";
  o << "  robot:\n";
  o << "    radius: " << num(spec.robot.radius) << "  # m\n";
  o << "    v_pref: " << num(spec.robot.v_pref) << "  # m/s\n";
  if (const auto* c = std::get_if<CircleCrossing>(&spec.kind)) {
    o << "  circle_radius: " << num(c->radius) << "  # m\n";
    o << "  goals: " << circle_goals_name(c->goals) << "\n";
    o << "  goal_noise: " << num(c->goal_noise) << "  # m, antipodal goals\n";
    o << "  min_goal_distance: " << num(c->min_goal_distance) << "  # m, uniform goals\n";
    o << "  min_separation: " << num(c->min_separation) << "  # m\n";
  } else if (const auto* s = std::get_if<SquareCrossing>(&spec.kind)) {
    o << "  square_width: " << num(s->width) << "  # m\n";
    o << "  min_separation: " << num(s->min_separation) << "  # m\n";
  }
}

void write_sim(std::ostream& o, const SimConfig& c) {
  o << "sim:\n";
  o << "  dt: " << num(c.dt) << "  # s\n";
  o << "  time_horizon: " << num(c.time_horizon) << "  # s\n";
  o << "  neighbor_dist: " << num(c.neighbor_dist) << "  # m\n";
  o << "  safety_margin: " << num(c.safety_margin) << "  # m\n";
  o << "  goal_tolerance: " << num(c.goal_tolerance) << "  # m\n";
  o << "  robot_cooperation: " << num(c.robot_cooperation) << "\n";
  o << "  grid_threshold: " << c.grid_threshold << "  # agents\n";
  o << "  kinematics: " << (c.kinematics == Kinematics::kUnicycle ? "unicycle" : "holonomic")
    << "\n";
  o << "  time_limit_ratio: " << num(c.time_limit_ratio) << "  # x |goal - start| / v_pref\n";
  o << "  time_limit_extra: " << num(c.time_limit_extra) << "  # s\n";
  o << "  human_robot_space: " << num(c.human_robot_space) << "  # share of r_prox kept from the robot\n";
  o << "  human_robot_horizon: " << num(c.human_robot_horizon) << "  # s\n";
  o << "  human_human_space: " << human_human_space_name(c.human_human_space) << "\n";
  o << "  human_at_goal: " << human_at_goal_name(c.human_at_goal) << "\n";
}

}  // namespace

std::string experiment_config_to_yaml(const ExperimentConfig& cfg) {
  const EnvConfig& env = cfg.env;
  std::ostringstream o;
  o << "# sinav experiment config, fully resolved (every key; see docs/configs.md).\n";
  write_scenario(o, env.scenario);
  const auto* file = std::get_if<FileScenario>(&env.scenario.kind);
  write_sim(o, file && file->scene ? file->scene->config : env.scenario.sim);
  o << "observation:\n";
  o << "  history: " << env.observation.history << "\n";
  o << "  max_humans: " << env.observation.max_humans << "\n";
  o << "  ego_frame: " << (env.observation.ego_frame ? "true" : "false") << "\n";
  o << "  normalize: " << (env.observation.normalize ? "true" : "false") << "\n";
  const RewardWeights& w = env.reward;
  o << "reward:\n";
  o << "  model: " << reward_model_name(env.reward_model) << "\n";
  o << "  weighting: " << weighting_name(w.weighting) << "\n";
  o << "  R_g: " << num(w.goal) << "\n";
  o << "  R_c: " << num(w.collision) << "\n";
  o << "  R_time: " << num(w.timeout) << "\n";
  o << "  R_gd1: " << num(w.progress_gain) << "  # per m toward the goal\n";
  o << "  R_gd2: " << num(w.progress_loss) << "  # per m away from the goal\n";
  o << "  R_v: " << num(w.velocity) << "  # per m/s\n";
  o << "  R_prox: " << num(w.proxemic) << "\n";
  o << "  r_si: " << num(w.r_si) << "  # m\n";
  o << "  r_0prox: " << num(w.robot_r_prox) << "  # m\n";
  o << "  R_vpref: " << num(w.nav_velocity) << "  # socially_integrated only; 0: the paper's\n";
  o << "env:\n";
  o << "  invalid_action: " << invalid_action_name(env.invalid_action) << "\n";
  const PolicyConfig& p = cfg.policy;
  o << "policy:\n";
  o << "  lstm_hidden: " << p.lstm_hidden << "\n";
  o << "  policy_layers: " << int_list(p.policy_layers) << "\n";
  o << "  value_layers: " << int_list(p.value_layers) << "\n";
  o << "  activation: " << p.activation << "\n";
  o << "  log_std_init: " << num(p.log_std_init) << "\n";
  const PpoConfig& ppo = cfg.ppo;
  o << "ppo:\n";
  o << "  learning_rate: " << num(ppo.learning_rate) << "\n";
  o << "  n_steps: " << ppo.n_steps << "  # env steps per update, over all envs\n";
  o << "  batch_size: " << ppo.batch_size << "\n";
  o << "  n_epochs: " << ppo.n_epochs << "\n";
  o << "  gamma: " << num(ppo.gamma) << "\n";
  o << "  gae_lambda: " << num(ppo.gae_lambda) << "\n";
  o << "  clip_range: " << num(ppo.clip_range) << "\n";
  o << "  vf_coef: " << num(ppo.vf_coef) << "\n";
  o << "  ent_coef: " << num(ppo.ent_coef) << "\n";
  o << "  max_grad_norm: " << num(ppo.max_grad_norm) << "\n";
  o << "  normalize_advantage: " << (ppo.normalize_advantage ? "true" : "false") << "\n";
  const TrainConfig& t = cfg.train;
  o << "train:\n";
  o << "  total_steps: " << t.total_steps << "  # env steps\n";
  o << "  num_envs: " << t.num_envs << "\n";
  o << "  threads: " << t.threads << "\n";
  o << "  seed: " << t.seed << "\n";
  o << "  checkpoint_every: " << t.checkpoint_every << "  # env steps\n";
  o << "  reward_warmup_steps: " << t.reward_warmup_steps << "  # env steps; 0: none\n";
  o << "  world_warmup_steps: " << t.world_warmup_steps << "  # env steps; 0: none\n";
  o << "  world_warmup_start: " << t.world_warmup_start << "  # env steps\n";
  o << "  backend: " << train_backend_name(t.backend) << "\n";
  return o.str();
}

ExperimentConfig parse_experiment_config(const std::string& text, const std::string& source_name,
                                         const std::vector<std::string>& overrides) {
  YAML::Node root = io::parse_yaml(text, source_name);
  if (!root.IsNull() && !root.IsMap()) {
    throw std::invalid_argument(io::located(
        source_name, root,
        "an experiment config must be a map of sections (allowed: " + join(kSections) + ")"));
  }
  if (root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));  // an empty file
  auto origins = std::make_shared<NodeOrigins>();
  for (const std::string& o : overrides) apply_override(root, source_name, o, origins.get());

  StrictMap top(root, source_name, "", origins);
  ExperimentConfig cfg;
  EnvConfig& env = cfg.env;
  {
    StrictMap m = top.child("scenario");
    read_scenario(m, source_name, &env.scenario);
  }
  {
    // A scene file brings its own sim settings; the sim section overrides them.
    StrictMap m = top.child("sim");
    io::read_sim_config(m, &env.scenario.sim);
    if (auto* f = std::get_if<FileScenario>(&env.scenario.kind)) {
      auto scene = std::make_shared<Scene>(*f->scene);
      scene->config = env.scenario.sim;
      f->scene = std::move(scene);
    }
  }
  {
    StrictMap m = top.child("observation");
    read_observation(m, scenario_num_humans(env.scenario), &env.observation);
  }
  {
    StrictMap m = top.child("reward");
    read_reward(m, &env.reward_model, &env.reward);
  }
  {
    StrictMap m = top.child("env");
    read_env(m, &env.invalid_action);
  }
  {
    StrictMap m = top.child("policy");
    read_policy(m, &cfg.policy);
  }
  {
    StrictMap m = top.child("ppo");
    read_ppo(m, &cfg.ppo);
  }
  {
    StrictMap m = top.child("train");
    read_train(m, &cfg.train);
  }
  top.finish();

  // What spans fields. Its messages start with the key path, which places them in the file.
  try {
    cfg.validate();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    const std::optional<YAML::Node> at = find_path(root, msg.substr(0, msg.find(' ')));
    throw std::invalid_argument(at ? io::located(source_name, *at, msg, origins.get())
                                   : source_name + ": " + msg);
  }
  return cfg;
}

ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::vector<std::string>& overrides) {
  return parse_experiment_config(io::read_text_file(path), path, overrides);
}

}  // namespace sinav

// Strict experiment configs (include/sinav/io/config_yaml.h, docs/configs.md): defaults, the
// shipped paper configs, every class of error with its message, overrides and the round trip
// through experiment_config_to_yaml.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "error_of.h"
#include "sinav/config/experiment_config.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_yaml.h"

namespace sinav {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SINAV_SOURCE_DIR;

using test::error_of;

std::string parse_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return error_of([&] { parse_experiment_config(text, "cfg.yaml", overrides); });
}

// The names of the fields in which two configs differ (empty: equal).
std::vector<std::string> differences(const ExperimentConfig& a, const ExperimentConfig& b) {
  std::vector<std::string> d;
  auto cmp = [&](const char* name, const auto& x, const auto& y) {
    if (!(x == y)) d.push_back(name);
  };
  const ScenarioSpec &sa = a.env.scenario, &sb = b.env.scenario;
  cmp("scenario.name", sa.name, sb.name);
  cmp("scenario.kind", sa.kind.index(), sb.kind.index());
  if (sa.kind.index() == sb.kind.index()) {
    if (const auto* ca = std::get_if<CircleCrossing>(&sa.kind)) {
      const auto& cb = std::get<CircleCrossing>(sb.kind);
      cmp("circle.num_humans", ca->num_humans, cb.num_humans);
      cmp("circle.radius", ca->radius, cb.radius);
      cmp("circle.goal_noise", ca->goal_noise, cb.goal_noise);
      cmp("circle.min_separation", ca->min_separation, cb.min_separation);
      cmp("circle.proxemics", ca->proxemics, cb.proxemics);
    } else if (const auto* qa = std::get_if<SquareCrossing>(&sa.kind)) {
      const auto& qb = std::get<SquareCrossing>(sb.kind);
      cmp("square.num_humans", qa->num_humans, qb.num_humans);
      cmp("square.width", qa->width, qb.width);
      cmp("square.min_separation", qa->min_separation, qb.min_separation);
    } else if (const auto* pa = std::get_if<Passing>(&sa.kind)) {
      cmp("passing.r_prox", pa->r_prox, std::get<Passing>(sb.kind).r_prox);
    } else {
      const auto& fa = std::get<FileScenario>(sa.kind);
      const auto& fb = std::get<FileScenario>(sb.kind);
      cmp("file.path", fa.path, fb.path);
      cmp("file.agents", fa.agents.size(), fb.agents.size());
      cmp("file.time_limit", fa.time_limit, fb.time_limit);
      for (size_t i = 0; i < std::min(fa.agents.size(), fb.agents.size()); ++i) {
        cmp("file.agent.start", fa.agents[i].start.x, fb.agents[i].start.x);
        cmp("file.agent.r_prox", fa.agents[i].r_prox, fb.agents[i].r_prox);
      }
    }
  }
  const HumanDistribution &ha = sa.humans, &hb = sb.humans;
  cmp("humans.v_pref_min", ha.v_pref_min, hb.v_pref_min);
  cmp("humans.v_pref_max", ha.v_pref_max, hb.v_pref_max);
  cmp("humans.cooperation_min", ha.cooperation_min, hb.cooperation_min);
  cmp("humans.cooperation_max", ha.cooperation_max, hb.cooperation_max);
  cmp("humans.r_prox_min", ha.r_prox_min, hb.r_prox_min);
  cmp("humans.r_prox_max", ha.r_prox_max, hb.r_prox_max);
  cmp("humans.radius", ha.radius, hb.radius);
  cmp("robot.radius", sa.robot.radius, sb.robot.radius);
  cmp("robot.v_pref", sa.robot.v_pref, sb.robot.v_pref);
  const SimConfig &ma = sa.sim, &mb = sb.sim;
  cmp("sim.dt", ma.dt, mb.dt);
  cmp("sim.time_horizon", ma.time_horizon, mb.time_horizon);
  cmp("sim.neighbor_dist", ma.neighbor_dist, mb.neighbor_dist);
  cmp("sim.safety_margin", ma.safety_margin, mb.safety_margin);
  cmp("sim.goal_tolerance", ma.goal_tolerance, mb.goal_tolerance);
  cmp("sim.robot_cooperation", ma.robot_cooperation, mb.robot_cooperation);
  cmp("sim.grid_threshold", ma.grid_threshold, mb.grid_threshold);
  cmp("sim.kinematics", ma.kinematics, mb.kinematics);
  const ObservationConfig &oa = a.env.observation, &ob = b.env.observation;
  cmp("observation.history", oa.history, ob.history);
  cmp("observation.max_humans", oa.max_humans, ob.max_humans);
  cmp("observation.frame", oa.frame, ob.frame);
  cmp("reward.model", a.env.reward_model, b.env.reward_model);
  const RewardWeights &wa = a.env.reward, &wb = b.env.reward;
  cmp("reward.weighting", wa.weighting, wb.weighting);
  cmp("reward.R_g", wa.goal, wb.goal);
  cmp("reward.R_c", wa.collision, wb.collision);
  cmp("reward.R_time", wa.timeout, wb.timeout);
  cmp("reward.R_gd1", wa.progress_gain, wb.progress_gain);
  cmp("reward.R_gd2", wa.progress_loss, wb.progress_loss);
  cmp("reward.R_v", wa.velocity, wb.velocity);
  cmp("reward.R_prox", wa.proxemic, wb.proxemic);
  cmp("reward.r_si", wa.r_si, wb.r_si);
  cmp("reward.r_0prox", wa.robot_r_prox, wb.robot_r_prox);
  cmp("reward.R_vpref", wa.nav_velocity, wb.nav_velocity);
  cmp("env.invalid_action", a.env.invalid_action, b.env.invalid_action);
  cmp("policy.lstm_hidden", a.policy.lstm_hidden, b.policy.lstm_hidden);
  cmp("policy.policy_layers", a.policy.policy_layers, b.policy.policy_layers);
  cmp("policy.value_layers", a.policy.value_layers, b.policy.value_layers);
  cmp("policy.activation", a.policy.activation, b.policy.activation);
  cmp("policy.log_std_init", a.policy.log_std_init, b.policy.log_std_init);
  const PpoConfig &pa = a.ppo, &pb = b.ppo;
  cmp("ppo.learning_rate", pa.learning_rate, pb.learning_rate);
  cmp("ppo.n_steps", pa.n_steps, pb.n_steps);
  cmp("ppo.batch_size", pa.batch_size, pb.batch_size);
  cmp("ppo.n_epochs", pa.n_epochs, pb.n_epochs);
  cmp("ppo.gamma", pa.gamma, pb.gamma);
  cmp("ppo.gae_lambda", pa.gae_lambda, pb.gae_lambda);
  cmp("ppo.clip_range", pa.clip_range, pb.clip_range);
  cmp("ppo.vf_coef", pa.vf_coef, pb.vf_coef);
  cmp("ppo.ent_coef", pa.ent_coef, pb.ent_coef);
  cmp("ppo.max_grad_norm", pa.max_grad_norm, pb.max_grad_norm);
  cmp("ppo.normalize_advantage", pa.normalize_advantage, pb.normalize_advantage);
  cmp("train.total_steps", a.train.total_steps, b.train.total_steps);
  cmp("train.num_envs", a.train.num_envs, b.train.num_envs);
  cmp("train.threads", a.train.threads, b.train.threads);
  cmp("train.seed", a.train.seed, b.train.seed);
  cmp("train.checkpoint_every", a.train.checkpoint_every, b.train.checkpoint_every);
  cmp("train.reward_warmup_steps", a.train.reward_warmup_steps, b.train.reward_warmup_steps);
  return d;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + " ";
  return s;
}

// A config in which every value differs from its default.
const char* kEverythingChanged = R"(
scenario:
  name: circle_crossing_he
  humans: 12
  humans_distribution: {v_pref: [0.6, 1.2], cooperation: [0.1, 0.9], r_prox: [0.1, 0.5], radius: 0.25}
  robot: {radius: 0.35, v_pref: 1.3}
  circle_radius: 5.5
  goal_noise: 0.25
  min_separation: 0.9
sim: {dt: 0.1, time_horizon: 4, neighbor_dist: 8, safety_margin: 0.02, goal_tolerance: 0.15,
      robot_cooperation: 0.4, grid_threshold: 32, kinematics: holonomic}
observation: {history: 3, max_humans: 10, frame: heading}
reward: {model: socially_aware, weighting: inverse_distance, R_g: 5, R_c: 6, R_time: 7,
         R_gd1: 0.15, R_gd2: 0.25, R_v: 0.01, R_prox: 2.2, r_si: 2.5, r_0prox: 0.3}
env: {invalid_action: zero}
policy: {lstm_hidden: 32, policy_layers: [128, 64, 32], value_layers: [100], activation: tanh,
         log_std_init: -0.5}
ppo: {learning_rate: 1.0e-3, n_steps: 1024, batch_size: 128, n_epochs: 4, gamma: 0.95,
      gae_lambda: 0.9, clip_range: 0.1, vf_coef: 0.7, ent_coef: 0.01, max_grad_norm: 1.0,
      normalize_advantage: false}
train: {total_steps: 500000, num_envs: 8, threads: 4, seed: 18446744073709551615,
        checkpoint_every: 50000, reward_warmup_steps: 100000}
)";

// ---------------------------------------------------------------------------------------------

TEST(ConfigDefaults, EmptyFileIsTableI) {
  const ExperimentConfig c = parse_experiment_config("", "empty.yaml");
  EXPECT_TRUE(differences(c, ExperimentConfig{}).empty())
      << joined(differences(c, ExperimentConfig{}));
  // Table I of the paper and SPEC §4-7.
  const RewardWeights& w = c.env.reward;
  EXPECT_EQ(c.env.reward_model, RewardModel::kSociallyIntegrated);
  EXPECT_EQ(w.weighting, SocialWeighting::kUniform);
  EXPECT_DOUBLE_EQ(w.goal, 4.0);
  EXPECT_DOUBLE_EQ(w.collision, 4.0);
  EXPECT_DOUBLE_EQ(w.timeout, 4.0);
  EXPECT_DOUBLE_EQ(w.progress_gain, 0.1);
  EXPECT_DOUBLE_EQ(w.progress_loss, 0.2);
  EXPECT_DOUBLE_EQ(w.velocity, 0.052);
  EXPECT_DOUBLE_EQ(w.proxemic, 1.1);
  EXPECT_DOUBLE_EQ(w.r_si, 3.0);
  EXPECT_DOUBLE_EQ(w.robot_r_prox, 0.2);
  EXPECT_EQ(c.policy.lstm_hidden, 64);
  EXPECT_EQ(c.policy.policy_layers, (std::vector<int>{256, 256}));
  EXPECT_EQ(c.policy.value_layers, (std::vector<int>{256, 256}));
  EXPECT_EQ(c.policy.activation, Activation::kRelu);
  EXPECT_DOUBLE_EQ(c.policy.log_std_init, -1.0);  // our deviation from SB3's 0 (docs/results.md)
  EXPECT_DOUBLE_EQ(c.ppo.learning_rate, 3e-4);
  EXPECT_EQ(c.ppo.n_steps, 2048);
  EXPECT_EQ(c.ppo.batch_size, 64);
  EXPECT_EQ(c.ppo.n_epochs, 2);
  EXPECT_DOUBLE_EQ(c.ppo.gamma, 0.99);
  EXPECT_DOUBLE_EQ(c.ppo.gae_lambda, 0.95);
  EXPECT_DOUBLE_EQ(c.ppo.clip_range, 0.2);
  EXPECT_DOUBLE_EQ(c.ppo.vf_coef, 0.5);
  EXPECT_DOUBLE_EQ(c.ppo.ent_coef, 0.0);
  EXPECT_DOUBLE_EQ(c.ppo.max_grad_norm, 0.5);
  EXPECT_TRUE(c.ppo.normalize_advantage);
  EXPECT_EQ(c.env.scenario.name, "circle_crossing");
  const auto& cc = std::get<CircleCrossing>(c.env.scenario.kind);
  EXPECT_EQ(cc.num_humans, 7);
  EXPECT_EQ(cc.proxemics, ProxemicMode::kMixed);
  EXPECT_DOUBLE_EQ(cc.radius, 4.0);
  EXPECT_EQ(c.env.observation.history, 15);
  EXPECT_EQ(c.env.observation.max_humans, 7);
  EXPECT_EQ(c.env.observation.row_size(), 88);
  EXPECT_DOUBLE_EQ(c.env.scenario.sim.dt, 0.2);
}

TEST(ConfigDefaults, MaxHumansFollowsTheScenario) {
  EXPECT_EQ(parse_experiment_config("scenario: {humans: 20}", "c").env.observation.max_humans, 20);
  EXPECT_EQ(
      parse_experiment_config("scenario: {name: passing_prox}", "c").env.observation.max_humans, 2);
  // Given explicitly, it stays.
  EXPECT_EQ(parse_experiment_config("scenario: {humans: 20}\nobservation: {max_humans: 5}", "c")
                .env.observation.max_humans,
            5);
}

struct Shipped {
  const char* file;
  RewardModel model;
  int history;
  int64_t reward_warmup_steps;  // not Table I: docs/results.md
};

class ShippedConfig : public ::testing::TestWithParam<Shipped> {};

TEST_P(ShippedConfig, LoadsWithThePapersSettings) {
  const Shipped& s = GetParam();
  const ExperimentConfig c = load_experiment_config(kSource + "/configs/" + s.file);
  EXPECT_EQ(c.env.reward_model, s.model);
  EXPECT_EQ(c.env.observation.history, s.history);
  EXPECT_EQ(c.env.scenario.name, "circle_crossing");
  ASSERT_TRUE(std::holds_alternative<CircleCrossing>(c.env.scenario.kind));
  EXPECT_EQ(std::get<CircleCrossing>(c.env.scenario.kind).proxemics, ProxemicMode::kMixed);
  EXPECT_EQ(scenario_num_humans(c.env.scenario), 7);
  EXPECT_EQ(c.env.observation.max_humans, 7);
  EXPECT_EQ(c.train.total_steps, 2'000'000);
  EXPECT_EQ(c.train.num_envs, 16);
  EXPECT_EQ(c.train.reward_warmup_steps, s.reward_warmup_steps);
  // Everything else is Table I, i.e. the defaults.
  ExperimentConfig expected;
  expected.env.reward_model = s.model;
  expected.env.observation.history = s.history;
  expected.train.reward_warmup_steps = s.reward_warmup_steps;
  EXPECT_TRUE(differences(c, expected).empty()) << joined(differences(c, expected));
}

INSTANTIATE_TEST_SUITE_P(
    All, ShippedConfig,
    ::testing::Values(
        Shipped{"socially_integrated.yaml", RewardModel::kSociallyIntegrated, 15, 0},
        Shipped{"socially_aware_k0.yaml", RewardModel::kSociallyAware, 0, 0},
        Shipped{"socially_aware_k15.yaml", RewardModel::kSociallyAware, 15, 0},
        Shipped{"collision_avoidance.yaml", RewardModel::kCollisionAvoidance, 15, 0}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

// ---------------------------------------------------------------------------------------------
// Errors.

TEST(ConfigErrors, UnknownKeyNamesLineAndAllowedKeys) {
  const std::string e = parse_error("reward:\n  R_g: 4\n  R_goal: 5\n");
  EXPECT_NE(e.find("cfg.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'reward.R_goal'"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: R_c, R_g, R_gd1, R_gd2, R_prox, R_step, R_time, R_v, R_vpref, model, "
                   "proxemic_payment, r_0prox, r_si, weighting"),
            std::string::npos)
      << e;
}

TEST(ConfigErrors, ARenamedKeySaysWhatReplacedIt) {
  const std::string e = parse_error("observation:\n  ego_frame: true\n");
  EXPECT_NE(e.find("unknown key 'observation.ego_frame'"), std::string::npos) << e;
  EXPECT_NE(e.find("replaced by observation.frame (ego_frame: true is frame: heading)"),
            std::string::npos)
      << e;
}

TEST(ConfigErrors, UnknownSectionAndNestedKey) {
  const std::string e = parse_error("ppo: {}\ntrainer:\n  seed: 1\n");
  EXPECT_NE(e.find("cfg.yaml:2: unknown key 'trainer'"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: env, observation, policy, ppo, reward, scenario, sim, train"),
            std::string::npos)
      << e;
  const std::string n = parse_error("scenario:\n  robot:\n    speed: 1\n");
  EXPECT_NE(n.find("cfg.yaml:3: unknown key 'scenario.robot.speed' (allowed: radius, v_pref)"),
            std::string::npos)
      << n;
}

TEST(ConfigErrors, WrongType) {
  struct Case {
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      {"ppo:\n  n_steps: lots\n", "cfg.yaml:2: key 'ppo.n_steps': expected an integer, got 'lots'"},
      {"ppo:\n  n_steps: 20.5\n", "cfg.yaml:2: key 'ppo.n_steps': expected an integer"},
      {"reward:\n  R_g: [4]\n", "cfg.yaml:2: key 'reward.R_g': expected a number"},
      {"ppo:\n  normalize_advantage: 3\n",
       "cfg.yaml:2: key 'ppo.normalize_advantage': expected true or false"},
      {"policy:\n  policy_layers: 256\n",
       "cfg.yaml:2: key 'policy.policy_layers': expected a list"},
      {"scenario:\n  humans_distribution:\n    v_pref: 0.5\n",
       "cfg.yaml:3: key 'scenario.humans_distribution.v_pref': expected a list [min, max]"},
      {"reward: 3\n", "cfg.yaml:1: 'reward' must be a map"},
      {"- a\n- b\n", "cfg.yaml:1: an experiment config must be a map of sections"},
      {"reward:\n  model: kind\n",
       "cfg.yaml:2: key 'reward.model': 'kind' is not allowed (allowed: socially_integrated, "
       "socially_aware, collision_avoidance)"},
  };
  for (const Case& c : cases) {
    const std::string e = parse_error(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.text << " -> " << e;
  }
}

TEST(ConfigErrors, OutOfRange) {
  struct Case {
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      {"reward:\n  r_si: -1\n",
       "cfg.yaml:2: key 'reward.r_si': -1 is out of range (allowed: > 0 m)"},
      {"reward:\n  R_v: -0.1\n",
       "cfg.yaml:2: key 'reward.R_v': -0.1 is out of range (allowed: >= 0)"},
      {"ppo:\n  gamma: 1.5\n",
       "cfg.yaml:2: key 'ppo.gamma': 1.5 is out of range (allowed: [0, 1])"},
      {"observation:\n  history: -1\n",
       "cfg.yaml:2: key 'observation.history': -1 is out of range (allowed: 0 to 1000)"},
      {"scenario:\n  humans: 0\n",
       "cfg.yaml:2: key 'scenario.humans': 0 is out of range (allowed: 1 to 4096)"},
      {"train:\n  num_envs: 0\n", "cfg.yaml:2: key 'train.num_envs': 0 is out of range"},
      {"train:\n  seed: -3\n", "cfg.yaml:2: key 'train.seed': -3 is out of range"},
      {"policy:\n  value_layers: [64, 0]\n",
       "cfg.yaml:2: key 'policy.value_layers': layer 1 is '0' (allowed: integer widths 1 to "
       "65536)"},
      {"scenario:\n  humans_distribution:\n    cooperation: [0.2, 1.5]\n",
       "cfg.yaml:3: key 'scenario.humans_distribution.cooperation': [0.2, 1.5] is out of range"},
      {"scenario:\n  humans_distribution:\n    r_prox: [0.8, 0.1]\n", "has min > max"},
      {"sim:\n  dt: 0\n", "cfg.yaml:2: key 'sim.dt': 0 is out of range (allowed: [0.001, 10] s)"},
      {"scenario:\n  name: corridor\n",
       "cfg.yaml:2: key 'scenario.name': unknown scenario 'corridor' (valid: circle_crossing, "},
      {"scenario:\n  name: passing_noprox\n  humans: 3\n",
       "cfg.yaml:3: key 'scenario.humans': 3 is not allowed (allowed: 2;"},
      {"scenario:\n  name: passing_prox\n  circle_radius: 3\n",
       "cfg.yaml:3: key 'scenario.circle_radius': does not apply to the fixed passing layout"},
      {"scenario:\n  name: circle_crossing\n  square_width: 3\n",
       "cfg.yaml:3: key 'scenario.square_width': applies only to square_crossing"},
  };
  for (const Case& c : cases) {
    const std::string e = parse_error(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.text << " -> " << e;
  }
}

TEST(ConfigErrors, CrossFieldChecksArePlacedAtTheKey) {
  const std::string e = parse_error("train:\n  num_envs: 16\nppo:\n  n_steps: 1000\n");
  EXPECT_NE(e.find("cfg.yaml:4: ppo.n_steps = 1000 must be divisible by train.num_envs = 16"),
            std::string::npos)
      << e;
  const std::string b = parse_error("ppo: {n_steps: 512, batch_size: 1024}\ntrain: {num_envs: 4}");
  EXPECT_NE(b.find("ppo.batch_size = 1024 must be <= ppo.n_steps = 512"), std::string::npos) << b;
}

TEST(ConfigErrors, MalformedYamlNamesFileAndLine) {
  const std::string e = parse_error("reward:\n  R_g: 4\n  R_c: [1, 2\n");
  EXPECT_NE(e.find("cfg.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
  const std::string tab = parse_error("reward:\n  R_g: 4\n R_c: 4\n");
  EXPECT_NE(tab.find("cfg.yaml:3: malformed YAML"), std::string::npos) << tab;
}

TEST(ConfigErrors, MissingFileNamesTheFile) {
  const std::string path = "/nonexistent/dir/experiment.yaml";
  const std::string e = error_of([&] { load_experiment_config(path); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST(ConfigErrors, BadOverrideNamesTheOverride) {
  const std::string file = "reward:\n  r_si: 3\n";
  const std::string range = parse_error(file, {"reward.r_si=-2"});
  EXPECT_EQ(
      range.rfind("--set reward.r_si: key 'reward.r_si': -2 is out of range (allowed: > 0 m)", 0),
      0u)
      << range;
  EXPECT_EQ(range.find("cfg.yaml"), std::string::npos) << range;
  const std::string type = parse_error(file, {"ppo.n_epochs=two"});
  EXPECT_NE(type.find("--set ppo.n_epochs: key 'ppo.n_epochs': expected an integer, got 'two'"),
            std::string::npos)
      << type;
  EXPECT_NE(parse_error(file, {"reward.r_si"}).find("--set reward.r_si: expected key.path=value"),
            std::string::npos);
  EXPECT_NE(parse_error(file, {"reward.r_si="}).find("--set reward.r_si: missing value"),
            std::string::npos);
  EXPECT_NE(parse_error(file, {"reward..r_si=1"}).find("empty key"), std::string::npos);
  EXPECT_NE(parse_error(file, {"ppo.n_steps=[1"}).find("--set ppo.n_steps: malformed value"),
            std::string::npos);
  const std::string scalar = parse_error(file, {"reward.r_si.inner=1"});
  EXPECT_NE(scalar.find("'reward.r_si' is not a map (cfg.yaml:2"), std::string::npos) << scalar;
  // A cross-field error caused by an override names the override.
  const std::string cross = parse_error(file, {"ppo.n_steps=1000"});
  EXPECT_EQ(cross.rfind("--set ppo.n_steps: ppo.n_steps = 1000 must be divisible", 0), 0u) << cross;
}

TEST(ConfigErrors, UnknownOverrideKey) {
  const std::string e = parse_error("reward:\n  r_si: 3\n", {"reward.r_sii=2"});
  EXPECT_NE(e.find("--set reward.r_sii: unknown key 'reward.r_sii' (allowed: R_c, R_g"),
            std::string::npos)
      << e;
  const std::string section = parse_error("", {"rewards.r_si=2"});
  EXPECT_NE(section.find("--set rewards.r_si: unknown key 'rewards' (allowed: env, observation"),
            std::string::npos)
      << section;
}

// ---------------------------------------------------------------------------------------------
// Overrides and the round trip.

// An empty file is refused (a wrong path or a truncated copy is likelier than a wish for the
// defaults); "{}" is the defaults.
TEST(ConfigFiles, AnEmptyFileIsRefusedAndBracesAreTheDefaults) {
  const std::string empty = ::testing::TempDir() + "/sinav_empty.yaml";
  std::ofstream(empty) << "# nothing here\n";
  try {
    load_experiment_config(empty);
    FAIL() << "an empty file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is empty"), std::string::npos) << e.what();
  }
  const std::string braces = ::testing::TempDir() + "/sinav_braces.yaml";
  std::ofstream(braces) << "{}\n";
  EXPECT_TRUE(differences(load_experiment_config(braces), ExperimentConfig{}).empty());
}

// What the user typed is told apart from the file: an error in a --set or flag is an
// OverrideError (the CLI's exit 2), and a rule across keys names the flag that took part.
TEST(ConfigOverrides, ErrorsInWhatWasTypedAreOverrideErrors) {
  EXPECT_THROW(parse_experiment_config("", "f.yaml", {"reward.r_si=-1"}), OverrideError);
  EXPECT_THROW(parse_experiment_config("", "f.yaml", {"reward.nope=1"}), OverrideError);
  try {
    parse_experiment_config("", "f.yaml", {}, {{"--envs", "train.num_envs=3"}});
    FAIL() << "n_steps 2048 with 3 envs was accepted";
  } catch (const OverrideError& e) {
    EXPECT_NE(std::string(e.what()).find("set by --envs 3"), std::string::npos) << e.what();
  }
  try {
    parse_experiment_config("reward: {r_si: -1}\n", "f.yaml");
    FAIL() << "r_si -1 was accepted";
  } catch (const OverrideError&) {
    FAIL() << "an error in the file was reported as one in the overrides";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("f.yaml:1"), std::string::npos) << e.what();
  }
}

TEST(ConfigOverrides, ChangeValuesAndWinOverTheFile) {
  const std::string file = "reward:\n  r_si: 3\nppo:\n  n_steps: 2048\n";
  const ExperimentConfig c = parse_experiment_config(
      file, "cfg.yaml",
      {"reward.r_si=2.0", "ppo.n_steps=1024", "scenario.name=circle_crossing_he",
       "policy.policy_layers=[128, 64]", "train.seed = 7", "observation.frame=heading",
       "reward.model=socially_aware", "scenario.humans=11", "sim.kinematics=holonomic"});
  EXPECT_DOUBLE_EQ(c.env.reward.r_si, 2.0);
  EXPECT_EQ(c.ppo.n_steps, 1024);
  EXPECT_EQ(c.env.scenario.name, "circle_crossing_he");
  EXPECT_EQ(std::get<CircleCrossing>(c.env.scenario.kind).proxemics, ProxemicMode::kHeterogeneous);
  EXPECT_EQ(c.policy.policy_layers, (std::vector<int>{128, 64}));
  EXPECT_EQ(c.train.seed, 7u);
  EXPECT_EQ(c.env.observation.frame, ObservationFrame::kHeading);
  EXPECT_EQ(c.env.reward_model, RewardModel::kSociallyAware);
  EXPECT_EQ(scenario_num_humans(c.env.scenario), 11);
  EXPECT_EQ(c.env.observation.max_humans, 11);
  EXPECT_EQ(c.env.scenario.sim.kinematics, Kinematics::kHolonomic);
  // The later of two overrides of one key wins.
  EXPECT_EQ(parse_experiment_config("", "c", {"ppo.n_epochs=3", "ppo.n_epochs=5"}).ppo.n_epochs, 5);
}

TEST(ConfigRoundTrip, EveryFieldSurvivesShowAndParse) {
  const ExperimentConfig a = parse_experiment_config(kEverythingChanged, "all.yaml");
  // Every field really differs from its default, so a field the writer forgets fails below.
  const std::vector<std::string> changed = differences(a, ExperimentConfig{});
  EXPECT_EQ(changed.size(), 60u) << joined(changed);
  const std::string yaml = experiment_config_to_yaml(a);
  const ExperimentConfig b = parse_experiment_config(yaml, "<show>");
  EXPECT_TRUE(differences(a, b).empty()) << joined(differences(a, b)) << "\n" << yaml;
  EXPECT_EQ(experiment_config_to_yaml(b), yaml);
}

TEST(ConfigRoundTrip, EveryScenarioKindAndTheShippedConfigs) {
  std::vector<ExperimentConfig> configs;
  for (const char* name : {"circle_crossing", "circle_crossing_ho", "passing_prox",
                           "passing_noprox", "square_crossing"}) {
    configs.push_back(
        parse_experiment_config(std::string("scenario: {name: ") + name + "}", "c.yaml"));
  }
  configs.push_back(parse_experiment_config(
      "scenario: {name: square_crossing, humans: 9, square_width: 12, min_separation: 0.7}",
      "c.yaml"));
  for (const char* f : {"socially_integrated.yaml", "socially_aware_k0.yaml",
                        "socially_aware_k15.yaml", "collision_avoidance.yaml"}) {
    configs.push_back(load_experiment_config(kSource + "/configs/" + f));
  }
  ExperimentConfig odd;  // values that need all their digits
  odd.ppo.learning_rate = 1.0 / 3.0;
  odd.env.reward.velocity = 0.1 + 0.2;
  odd.train.seed = 12345678901234567890ull;
  configs.push_back(odd);
  for (const ExperimentConfig& a : configs) {
    const std::string yaml = experiment_config_to_yaml(a);
    const ExperimentConfig b = parse_experiment_config(yaml, "<show>");
    EXPECT_TRUE(differences(a, b).empty()) << joined(differences(a, b)) << "\n" << yaml;
  }
}

// A key of the human distribution that does not act on recorded people is refused as other keys
// that do not apply are (v_pref = [5, 10] on hotel_reactive was accepted and ignored), and the
// written config of a recorded scene leaves it out, so that it reads back.
TEST(ConfigRecordedScenes, KeysThatDoNotActOnRecordedPeopleAreRefused) {
  auto err = [](const std::string& name, const std::string& set) {
    return error_of([&] { parse_experiment_config("", "--set", {"scenario.name=" + name, set}); });
  };
  EXPECT_NE(
      err("hotel_reactive", "scenario.humans_distribution.v_pref=[5,10]")
          .find("key 'scenario.humans_distribution.v_pref': does not apply to recorded people "
                "(scenario.name is 'hotel_reactive'): recorded people walk at their recorded "
                "speeds"),
      std::string::npos)
      << err("hotel_reactive", "scenario.humans_distribution.v_pref=[5,10]");
  EXPECT_NE(err("hotel", "scenario.humans_distribution.unaware_share=1").find("_reactive"),
            std::string::npos);
  EXPECT_NE(
      err("hotel+eth", "scenario.humans_distribution.cooperation=[1,1]").find("does not apply"),
      std::string::npos);
  EXPECT_THROW(
      parse_experiment_config(
          "", "--set", {"scenario.name=hotel", "scenario.humans_distribution.v_pref=[5,10]"}),
      OverrideError);
  // What acts: r_prox and radius everywhere, cooperation and unaware_share on reactive people,
  // everything with generated humans in the mixture.
  for (const auto& [name, set] : std::vector<std::pair<std::string, std::string>>{
           {"hotel", "scenario.humans_distribution.r_prox=[0.2,0.4]"},
           {"hotel", "scenario.humans_distribution.radius=0.25"},
           {"hotel_reactive", "scenario.humans_distribution.unaware_share=0.5"},
           {"hotel+eth_reactive", "scenario.humans_distribution.cooperation=[1,1]"},
           {"hotel+circle_crossing", "scenario.humans_distribution.v_pref=[0.5,0.6]"}}) {
    EXPECT_EQ(err(name, set), "") << name << " " << set;
  }
  for (const char* name : {"hotel", "hotel_reactive", "hotel+eth", "circle_crossing+hotel"}) {
    const ExperimentConfig a =
        parse_experiment_config(std::string("scenario: {name: \"") + name + "\"}", "c.yaml");
    const std::string yaml = experiment_config_to_yaml(a);
    EXPECT_EQ(yaml.find("v_pref: [") == std::string::npos,
              std::string(name).find("circle") == std::string::npos)
        << yaml;
    const ExperimentConfig b = parse_experiment_config(yaml, "<show>");
    EXPECT_EQ(experiment_config_fingerprint(a, {}), experiment_config_fingerprint(b, {})) << yaml;
  }
}

class SceneFileConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinav_config_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "scenes");
    std::ofstream(dir_ / "scenes" / "two.yaml")
        << "robot: {start: [-4, 0], goal: [4, 0]}\n"
           "humans:\n"
           "  - {start: [3, 0.2], goal: [-5, 0.2], r_prox: 0.5}\n"
           "  - {start: [5, -0.2], goal: [-3, -0.2]}\n"
           "sim: {dt: 0.25}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SceneFileConfig, RelativeToTheConfigFileAndRoundTrips) {
  const std::string cfg_path = (dir_ / "exp.yaml").string();
  std::ofstream(cfg_path) << "scenario:\n  name: scenes/two.yaml\n";
  const ExperimentConfig a = load_experiment_config(cfg_path);
  const auto& f = std::get<FileScenario>(a.env.scenario.kind);
  EXPECT_EQ(fs::path(f.path), fs::absolute(dir_ / "scenes" / "two.yaml").lexically_normal());
  EXPECT_EQ(f.agents.size(), 3u);
  EXPECT_EQ(a.env.observation.max_humans, 2);
  EXPECT_DOUBLE_EQ(a.env.scenario.sim.dt, 0.25);  // the file's own sim settings
  const ExperimentConfig b = parse_experiment_config(experiment_config_to_yaml(a), "<show>");
  EXPECT_TRUE(differences(a, b).empty()) << joined(differences(a, b));

  // The sim section overrides the scene's; keys that the file fixes are errors.
  const ExperimentConfig c = load_experiment_config(cfg_path, {"sim.dt=0.1"});
  EXPECT_DOUBLE_EQ(c.env.scenario.sim.dt, 0.1);
  EXPECT_NE(error_of([&] {
              load_experiment_config(cfg_path, {"scenario.humans=3"});
            }).find("3 does not match the scene file, which has 2 humans"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load_experiment_config(cfg_path, {"scenario.robot.radius=0.2"});
            }).find("does not apply to a scene file"),
            std::string::npos);
  // A scene file that cannot be read is the file's fault (a runtime error), placed at the key.
  const std::string missing = error_of<std::runtime_error>(
      [&] { load_experiment_config(cfg_path, {"scenario.name=scenes/none.yaml"}); });
  EXPECT_NE(missing.find("--set scenario.name: key 'scenario.name': cannot use the scene file"),
            std::string::npos)
      << missing;
}

TEST(ConfigDocs, EveryKeyIsDocumented) {
  std::ifstream in(kSource + "/docs/configs.md");
  ASSERT_TRUE(in) << "docs/configs.md is missing";
  std::stringstream docs;
  docs << in.rdbuf();
  std::set<std::string> keys;
  std::string text;
  for (const char* name : {"circle_crossing", "square_crossing"}) {
    text += experiment_config_to_yaml(
        parse_experiment_config(std::string("scenario: {name: ") + name + "}", "c"));
  }
  const std::regex key_re(R"(^\s*([A-Za-z_0-9]+):)");
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, key_re)) keys.insert(m[1]);
  }
  EXPECT_GT(keys.size(), 60u);
  for (const std::string& k : keys) {
    EXPECT_NE(docs.str().find("`" + k + "`"), std::string::npos) << "undocumented key " << k;
  }
}

}  // namespace
}  // namespace sinav

#include "sinav/env/env_fields.h"

#include <algorithm>
#include <variant>

namespace sinav {
namespace {

constexpr RealRange kWeight{0.0, kInf, ">= 0"};

}  // namespace

const NameTable<CircleGoals>& circle_goals_names() {
  static const NameTable<CircleGoals> n("circle goals", {"antipodal", "uniform"});
  return n;
}
const NameTable<SocialWeighting>& social_weighting_names() {
  static const NameTable<SocialWeighting> n("social weighting", {"uniform", "inverse_distance"});
  return n;
}
const NameTable<InvalidActionPolicy>& invalid_action_names() {
  static const NameTable<InvalidActionPolicy> n("invalid action rule", {"reject", "zero"});
  return n;
}
void for_each_field(HumanDistribution& h, FieldVisitor& v, HumanKeys keys) {
  if (keys.v_pref) {
    v.interval({"v_pref", "m/s", "preferred (and maximum) speed"}, h.v_pref_min, h.v_pref_max,
               {kPositive, 10.0, "(0, 10] m/s"});
  }
  if (keys.cooperation) {
    v.interval({"cooperation", "", "ORCA cooperation coefficient c"}, h.cooperation_min,
               h.cooperation_max, {0.0, 1.0, "[0, 1]"});
  }
  v.interval({"r_prox", "m", "personal-space radius (HO: one draw for all humans)"},
             h.r_prox_min, h.r_prox_max, {0.0, 10.0, "[0, 10] m"});
  v.real({"radius", "m", "disc radius of every human"}, h.radius,
         {kPositive, 10.0, "(0, 10] m"});
  if (keys.unaware_share) {
    v.real({"unaware_share", "",
            "share of the humans who do not see the robot (`orca_unaware`: they avoid each "
            "other, never the robot; the `_reactive` recorded people `replay_unaware`: they "
            "follow their tracks avoiding each other, never the robot), drawn per human; for "
            "training a robot that does not rely on being avoided (docs/recorded.md)"},
           h.unaware_share, {0.0, 1.0, "[0, 1]"});
  }
}

HumanKeys human_keys_of(const ScenarioSpec& spec) {
  std::vector<const ScenarioSpec*> parts = {&spec};
  if (const auto* m = std::get_if<ScenarioMixture>(&spec.kind)) {
    parts.clear();
    for (const ScenarioSpec& part : m->parts) parts.push_back(&part);
  }
  HumanKeys keys{false, false, false};
  for (const ScenarioSpec* part : parts) {
    const auto* r = std::get_if<RecordedScene>(&part->kind);
    if (r == nullptr) return {};  // generated humans: every key
    const bool reactive = r->people != HumanPolicy::kReplay;
    keys.cooperation = keys.cooperation || reactive;
    keys.unaware_share = keys.unaware_share || reactive;
  }
  return keys;
}

const std::vector<HumanKeyReason>& human_key_reasons() {
  static const std::vector<HumanKeyReason> reasons = {
      {"v_pref", "recorded people walk at their recorded speeds"},
      {"cooperation",
       "replayed people walk their tracks and avoid nobody (it acts on the _reactive scenes)"},
      {"unaware_share",
       "replayed people never see the robot anyway (it acts on the _reactive scenes)"}};
  return reasons;
}

void for_each_env_field(EnvConfig& c, FieldVisitor& v) {
  enum_field(v,
             {"invalid_action", "",
              "a non-finite action component: throw, or replace it by 0 and count it"},
             c.invalid_action, invalid_action_names());
  v.boolean({"shield", "",
             "the safety shield acts inside the env, in every step: an action it vetoes is "
             "replaced by its own (for training with the shield in the loop; `sinav eval "
             "--shield` puts it around a policy). docs/recorded.md"},
            c.shield);
  v.real({"shield_penalty", "",
          "subtracted from the reward of a step whose action the shield vetoed (env.shield)"},
         c.shield_penalty, {0.0, 100.0, "[0, 100]"});
}

void for_each_field(RobotSpec& r, FieldVisitor& v) {
  v.real({"radius", "m", "disc radius r_0"}, r.radius, {kPositive, 10.0, "(0, 10] m"});
  v.real({"v_pref", "m/s", "preferred and maximum speed"}, r.v_pref,
         {kPositive, 10.0, "(0, 10] m/s"});
}

void for_each_field(CircleCrossing& c, FieldVisitor& v) {
  v.real({"circle_radius", "m",
          "radius of the start circle (grows when the agents do not fit)"},
         c.radius, {kPositive, 1000.0, "(0, 1000] m"});
  enum_field(v,
             {"goals", "",
              "where the goals lie: a uniform point on the circle at least `min_goal_distance` "
              "from the start (the paper: \"8 agents with uniformly sampled start and end "
              "positions\"), or the start's antipode plus noise (CrowdNav's); "
              "docs/calibration.md"},
             c.goals, circle_goals_names());
  v.real({"goal_noise", "m", "antipodal goals: goal = antipode + U[-noise, noise] per axis"},
         c.goal_noise, {0.0, 100.0, "[0, 100] m"});
  v.real({"min_goal_distance", "m", "uniform goals: smallest start–goal distance (<= 2 "
                                    "`circle_radius`)"},
         c.min_goal_distance, {0.0, 2000.0, "[0, 2000] m"});
  v.real({"min_separation", "m", "minimum distance between any two starts and any two goals"},
         c.min_separation, {0.0, 100.0, "[0, 100] m"});
}

void for_each_field(SquareCrossing& s, FieldVisitor& v) {
  v.real({"square_width", "m", "side of the square"}, s.width, {kPositive, 1000.0, "(0, 1000] m"});
  v.real({"min_separation", "m", "minimum distance between any two starts and any two goals"},
         s.min_separation, {0.0, 100.0, "[0, 100] m"});
}

void for_each_field(RecordedScene& r, FieldVisitor& v) {
  v.real({"walks_beyond_view", "s",
          "people who come into the camera's view at its edge walk in from beyond it, and "
          "people who leave there walk on, this long at their velocity at the edge (rounded to "
          "whole annotation intervals: 0, or less than half an interval, replays the recording as "
          "it is). Of a mixture, every recorded part. docs/recorded.md"},
         r.walks_beyond_view, {0.0, 30.0, "[0, 30] s"});
}

void for_each_field(ScenarioSpec& s, FieldVisitor& v) {
  if (std::holds_alternative<FileScenario>(s.kind)) return;  // the file fixes every agent
  v.begin_section("humans_distribution");
  for_each_field(s.humans, v, human_keys_of(s));
  v.end_section();
  v.begin_section("robot");
  for_each_field(s.robot, v);
  v.end_section();
  if (auto* c = find_kind<CircleCrossing>(s)) for_each_field(*c, v);
  if (auto* q = find_kind<SquareCrossing>(s)) for_each_field(*q, v);
  if (auto* r = find_kind<RecordedScene>(s)) for_each_field(*r, v);
}

void for_each_field(ObservationConfig& o, FieldVisitor& v) {
  int_field(v, {"history", "steps",
                "k: past temporal parts per human; row size 13 + 5k (88 at k = 15, 13 at k = 0)"},
            o.history, {0, 1000});
  int_field(v, {"max_humans", "rows",
                "rows per observation (default: `scenario.humans`); fewer humans are padded "
                "(mask 0), more keep the closest"},
            o.max_humans, {1, 4096});
  enum_field(v,
             {"frame", "",
              "the frame of the vectors dp_g, dp, dv (the paper names the quantities, not their "
              "frame): `world`; `heading`, rotated into the robot's heading frame; `goal`, "
              "gym-collision-avoidance's, x axis toward the goal and theta relative to the goal "
              "direction. docs/observation.md, docs/learning.md"},
             o.frame, observation_frame_names());
  v.boolean({"normalize", "",
             "divide distances and relative positions by 5 m and the heading by pi "
             "(gym-collision-avoidance's fixed normalisation); velocities and radii unchanged"},
            o.normalize);
  v.boolean({"reveal_r_prox", "",
             "privileged, not the paper's robot: each human's hidden r_prox is a third value of "
             "its constant part (row size + 1), the upper bound of docs/adaptation.md"},
            o.reveal_r_prox);
  v.boolean({"neighbour_gap", "",
             "a human-human cue beyond the paper's rows: every temporal part also holds the "
             "human's surface distance to its nearest other human, at most 5 m (row size + k + "
             "1; docs/adaptation.md)"},
            o.neighbour_gap);
}

void for_each_reward_field(RewardModel& model, RewardWeights& w, FieldVisitor& v) {
  enum_field(v, {"model", "", "SPEC §6"}, model, reward_model_names());
  enum_field(v, {"weighting", "", "lambda_i of R_SA: 1, or proportional to 1/d_i with mean 1"},
             w.weighting, social_weighting_names());
  v.real({"R_g", "", "success reward"}, w.goal, kWeight);
  v.real({"R_c", "", "collision penalty"}, w.collision, kWeight);
  v.real({"R_time", "", "timeout penalty"}, w.timeout, kWeight);
  v.real({"R_gd1", "1/m", "per metre of progress toward the goal"}, w.progress_gain, kWeight);
  v.real({"R_gd2", "1/m", "per metre away from the goal"}, w.progress_loss, kWeight);
  v.real({"R_v", "s/m", "velocity term"}, w.velocity, kWeight);
  v.real({"R_prox", "", "personal-space term"}, w.proxemic, kWeight);
  enum_field(v,
             {"proxemic_payment", "",
              "when `R_prox` is paid, for the socially integrated R_i and the socially aware "
              "`r_0prox` term alike: on `every_step` inside a personal space, or once `per_entry` "
              "(the step the robot enters a space it was not inside at the step before). The "
              "paper: \"using sparse reward for proxemic violations leads to better results and "
              "generalization than dense reward\". Also how `human_return` is counted. "
              "docs/learning.md"},
             w.proxemic_payment, proxemic_payment_names());
  v.real({"r_si", "m", "social integration radius, centre distance"}, w.r_si,
         {kPositive, kInf, "> 0 m"});
  v.real({"r_0prox", "m", "the socially aware robot's fixed personal space"}, w.robot_r_prox,
         {0.0, kInf, ">= 0 m"});
  v.real({"R_vpref", "s/m",
          "socially integrated only: adds `-R_vpref · abs(speed_0 - v_pref)` to R_nav (the "
          "paper's other placement of the velocity reward; 0 is the paper's method)"},
         w.nav_velocity, kWeight);
  v.real({"R_step", "",
          "a cost of time beyond Table I: `-R_step` on every step, for every reward model (0 "
          "is the paper's; docs/adaptation.md)"},
         w.step_cost, kWeight);
}

// ---------------------------------------------------------------------------------------------
// Keys by scenario kind.

const std::vector<ScenarioKey>& scenario_kind_keys() {
  static const std::vector<ScenarioKey> keys = [] {
    std::vector<ScenarioKey> out;
    auto add = [&](const std::vector<std::string>& ks, const std::string& kind) {
      for (const std::string& k : ks) {
        auto it = std::find_if(out.begin(), out.end(), [&](const ScenarioKey& s) { return s.key == k; });
        if (it == out.end()) {
          out.push_back({k, kind});
        } else if (it->kinds.find(kind) == std::string::npos) {
          it->kinds += " and " + kind;
        }
      }
    };
    TopLevelKeys random, circle, square, recorded;
    ScenarioSpec spec;
    spec.kind = Passing{};
    for_each_field(spec, random);  // humans_distribution, robot
    CircleCrossing cc;
    for_each_field(cc, circle);
    SquareCrossing sq;
    for_each_field(sq, square);
    RecordedScene rs;
    for_each_field(rs, recorded);
    add(random.keys, "the random scenarios");
    add(circle.keys, "circle_crossing*");
    add(square.keys, "square_crossing");
    add(recorded.keys, "the recorded scenes");
    return out;
  }();
  return keys;
}

}  // namespace sinav

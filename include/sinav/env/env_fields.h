// The field tables of the environment's config structs (base/fields.h): one `for_each_field`
// per struct, the only place an env config key is declared with its unit, range and meaning.
// The YAML reader and writer (io/config_yaml.h), validate(), the checkpoint fingerprint and the
// tables of docs/configs.md (`sinav config keys`) all visit these. The learning settings'
// tables are in config/config_fields.h.
//
// The scenario section is the one special case: `scenario.name` (and `scenario.humans`) choose
// which scenario kind the spec holds, so they are read before its fields, and each kind has its
// own fields (for_each_field(ScenarioSpec&) visits those of the kind it holds).
#pragma once

#include <string>
#include <vector>

#include "sinav/base/fields.h"
#include "sinav/env/env.h"

namespace sinav {

// The name tables of the env config's enums.
const NameTable<CircleGoals>& circle_goals_names();            // antipodal, uniform
const NameTable<SocialWeighting>& social_weighting_names();    // uniform, inverse_distance
const NameTable<InvalidActionPolicy>& invalid_action_names();  // reject, zero

// The keys of the human distribution that act on a scenario's people: all of them for generated
// humans; r_prox and radius only for recorded people who replay their tracks; cooperation and
// unaware_share too for recorded people who react (`_reactive`). A mixture: its parts' union.
struct HumanKeys {
  bool v_pref = true, cooperation = true, unaware_share = true;
};
HumanKeys human_keys_of(const ScenarioSpec& spec);
void for_each_field(HumanDistribution& h, FieldVisitor& v, HumanKeys keys = {});
// Why each key of the human distribution that may not apply does not act on recorded people.
struct HumanKeyReason {
  std::string key, why;
};
const std::vector<HumanKeyReason>& human_key_reasons();
void for_each_field(RobotSpec& r, FieldVisitor& v);
void for_each_field(CircleCrossing& c, FieldVisitor& v);  // the keys of circle_crossing*
void for_each_field(SquareCrossing& s, FieldVisitor& v);  // the keys of square_crossing
void for_each_field(RecordedScene& r, FieldVisitor& v);   // the keys of the recorded scenes
// The scenario's fields after name and humans: the human distribution and the robot (random
// scenarios) and the kind's own keys.
void for_each_field(ScenarioSpec& s, FieldVisitor& v);
void for_each_field(ObservationConfig& o, FieldVisitor& v);
// The reward section: model, weighting and the weights.
void for_each_reward_field(RewardModel& model, RewardWeights& w, FieldVisitor& v);
// The `env` section: invalid_action, shield, shield_penalty.
void for_each_env_field(EnvConfig& c, FieldVisitor& v);

// The keys every scenario kind can have, and the kinds each belongs to ("circle_crossing*",
// "square_crossing", "the recorded scenes"), so that a key of another kind is an error saying
// which kinds it applies to.
struct ScenarioKey {
  std::string key;
  std::string kinds;
};
const std::vector<ScenarioKey>& scenario_kind_keys();

}  // namespace sinav

// Strict reading of experiment configs (docs/configs.md). The file is parsed into a YAML tree,
// the --set overrides are written into that tree (their nodes labelled, so errors name the
// override), and then every section is read through the field tables of config_fields.h by a
// YamlFieldReader: unknown keys, wrong types and values outside the fields' ranges are errors
// naming the place, the key path and what is allowed. Last, ExperimentConfig::validate() checks
// what spans fields. Writing and the fingerprint visit the same tables.
#include "sinav/io/config_yaml.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "field_yaml.h"
#include "sinav/config/config_fields.h"
#include "sinav/io/eth_ucy.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/io/scenario_yaml.h"
#include "yaml_strict.h"

namespace sinav {
namespace {

using io::NodeOrigins;
using io::StrictMap;

const std::vector<std::string> kSections = {"scenario", "sim",    "observation", "reward",
                                            "env",      "policy", "ppo",         "train"};

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  return n.IsSequence() ? "a list" : "a map";
}

// A scene file's path as a config gives it, absolute: relative to the config file, or to the
// working directory when the name comes from an override or a flag.
std::string scene_path(const StrictMap& m, const YAML::Node& name_node, const std::string& source,
                       const std::string& name) {
  std::filesystem::path path(name);
  const bool from_override = m.origins() != nullptr && m.origins()->find(name_node) != nullptr;
  if (path.is_relative() && !from_override) {
    path = std::filesystem::path(source).parent_path() / path;
  }
  return std::filesystem::absolute(path).lexically_normal().string();
}

// `name` and `humans` through the scenario catalogue: the kind, whose fields are read next.
ScenarioSpec read_scenario_name(StrictMap& m, const std::string& source) {
  const YAML::Node name_node = m.node("name");
  std::string name = m.text("name", "circle_crossing");
  int humans = -1;
  if (m.has("humans")) {
    int64_t h = 7;
    io::YamlFieldReader probe(m);
    probe.integer({"humans", "", ""}, h, {1, kMaxHumans});
    humans = static_cast<int>(h);
  }
  const bool file = is_scene_path(name);
  if (file) name = scene_path(m, name_node, source, name);
  try {
    return resolve_scenario(name, humans);
  } catch (const ScenarioNameError& e) {
    const char* key = e.key() == ScenarioNameError::Key::kHumans ? "humans" : "name";
    m.fail(m.node(key), key, e.what());
  } catch (const std::runtime_error& e) {
    // A recording's error names its file and line; a scene file's is placed at the key too.
    if (!file) throw;
    throw std::runtime_error(
        m.where(name_node, "name", std::string("cannot use the scene file: ") + e.what()));
  }
}

// A key of another kind is an error saying where it applies, not an unknown key; likewise a key
// of the human distribution that does not act on recorded people.
void refuse_keys_of_other_kinds(StrictMap& m, const ScenarioSpec& spec) {
  TopLevelKeys own;
  ScenarioSpec copy = spec;  // the visitors take references
  for_each_field(copy, own);
  const std::string for_what = " (scenario.name is '" + spec.name + "')";
  for (const ScenarioKey& k : scenario_kind_keys()) {
    if (own.contains(k.key) || !m.has(k.key)) continue;
    std::string why;
    if (std::holds_alternative<FileScenario>(spec.kind)) {
      why = "does not apply to a scene file (the file fixes every agent)";
    } else if (std::holds_alternative<Passing>(spec.kind)) {
      why = "does not apply to the fixed passing layout" + for_what;
    } else {
      why = "applies only to " + k.kinds + for_what;
    }
    m.fail(m.node(k.key), k.key, why);
  }
  if (!m.has("humans_distribution")) return;
  StrictMap h = m.child("humans_distribution");
  TopLevelKeys acting;
  HumanDistribution probe;
  for_each_field(probe, acting, human_keys_of(spec));
  for (const HumanKeyReason& r : human_key_reasons()) {
    if (!acting.contains(r.key) && h.has(r.key)) {
      h.fail(h.node(r.key), r.key, "does not apply to recorded people" + for_what + ": " + r.why);
    }
  }
}

// The scenario section: `name` (and `humans`) pick the kind, then the kind's fields.
void read_scenario(StrictMap& m, const std::string& source, ScenarioSpec* spec) {
  *spec = read_scenario_name(m, source);
  refuse_keys_of_other_kinds(m, *spec);
  io::YamlFieldReader reader(m);
  for_each_field(*spec, reader);
  m.finish();
  // The walks beyond the view are part of the recordings the scene holds: built for the key read.
  if (const auto* rs = find_kind<RecordedScene>(*spec)) {
    set_walks_beyond_view(*spec, rs->walks_beyond_view);
  }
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
                    NodeOrigins* origins, const std::string& flag = "") {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) {
    throw std::invalid_argument("--set " + text + ": expected key.path=value");
  }
  const std::string key = trim(text.substr(0, eq));
  const std::string value = trim(text.substr(eq + 1));
  const std::string label = flag.empty() ? "--set " + key : flag;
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

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string experiment_config_to_yaml(const ExperimentConfig& config) {
  ExperimentConfig cfg = config;  // the visitors take references; the writers only read
  std::ostringstream o;
  o << "# sinav experiment config, fully resolved (every key; see docs/configs.md).\n";
  ScenarioSpec& spec = cfg.env.scenario;
  const auto* file = std::get_if<FileScenario>(&spec.kind);
  o << "scenario:\n";
  o << "  name: " << (file ? quoted(file->path) : spec.name) << "\n";
  // A recorded scene's people come from the recording (the key would be refused on reading);
  // a mixture's `humans` are its circle or square part's, if it has one.
  const int humans = std::holds_alternative<RecordedScene>(spec.kind) ? -1
                     : std::holds_alternative<ScenarioMixture>(spec.kind)
                         ? scenario_generated_humans(spec)
                         : scenario_num_humans(spec);
  if (humans >= 0) o << "  humans: " << humans << "\n";
  io::YamlFieldWriter scenario(o, 1);
  for_each_field(spec, scenario);
  io::YamlFieldWriter rest(o, 0);
  for_each_field(cfg, rest);
  return o.str();
}

std::string experiment_config_fingerprint(const ExperimentConfig& config,
                                          const std::vector<std::string>& skip) {
  ExperimentConfig cfg = config;
  std::ostringstream o;
  ScenarioSpec& spec = cfg.env.scenario;
  o << "scenario.name = " << spec.name << "\n";
  o << "scenario.humans = " << scenario_num_humans(spec) << "\n";
  if (std::holds_alternative<ScenarioMixture>(spec.kind)) {
    o << "scenario.generated_humans = " << scenario_generated_humans(spec) << "\n";
  }
  if (const auto* c = find_kind<CircleCrossing>(spec)) {
    o << "scenario.proxemics = " << static_cast<int>(c->proxemics) << "\n";
  } else if (const auto* p = std::get_if<Passing>(&spec.kind)) {
    o << "scenario.passing_r_prox = " << io::shortest(p->r_prox) << "\n";
    if (p->r_prox_second) {
      o << "scenario.passing_r_prox_second = " << io::shortest(*p->r_prox_second) << "\n";
    }
    if (p->random_layout) o << "scenario.passing_random_layout = 1\n";
  } else if (const auto* f = std::get_if<FileScenario>(&spec.kind)) {
    // The scene's agents, every field (a changed file is another run).
    o << "scenario.time_limit = " << io::shortest(f->time_limit) << "\n";
    for (size_t i = 0; i < f->agents.size(); ++i) {
      io::FieldValuesWriter values;
      AgentParams a = f->agents[i];
      for_each_field(a, values);
      o << "scenario.agents[" << i << "] = " << values.line << "\n";
    }
  }
  io::FingerprintWriter scenario(o, skip);
  scenario.begin_section("scenario");
  for_each_field(spec, scenario);
  scenario.end_section();
  io::FingerprintWriter rest(o, skip);
  for_each_field(cfg, rest);
  return o.str();
}

std::string scenario_name_override(const std::string& name) {
  return "scenario.name=" + quoted(name);
}

namespace {

// Where an error message comes from: an override or a flag the user typed (the label starts it,
// or the key it set is named in a rule across keys), or the text.
void throw_located_in_input(const std::string& msg, const std::vector<std::string>& overrides,
                            const std::vector<FlagOverride>& flags) {
  if (msg.rfind("--set ", 0) == 0) throw OverrideError(msg);
  for (const FlagOverride& f : flags) {
    if (msg.rfind(f.flag + ":", 0) == 0 || msg.rfind(f.flag + " ", 0) == 0) throw OverrideError(msg);
  }
  // A rule across keys ("ppo.n_steps = 2048 must be divisible by train.num_envs = 3") names the
  // typed value that took part in it.
  auto key_of = [](const std::string& assignment) {
    return trim(assignment.substr(0, assignment.find('=')));
  };
  for (const FlagOverride& f : flags) {
    const std::string key = key_of(f.assignment);
    if (msg.find(key + " ") != std::string::npos) {
      throw OverrideError(msg + " (" + key + " was set by " + f.flag + " " +
                          trim(f.assignment.substr(f.assignment.find('=') + 1)) + ")");
    }
  }
  for (const std::string& o : overrides) {
    const std::string key = key_of(o);
    if (msg.find(key + " ") != std::string::npos) {
      throw OverrideError(msg + " (" + key + " was set by --set " + o + ")");
    }
  }
  throw std::invalid_argument(msg);
}

ExperimentConfig parse_config_tree(const std::string& text, const std::string& source_name,
                                   const std::vector<std::string>& overrides,
                                   const std::vector<FlagOverride>& flags);

}  // namespace

ExperimentConfig parse_experiment_config(const std::string& text, const std::string& source_name,
                                         const std::vector<std::string>& overrides,
                                         const std::vector<FlagOverride>& flags) {
  try {
    return parse_config_tree(text, source_name, overrides, flags);
  } catch (const OverrideError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw_located_in_input(e.what(), overrides, flags);
  }
  return {};  // not reached
}

namespace {

ExperimentConfig parse_config_tree(const std::string& text, const std::string& source_name,
                                   const std::vector<std::string>& overrides,
                                   const std::vector<FlagOverride>& flags) {
  YAML::Node root = io::parse_yaml(text, source_name);
  if (!root.IsNull() && !root.IsMap()) {
    throw std::invalid_argument(io::located(
        source_name, root,
        "an experiment config must be a map of sections (allowed: " + join_names(kSections) + ")"));
  }
  if (root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));  // an empty file
  auto origins = std::make_shared<NodeOrigins>();
  for (const std::string& o : overrides) apply_override(root, source_name, o, origins.get());
  for (const FlagOverride& f : flags) {
    apply_override(root, source_name, f.assignment, origins.get(), f.flag);
  }

  StrictMap top(root, source_name, "", origins);
  ExperimentConfig cfg;
  {
    StrictMap m = top.child("scenario");
    read_scenario(m, source_name, &cfg.env.scenario);
  }
  // observation.max_humans defaults to the scenario's number of humans (a recorded crowd larger
  // than an observation can be: its closest kMaxHumans).
  cfg.env.observation.max_humans = std::clamp(scenario_num_humans(cfg.env.scenario), 1, kMaxHumans);
  io::YamlFieldReader reader(top);
  for_each_field(cfg, reader);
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

}  // namespace

ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::vector<std::string>& overrides,
                                        const std::vector<FlagOverride>& flags) {
  const std::string text = path.empty() ? std::string() : io::read_text_file(path);
  // An empty file is more likely a mistake (a wrong path, a truncated copy) than a wish for the
  // defaults, which `default` or `{}` ask for.
  if (!path.empty() && io::parse_yaml(text, path).IsNull()) {
    throw std::invalid_argument(path + ": the file is empty (write {} or use `default` for the "
                                       "defaults)");
  }
  return parse_experiment_config(text, path.empty() ? "defaults" : path, overrides, flags);
}

}  // namespace sinav

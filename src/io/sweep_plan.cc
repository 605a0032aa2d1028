#include "sinav/io/sweep_plan.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "sinav/base/files.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/progress_csv.h"
#include "sinav/io/run_dir.h"
#include "sinav/io/scenario_catalogue.h"
#include "yaml_strict.h"

namespace sinav {

namespace fs = std::filesystem;

namespace {

// A name that becomes one directory level: letters, digits, '.', '_', '-', not "." or "..".
bool plain_directory_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > 200) return false;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

constexpr const char* kNameRule = "letters, digits, '.', '_' and '-' only, not '.' or '..'";

void read_configs(io::StrictMap& top, const fs::path& base, SweepPlan* plan) {
  const YAML::Node configs = top.node("configs");
  if (!configs.IsSequence() || configs.size() == 0) {
    top.fail(configs, "configs", "must be a non-empty list of experiment config files");
  }
  std::set<std::string> stems;
  for (const YAML::Node& c : configs) {
    if (!c.IsScalar()) top.fail(c, "configs", "expected a file name");
    const fs::path p(c.Scalar());
    const std::string stem = p.stem().string();
    if (!plain_directory_name(stem)) {
      top.fail(c, "configs", "the file name '" + stem + "' names the run directories: " + kNameRule);
    }
    if (!stems.insert(stem).second) {
      top.fail(c, "configs", "two configs named '" + stem + "' would share run directories");
    }
    plan->configs.push_back((p.is_relative() ? base / p : p).lexically_normal().string());
  }
}

void read_seeds(io::StrictMap& top, SweepPlan* plan) {
  const YAML::Node seeds = top.node("seeds");
  if (seeds.IsScalar()) {
    const int n = top.integer("seeds", 1, 1, 100000);
    for (int s = 0; s < n; ++s) plan->seeds.push_back(static_cast<uint64_t>(s));
    return;
  }
  if (!seeds.IsSequence() || seeds.size() == 0) {
    top.fail(seeds, "seeds", "expected a count (seeds 0..N-1) or a non-empty list of seeds");
  }
  std::set<uint64_t> seen;
  for (const YAML::Node& s : seeds) {
    uint64_t v = 0;
    if (!s.IsScalar() || s.Scalar().find_first_not_of("0123456789") != std::string::npos ||
        !YAML::convert<uint64_t>::decode(s, v)) {
      top.fail(s, "seeds", "expected a seed 0 to 2^64 - 1");
    }
    if (!seen.insert(v).second) top.fail(s, "seeds", "seed " + s.Scalar() + " appears twice");
    plan->seeds.push_back(v);
  }
}

void read_variants(io::StrictMap& top, const std::string& path, SweepPlan* plan) {
  const YAML::Node variants = top.node("variants");
  if (!variants.IsDefined() || variants.IsNull()) {
    plan->variants.push_back("base");
    plan->variant_sets.emplace_back();
    return;
  }
  if (!variants.IsSequence() || variants.size() == 0) {
    top.fail(variants, "variants", "must be a non-empty list of {name, set}");
  }
  std::set<std::string> names;
  for (size_t k = 0; k < variants.size(); ++k) {
    io::StrictMap v(variants[k], path, "variants[" + std::to_string(k) + "]");
    const std::string name = v.text("name", "");
    if (!plain_directory_name(name)) {
      v.fail(variants[k], "name", "is required and names a run directory: " + std::string(kNameRule));
    }
    if (!names.insert(name).second) v.fail(v.node("name"), "name", "'" + name + "' appears twice");
    plan->variants.push_back(name);
    plan->variant_sets.push_back(io::override_list(v, "set"));
    v.finish();
  }
}

void read_eval(io::StrictMap& top, const std::string& path, SweepPlan* plan) {
  const YAML::Node eval = top.node("eval");
  if (!eval.IsDefined() || eval.IsNull()) return;
  io::StrictMap e(eval, path, "eval");
  const YAML::Node scenarios = e.node("scenarios");
  if (!scenarios.IsSequence() || scenarios.size() == 0) {
    e.fail(scenarios, "scenarios", "must be a non-empty list of scenario names");
  }
  for (const YAML::Node& s : scenarios) {
    if (!s.IsScalar()) e.fail(s, "scenarios", "expected a scenario name");
    try {
      check_scenario_name(s.Scalar());
    } catch (const ScenarioNameError& err) {
      e.fail(s, "scenarios", err.what());
    }
    plan->eval.scenarios.push_back(s.Scalar());
  }
  plan->eval.episodes = e.integer("episodes", plan->eval.episodes, 1, 1000000);
  plan->eval.seed = e.seed("seed", plan->eval.seed);
  plan->eval.adaptation = e.boolean("adaptation", false);
  e.finish();
}

std::string cell_label(const SweepCell& c) {
  return "cell " + std::to_string(c.index) + " (" + c.config_name + ", " + c.variant + ", seed " +
         std::to_string(c.seed) + ")";
}

}  // namespace

SweepPlan load_sweep_plan(const std::string& path) {
  return parse_sweep_plan(io::read_text_file(path), path);
}

SweepPlan parse_sweep_plan(const std::string& text, const std::string& path) {
  const YAML::Node root = io::parse_yaml(text, path);
  if (!root.IsMap()) {
    throw std::invalid_argument(io::located(
        path, root,
        "a sweep plan must be a map with keys name, out, configs, seeds, set, variants, eval"));
  }
  io::StrictMap top(root, path, "");
  SweepPlan plan;
  plan.path = path;
  plan.name = top.text("name", fs::path(path).stem().string());
  plan.out = top.text("out", "runs/sweeps/" + plan.name);
  if (plan.out.empty()) top.fail(top.node("out"), "out", "must be a directory name");
  // Written as the directory it names (runs/../eps/x is eps/x), so that every cell's directory is
  // a plain path under it (fuzz_sweep_plan).
  plan.out = fs::path(plan.out).lexically_normal().string();
  if (plan.out.size() > 1 && plan.out.back() == '/') plan.out.pop_back();
  read_configs(top, fs::path(path).parent_path(), &plan);
  read_seeds(top, &plan);
  plan.set = io::override_list(top, "set");
  read_variants(top, path, &plan);
  read_eval(top, path, &plan);
  top.finish();
  return plan;
}

int64_t SweepPlan::num_cells() const {
  return static_cast<int64_t>(configs.size() * variants.size() * seeds.size());
}

SweepCell SweepPlan::cell(int64_t index) const {
  if (index < 0 || index >= num_cells()) {
    throw std::out_of_range("cell " + std::to_string(index) + ": the plan has cells 0 to " +
                            std::to_string(num_cells() - 1));
  }
  const int64_t s = static_cast<int64_t>(seeds.size()), v = static_cast<int64_t>(variants.size());
  const size_t config = static_cast<size_t>(index / (v * s));
  const size_t variant = static_cast<size_t>((index / s) % v);
  SweepCell c;
  c.index = index;
  c.config_path = configs[config];
  c.config_name = fs::path(c.config_path).stem().string();
  c.variant = variants[variant];
  c.seed = seeds[static_cast<size_t>(index % s)];
  c.overrides = set;
  c.overrides.insert(c.overrides.end(), variant_sets[variant].begin(),
                     variant_sets[variant].end());
  c.overrides.push_back("train.seed=" + std::to_string(c.seed));
  c.run_dir = (fs::path(out) / c.config_name / c.variant / ("seed" + std::to_string(c.seed)))
                  .string();
  return c;
}

void check_sweep_plan(const SweepPlan& plan) {
  const int64_t s = static_cast<int64_t>(plan.seeds.size());
  for (int64_t first = 0; first < plan.num_cells(); first += s) {
    const SweepCell c = plan.cell(first);  // the config and variant's first seed
    try {
      (void)sweep_cell_config(c);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(plan.path + ": " + cell_label(c) + ": " + e.what());
    }
  }
}

ExperimentConfig sweep_cell_config(const SweepCell& cell) {
  try {
    return load_experiment_config(cell.config_path, cell.overrides);
  } catch (const std::invalid_argument& e) {
    // The plan's own text, not what a user typed: a plain config error naming the cell.
    throw std::invalid_argument(cell_label(cell) + ": " + e.what());
  }
}

std::string sweep_eval_path(const SweepCell& cell) { return RunDir{cell.run_dir}.eval(); }

SweepCellStatus sweep_cell_status(const SweepPlan& plan, const SweepCell& cell) {
  const RunDir run{cell.run_dir};
  std::error_code ec;
  if (!fs::exists(run.progress_csv(), ec)) return {SweepCellState::kPending, ""};
  // The run's own config against the cell's: a changed plan leaves its old runs stale. The budget
  // is compared apart (below): a run can be continued to more steps.
  if (!fs::exists(run.config(), ec)) return {SweepCellState::kDamaged, run.config() + " is missing"};
  const std::vector<std::string> budget = {"train.total_steps", "train.checkpoint_every"};
  const ExperimentConfig wanted = sweep_cell_config(cell);
  std::string theirs;
  try {
    theirs = experiment_config_fingerprint(load_experiment_config(run.config()), budget);
  } catch (const std::exception& e) {
    return {SweepCellState::kStale, std::string("its config.yaml does not load: ") + e.what()};
  }
  const std::string ours = experiment_config_fingerprint(wanted, budget);
  if (theirs != ours) {
    // The first key that differs.
    size_t at = 0;
    while (at < theirs.size() && at < ours.size() && theirs[at] == ours[at]) ++at;
    const size_t line = theirs.rfind('\n', at) == std::string::npos ? 0 : theirs.rfind('\n', at) + 1;
    return {SweepCellState::kStale,
            "its run has " + theirs.substr(line, theirs.find('\n', line) - line) +
                ", the plan's cell " + ours.substr(line, ours.find('\n', line) - line)};
  }
  if (!fs::exists(run.summary(), ec)) return {SweepCellState::kPartial, ""};
  RunSummary summary;
  try {
    summary = read_run_summary(run.summary());
    if (read_progress_csv(run.progress_csv()).rows() == 0) {
      return {SweepCellState::kDamaged, run.progress_csv() + " has no rows"};
    }
  } catch (const std::exception& e) {
    return {SweepCellState::kDamaged, e.what()};
  }
  // A run stops at the first update at or past its budget (2,000,896 steps for 2 M).
  const int64_t total = wanted.train.total_steps;
  if (summary.steps >= total + wanted.ppo.n_steps) {
    return {SweepCellState::kStale, "its run has " + std::to_string(summary.steps) +
                                        " steps, the plan's cell train.total_steps = " +
                                        std::to_string(total)};
  }
  // Finished for a smaller budget and not converged: to be continued to the cell's.
  if (summary.steps < total && !summary.converged) return {SweepCellState::kPartial, ""};
  if (!plan.eval.enabled()) return {SweepCellState::kDone, ""};
  if (!fs::exists(run.eval(), ec)) return {SweepCellState::kTrained, ""};
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(run.eval(), size_t{1} << 26), nullptr,
                                                   /*allow_exceptions=*/false);
    if (!j.is_array() || j.size() != plan.eval.scenarios.size()) {
      return {SweepCellState::kDamaged, run.eval() + " is not an array of " +
                                            std::to_string(plan.eval.scenarios.size()) +
                                            " scenario evaluations"};
    }
  } catch (const std::runtime_error& e) {
    return {SweepCellState::kDamaged, e.what()};
  }
  if (plan.eval.adaptation && !fs::exists(run.adaptation(), ec)) {
    return {SweepCellState::kTrained, ""};
  }
  return {SweepCellState::kDone, ""};
}

const NameTable<SweepCellState>& sweep_cell_state_names() {
  static const NameTable<SweepCellState> names(
      "sweep cell state", {"pending", "partial", "trained", "done", "stale", "damaged"});
  return names;
}

}  // namespace sinav

#include "sinav/io/sweep_plan.h"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "sinav/io/config_yaml.h"
#include "yaml_strict.h"

namespace sinav {

namespace fs = std::filesystem;

SweepPlan load_sweep_plan(const std::string& path) {
  const std::string text = io::read_text_file(path);
  const YAML::Node root = io::parse_yaml(text, path);
  if (!root.IsMap()) {
    throw std::invalid_argument(io::located(
        path, root, "a sweep plan must be a map with keys name, out, configs, seeds, set, variants"));
  }
  io::StrictMap top(root, path, "");
  SweepPlan plan;
  plan.name = top.text("name", fs::path(path).stem().string());
  plan.out = top.text("out", "runs/sweeps/" + plan.name);
  const fs::path base = fs::path(path).parent_path();

  const YAML::Node configs = top.node("configs");
  if (!configs.IsSequence() || configs.size() == 0) {
    top.fail(configs, "configs", "must be a non-empty list of experiment config files");
  }
  std::set<std::string> stems;
  for (const YAML::Node& c : configs) {
    if (!c.IsScalar()) top.fail(c, "configs", "expected a file name");
    const fs::path p(c.Scalar());
    if (!stems.insert(p.stem().string()).second) {
      top.fail(c, "configs", "two configs named '" + p.stem().string() +
                                 "' would share run directories");
    }
    plan.configs.push_back((p.is_relative() ? base / p : p).lexically_normal().string());
  }

  const YAML::Node seeds = top.node("seeds");
  if (seeds.IsScalar()) {
    const int n = top.integer("seeds", 1, 1, 100000);
    for (int s = 0; s < n; ++s) plan.seeds.push_back(static_cast<uint64_t>(s));
  } else if (seeds.IsSequence() && seeds.size() > 0) {
    std::set<uint64_t> seen;
    for (const YAML::Node& s : seeds) {
      uint64_t v = 0;
      if (!s.IsScalar() || s.Scalar().find_first_not_of("0123456789") != std::string::npos ||
          !YAML::convert<uint64_t>::decode(s, v)) {
        top.fail(s, "seeds", "expected a seed 0 to 2^64 - 1");
      }
      if (!seen.insert(v).second) top.fail(s, "seeds", "seed " + s.Scalar() + " appears twice");
      plan.seeds.push_back(v);
    }
  } else {
    top.fail(seeds, "seeds", "expected a count (seeds 0..N-1) or a non-empty list of seeds");
  }

  const std::vector<std::string> common = io::override_list(top, "set");
  std::vector<std::vector<std::string>> variant_sets;
  const YAML::Node variants = top.node("variants");
  if (!variants.IsDefined() || variants.IsNull()) {
    plan.variants.push_back("base");
    variant_sets.emplace_back();
  } else {
    if (!variants.IsSequence() || variants.size() == 0) {
      top.fail(variants, "variants", "must be a non-empty list of {name, set}");
    }
    std::set<std::string> names;
    for (size_t k = 0; k < variants.size(); ++k) {
      io::StrictMap v(variants[k], path, "variants[" + std::to_string(k) + "]");
      const std::string name = v.text("name", "");
      if (name.empty() || name.find_first_of("/ \t") != std::string::npos) {
        v.fail(variants[k], "name", "is required (a directory name: no '/' or spaces)");
      }
      if (!names.insert(name).second) v.fail(v.node("name"), "name", "'" + name + "' appears twice");
      plan.variants.push_back(name);
      variant_sets.push_back(io::override_list(v, "set"));
      v.finish();
    }
  }
  const YAML::Node eval = top.node("eval");
  if (eval.IsDefined() && !eval.IsNull()) {
    io::StrictMap e(eval, path, "eval");
    const YAML::Node scenarios = e.node("scenarios");
    if (!scenarios.IsSequence() || scenarios.size() == 0) {
      e.fail(scenarios, "scenarios", "must be a non-empty list of scenario names");
    }
    for (const YAML::Node& s : scenarios) {
      if (!s.IsScalar()) e.fail(s, "scenarios", "expected a scenario name");
      try {
        (void)scenario_by_name(s.Scalar());
      } catch (const std::invalid_argument& err) {
        e.fail(s, "scenarios", err.what());
      }
      plan.eval.scenarios.push_back(s.Scalar());
    }
    plan.eval.episodes = e.integer("episodes", plan.eval.episodes, 1, 1000000);
    plan.eval.seed = static_cast<uint64_t>(e.integer("seed", 1000, 0, 1 << 30));
    e.finish();
  }
  top.finish();

  for (const std::string& config : plan.configs) {
    for (size_t v = 0; v < plan.variants.size(); ++v) {
      for (uint64_t seed : plan.seeds) {
        SweepCell cell;
        cell.index = static_cast<int>(plan.cells.size());
        cell.config_path = config;
        cell.config_name = fs::path(config).stem().string();
        cell.variant = plan.variants[v];
        cell.seed = seed;
        cell.overrides = common;
        cell.overrides.insert(cell.overrides.end(), variant_sets[v].begin(), variant_sets[v].end());
        cell.overrides.push_back("train.seed=" + std::to_string(seed));
        cell.run_dir = (fs::path(plan.out) / cell.config_name / cell.variant /
                        ("seed" + std::to_string(seed)))
                           .string();
        try {
          (void)sweep_cell_config(cell);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(path + ": cell " + std::to_string(cell.index) + " (" +
                                      cell.config_name + ", " + cell.variant + ", seed " +
                                      std::to_string(seed) + "): " + e.what());
        }
        plan.cells.push_back(std::move(cell));
      }
    }
  }
  return plan;
}

ExperimentConfig sweep_cell_config(const SweepCell& cell) {
  return load_experiment_config(cell.config_path, cell.overrides);
}

std::string sweep_eval_path(const SweepCell& cell) {
  return (fs::path(cell.run_dir) / "eval.json").string();
}

}  // namespace sinav

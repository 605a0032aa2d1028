// `sinav config check|show FILE [--set key.path=value ...]`: read an experiment config strictly
// and report whether it is valid, or print it fully resolved (docs/configs.md).
// `sinav config keys [SECTION]`: the key tables of docs/configs.md, from the field tables.
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "sinav/io/config_docs.h"
#include "sinav/io/config_yaml.h"

namespace sinav::cli {
namespace {

struct ConfigArgs {
  std::string file;
  std::vector<std::string> overrides;
};

// The shape of an override is a usage matter (exit 2); its key and value are checked with the file.
void check_override_syntax(const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("--set '" + o + "': expected key.path=value, e.g. --set reward.r_si=2.0");
    }
  }
}

void add_config_options(CLI::App* sub, ConfigArgs* args) {
  sub->add_option("file", args->file, "experiment config (YAML)")->required();
  sub->add_option("--set", args->overrides,
                  "override one value, key.path=value in YAML syntax (repeatable), e.g. "
                  "--set ppo.n_steps=1024 --set policy.policy_layers=[128,128]")
      ->allow_extra_args(false);
}

}  // namespace

void add_config(CLI::App& app) {
  CLI::App* config = app.add_subcommand("config", "Check or print an experiment config");
  config->require_subcommand(1);

  auto check_args = std::make_shared<ConfigArgs>();
  CLI::App* check = config->add_subcommand(
      "check", "Read a config strictly; print 'FILE: ok' or the error (exit 1)");
  add_config_options(check, check_args.get());

  auto show_args = std::make_shared<ConfigArgs>();
  CLI::App* show =
      config->add_subcommand("show", "Print the config fully resolved, every default filled in");
  add_config_options(show, show_args.get());

  auto keys_section = std::make_shared<std::string>();
  CLI::App* keys = config->add_subcommand(
      "keys", "Print the keys of every section (or of SECTION) with default, unit, range, meaning");
  keys->add_option("section", *keys_section, "e.g. sim, reward, scenario.robot");

  register_command(config, [check, check_args, show_args, keys, keys_section] {
    if (keys->parsed()) {
      const std::vector<std::string>& sections = config_sections_with_tables();
      if (!keys_section->empty()) {
        if (std::find(sections.begin(), sections.end(), *keys_section) == sections.end()) {
          std::string known;
          for (const std::string& s : sections) known += (known.empty() ? "" : ", ") + s;
          throw UsageError("unknown config section '" + *keys_section + "' (known: " + known + ")");
        }
        std::cout << config_keys_markdown(*keys_section);
        return 0;
      }
      for (const std::string& s : sections) {
        std::cout << "`" << s << "`:\n\n" << config_keys_markdown(s) << "\n";
      }
      return 0;
    }
    const bool checking = check->parsed();
    const ConfigArgs& args = checking ? *check_args : *show_args;
    check_override_syntax(args.overrides);
    // `default` (as in `sinav train default`) is Table I without a file.
    const bool defaults = args.file == "default" || args.file == "paper";
    const ExperimentConfig cfg = load_experiment_config(defaults ? "" : args.file, args.overrides);
    if (checking) {
      std::cout << args.file << ": ok\n";
    } else {
      std::cout << experiment_config_to_yaml(cfg);
    }
    return 0;
  });
}

}  // namespace sinav::cli

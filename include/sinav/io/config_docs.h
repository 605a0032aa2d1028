// docs/configs.md's key tables, made from the field tables (config/config_fields.h,
// env/env_fields.h) and the scenario catalogue's names: `sinav config keys` prints them and
// scripts/update_config_docs.py writes them into the page.
#pragma once

#include <string>
#include <vector>

namespace sinav {

// The table of one section ("sim", "reward", "scenario.humans_distribution", ...): key,
// default, unit, allowed, meaning, from the field table and a default-constructed config.
std::string config_keys_markdown(const std::string& section);
const std::vector<std::string>& config_sections_with_tables();

}  // namespace sinav

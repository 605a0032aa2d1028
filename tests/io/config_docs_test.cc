// docs/configs.md (io/config_docs.h) shows exactly what the field tables declare, and the range
// checks they drive reject what they say they reject.
#include "sinav/io/config_docs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "sinav/config/config_fields.h"
#include "sinav/config/experiment_config.h"

namespace sinav {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ConfigFields, DocsTablesAreTheGeneratedOnes) {
  const std::string doc = read_file(std::string(SINAV_SOURCE_DIR) + "/docs/configs.md");
  ASSERT_FALSE(doc.empty());
  const std::regex block(
      R"(<!-- sinav config keys (\S+) -->\n([\s\S]*?)<!-- end of generated table -->)");
  std::vector<std::string> seen;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator();
       ++it) {
    const std::string section = (*it)[1];
    seen.push_back(section);
    EXPECT_EQ((*it)[2].str(), config_keys_markdown(section))
        << "docs/configs.md's table of " << section
        << " is stale: run scripts/update_config_docs.py build/sinav";
  }
  EXPECT_EQ(seen, config_sections_with_tables());
}

TEST(ConfigFields, EveryTableListsItsKeys) {
  for (const std::string& section : config_sections_with_tables()) {
    const std::string table = config_keys_markdown(section);
    const size_t rows = std::count(table.begin(), table.end(), '\n') - 2;  // header, rule
    EXPECT_GE(rows, 1u) << section;
  }
  EXPECT_NE(config_keys_markdown("reward").find("| `R_prox` | 1.1 |"), std::string::npos);
  EXPECT_NE(config_keys_markdown("sim").find("| `dt` | 0.2 | s | [0.001, 10] |"),
            std::string::npos);
}

TEST(ConfigFields, RangeCheckNamesTheKeyAndTheRange) {
  ExperimentConfig c;
  c.env.reward.r_si = -1.0;
  try {
    c.validate();
    FAIL() << "negative r_si accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reward.r_si"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
  }
  c = ExperimentConfig{};
  c.ppo.n_epochs = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = ExperimentConfig{};
  EXPECT_NO_THROW(c.validate());
}

}  // namespace
}  // namespace sinav

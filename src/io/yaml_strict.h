// Strict reading of YAML maps: every key must be known, every value of the right type and range;
// errors name the file, the line and the full key path. Private to src/io.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "sinav/base/math.h"

namespace sinav::io {

// Nodes that did not come from the file (command-line overrides): an error at such a node names
// its label ("--set reward.r_si") instead of FILE:LINE.
class NodeOrigins {
 public:
  // Labels `node` and every node below it (keys, values, list items).
  void add(const YAML::Node& node, const std::string& label);
  // The label of `node`, or nullptr when it came from the file.
  const std::string* find(const YAML::Node& node) const;

 private:
  std::vector<std::pair<YAML::Node, std::string>> nodes_;
};

class StrictMap {
 public:
  // `path` is the key path of this map ("" at the top, "humans[2]" inside a list). `origins`
  // (optional) labels the nodes that came from overrides; children share it.
  StrictMap(const YAML::Node& node, std::string file, std::string path,
            std::shared_ptr<const NodeOrigins> origins = nullptr);

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key) const;  // marks the key as known
  std::string key_path(const std::string& key) const;

  double number(const std::string& key, double fallback, double lo, double hi, const char* allowed);
  int integer(const std::string& key, int fallback, int lo, int hi);
  uint64_t seed(const std::string& key, uint64_t fallback);  // 0 to 2^64 - 1, decimal
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& choices = {});
  Vec2 vec2(const std::string& key);  // required
  StrictMap child(const std::string& key);

  // Throws if the map holds a key nobody asked for, listing the allowed ones.
  void finish() const;

  // Throws std::invalid_argument "FILE:LINE: key 'PATH': what" (the label of an override).
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const;
  // fail()'s message, for an error of another type.
  std::string where(const YAML::Node& at, const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }
  const NodeOrigins* origins() const { return origins_.get(); }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<const NodeOrigins> origins_;
  mutable std::set<std::string> known_;
};

// "FILE:LINE: message", or "LABEL: message" when `origins` labels the node.
std::string located(const std::string& file, const YAML::Node& at, const std::string& message,
                    const NodeOrigins* origins = nullptr);

// The list of "key.path=value" overrides under `key` of m (empty when absent); anything else is an
// error naming the item.
std::vector<std::string> override_list(StrictMap& m, const char* key);

// Parses text into a YAML node, turning yaml-cpp's parse errors into messages with file and line.
// A repeated key in any map is an error (yaml-cpp would keep the first silently), and so is a
// document of more than 2 M nodes counting every use of an alias.
YAML::Node parse_yaml(const std::string& text, const std::string& file);

// A scene's positions lie within this many metres of the origin (100 km).
constexpr double kMaxCoordinate = 1e5;

// Configs, scene files and plans are small: a directory or a file over this size is an error.
constexpr size_t kMaxTextFileBytes = size_t{64} << 20;
std::string read_text_file(const std::string& path);

}  // namespace sinav::io

// Strict reading of YAML maps: every key must be known, every value of the right type and range;
// errors name the file, the line and the full key path. Private to src/io.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "sinav/math.h"

namespace sinav::io {

class StrictMap {
 public:
  // `path` is the key path of this map ("" at the top, "humans[2]" inside a list).
  StrictMap(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key) const;  // marks the key as known
  std::string key_path(const std::string& key) const;

  double number(const std::string& key, double fallback, double lo, double hi,
                const char* allowed);
  int integer(const std::string& key, int fallback, int lo, int hi);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& choices = {});
  Vec2 vec2(const std::string& key);  // required
  StrictMap child(const std::string& key);

  // Throws if the map holds a key nobody asked for, listing the allowed ones.
  void finish() const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> known_;
};

// "FILE:LINE: message"
std::string located(const std::string& file, const YAML::Node& at, const std::string& message);

// Parses text into a YAML node, turning yaml-cpp's parse errors into messages with file and line.
YAML::Node parse_yaml(const std::string& text, const std::string& file);
std::string read_text_file(const std::string& path);

}  // namespace sinav::io

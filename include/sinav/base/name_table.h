// The names of a closed set: an enum class whose values are 0, 1, 2, ... in the order of its
// names. Every closed set has one table, and everything that turns its values into text or text
// into values uses it: the field tables (a config key's allowed values), the CLI, the checkpoint
// and model readers, Python. parse() is the one place that says which names are valid.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sinav {

// "a, b, c".
std::string join_names(const std::vector<std::string>& names);

// "unknown WHAT 'NAME' (valid: a, b, c)", `more` appended to the list when given (", or ...").
std::string unknown_name_message(const std::string& what, const std::string& name,
                                 const std::vector<std::string>& valid,
                                 const std::string& more = "");

template <typename Enum>
class NameTable {
 public:
  // `what` names the set in messages ("robot policy"); names[k] is the name of Enum(k).
  NameTable(std::string what, std::vector<std::string> names)
      : what_(std::move(what)), names_(std::move(names)) {}

  const std::string& what() const { return what_; }
  const std::vector<std::string>& names() const { return names_; }
  size_t size() const { return names_.size(); }
  const std::string& name(Enum value) const { return names_.at(static_cast<size_t>(value)); }
  const char* c_str(Enum value) const { return name(value).c_str(); }

  std::optional<Enum> find(const std::string& name) const {
    for (size_t k = 0; k < names_.size(); ++k) {
      if (names_[k] == name) return static_cast<Enum>(k);
    }
    return std::nullopt;
  }
  bool contains(const std::string& name) const { return find(name).has_value(); }

  // Throws std::invalid_argument "unknown WHAT 'NAME' (valid: a, b, c)".
  Enum parse(const std::string& name) const {
    if (const std::optional<Enum> value = find(name)) return *value;
    throw std::invalid_argument(unknown_name_message(what_, name, names_));
  }

 private:
  std::string what_;
  std::vector<std::string> names_;
};

}  // namespace sinav

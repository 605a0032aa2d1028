#include "sinav/base/name_table.h"

namespace sinav {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string unknown_name_message(const std::string& what, const std::string& name,
                                 const std::vector<std::string>& valid, const std::string& more) {
  return "unknown " + what + " '" + name + "' (valid: " + join_names(valid) + more + ")";
}

}  // namespace sinav

#include "sinav/io/run_dir.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sinav/base/files.h"

namespace sinav {
namespace {

// The JSON kinds a member of each C++ type accepts.
bool fits(const nlohmann::json& j, const int64_t*) { return j.is_number_integer(); }
bool fits(const nlohmann::json& j, const uint64_t*) { return j.is_number_unsigned(); }
bool fits(const nlohmann::json& j, const double*) { return j.is_number(); }
bool fits(const nlohmann::json& j, const std::string*) { return j.is_string(); }
bool fits(const nlohmann::json& j, const bool*) { return j.is_boolean(); }

}  // namespace

std::string run_summary_json(const RunSummary& s) {
  nlohmann::json j;  // keys sorted, as summary.json always had them
#define SINAV_MEMBER(type, name) j[#name] = s.name;
  SINAV_RUN_SUMMARY_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
  return j.dump(2) + "\n";
}

RunSummary parse_run_summary(const std::string& text, const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) throw std::runtime_error(source + ": not a JSON object (damaged summary)");
  RunSummary s;
#define SINAV_MEMBER(type, name)                                                             \
  if (!j.contains(#name) || !fits(j[#name], &s.name)) {                                      \
    throw std::runtime_error(source + ": member '" #name "' is missing or not a " #type      \
                             " (damaged summary)");                                          \
  }                                                                                          \
  s.name = j[#name].get<type>();
  SINAV_RUN_SUMMARY_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
  return s;
}

RunSummary read_run_summary(const std::string& path) {
  return parse_run_summary(read_file(path, size_t{1} << 20), path);
}

}  // namespace sinav

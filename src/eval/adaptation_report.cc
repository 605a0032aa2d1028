#include "sinav/eval/adaptation_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "sinav/base/files.h"

namespace sinav {
namespace {

const char* measure_name(ClearanceMeasure m) { return clearance_measure_names().c_str(m); }

ClearanceMeasure parse_measure(const std::string& name, const std::string& source) {
  try {
    return clearance_measure_names().parse(name);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

}  // namespace

std::string adaptation_json(const AdaptationResult& result) {
  nlohmann::json families = nlohmann::json::array();
  for (const AdaptationFamilyResult& f : result.families) {
    nlohmann::json bins = nlohmann::json::array();
    for (const AdaptationBin& b : f.bins) {
      bins.push_back({{"r_prox", b.r_prox},
                      {"humans", b.humans},
                      {"clearance", b.clearance},
                      {"entries", b.entries}});
    }
    nlohmann::json samples = nlohmann::json::array();
    for (const AdaptationSample& s : f.samples) {
      samples.push_back({s.r_prox, s.clearance, s.entries});
    }
    families.push_back({{"family", f.name},
                        {"measure", measure_name(f.measure)},
                        {"episodes", f.episodes},
                        {"collisions", f.collisions},
                        {"slope", f.fit.slope},
                        {"intercept", f.fit.intercept},
                        {"r2", f.fit.r2},
                        {"n", f.fit.n},
                        {"bins", bins},
                        {"samples", samples}});
  }
  nlohmann::json j = {{"policy", result.policy}, {"families", families}};
  return j.dump(2);
}

AdaptationResult adaptation_from_json(const std::string& text, const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("families") || !j["families"].is_array()) {
    throw std::invalid_argument(source + ": not an adaptation result (no list 'families')");
  }
  AdaptationResult r;
  try {
    r.policy = j.value("policy", "");
    for (const nlohmann::json& fj : j["families"]) {
      AdaptationFamilyResult f;
      f.name = fj.at("family").get<std::string>();
      f.measure = parse_measure(fj.at("measure").get<std::string>(), source);
      f.episodes = fj.at("episodes").get<int>();
      f.collisions = fj.at("collisions").get<int>();
      f.fit.slope = fj.at("slope").get<double>();
      f.fit.intercept = fj.at("intercept").get<double>();
      f.fit.r2 = fj.at("r2").get<double>();
      f.fit.n = fj.at("n").get<int>();
      for (const nlohmann::json& b : fj.at("bins")) {
        f.bins.push_back({b.at("r_prox").get<double>(), b.at("humans").get<int>(),
                          b.at("clearance").get<double>(), b.at("entries").get<int>()});
      }
      for (const nlohmann::json& s : fj.at("samples")) {
        f.samples.push_back({s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<int>()});
      }
      r.families.push_back(std::move(f));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return r;
}

void print_adaptation_table(std::ostream& out, const AdaptationResult& result) {
  out << "adaptation of " << result.policy
      << ": the robot's clearance (m) over the humans' hidden r_prox (m)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-9s %5s %4s %7s %5s  ", "family", "measure", "n", "col",
                "slope", "r2");
  out << line;
  if (!result.families.empty()) {
    for (const AdaptationBin& b : result.families.front().bins) {
      std::snprintf(line, sizeof line, " at %-4.2g", b.r_prox);
      out << line;
    }
    out << "   entries per grid value";
  }
  out << "\n";
  for (const AdaptationFamilyResult& f : result.families) {
    std::snprintf(line, sizeof line, "%-10s %-9s %5d %4d %+7.3f %5.2f  ", f.name.c_str(),
                  measure_name(f.measure), f.fit.n, f.collisions, f.fit.slope, f.fit.r2);
    out << line;
    for (const AdaptationBin& b : f.bins) {
      if (b.humans == 0) {
        std::snprintf(line, sizeof line, " %7s", "-");
      } else {
        std::snprintf(line, sizeof line, " %7.2f", b.clearance);
      }
      out << line;
    }
    out << "  ";
    for (const AdaptationBin& b : f.bins) out << " " << b.entries;
    out << "\n";
  }
}

void write_adaptation_csv(const std::string& path, const AdaptationResult& result) {
  std::ostringstream out;
  out << "family,measure,r_prox,clearance,entries\n";
  char line[128];
  for (const AdaptationFamilyResult& f : result.families) {
    for (const AdaptationSample& s : f.samples) {
      std::snprintf(line, sizeof line, "%s,%s,%.6f,%.6f,%d\n", f.name.c_str(),
                    measure_name(f.measure), s.r_prox, s.clearance, s.entries);
      out << line;
    }
  }
  write_file_atomic(path, out.str());
}

}  // namespace sinav

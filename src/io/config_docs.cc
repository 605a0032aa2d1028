#include "sinav/io/config_docs.h"

#include <cstdio>

#include "sinav/config/config_fields.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

std::string number(double v) {
  if (v == kInf) return "inf";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

// "`a`, `b`".
std::string code_list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "`" : ", `") + n + "`";
  return out;
}

// One Markdown row per field of the section `want` ("reward", "scenario.robot", ...).
class DocsTable : public FieldVisitor {
 public:
  explicit DocsTable(std::string want) : want_(std::move(want)) {}
  std::string rows;
  std::string doc_prefix;  // e.g. "circle_crossing* only: "

  void begin_section(const char* name) override { path_.push_back(name); }
  void end_section() override { path_.pop_back(); }
  void real(const Field& f, double& v, const RealRange& r) override {
    row(f, number(v), r.allowed);
  }
  void integer(const Field& f, int64_t& v, const IntRange& r) override {
    row(f, std::to_string(v), r.allowed());
  }
  void seed(const Field& f, uint64_t& v) override { row(f, std::to_string(v), "0 to 2^64 - 1"); }
  void boolean(const Field& f, bool& v) override {
    row(f, v ? "`true`" : "`false`", "`true`, `false`");
  }
  void choice(const Field& f, int& v, const std::vector<std::string>& names) override {
    row(f, "`" + names[v] + "`", code_list(names));
  }
  void interval(const Field& f, double& lo, double& hi, const RealRange& r) override {
    row(f, "`[" + number(lo) + ", " + number(hi) + "]`",
        "`[min, max]`, each in " + std::string(r.allowed) + ", min <= max");
  }
  void widths(const Field& f, std::vector<int>& v, const IntRange& count,
              const IntRange& width) override {
    std::string d = "`[";
    for (size_t i = 0; i < v.size(); ++i) d += (i ? ", " : "") + std::to_string(v[i]);
    row(f, d + "]`", count.allowed() + " widths, each " + width.allowed());
  }
  void point(const Field& f, Vec2& v, const RealRange& r) override {
    row(f, "`[" + number(v.x) + ", " + number(v.y) + "]`",
        "`[x, y]`, each in " + std::string(r.allowed));
  }

 private:
  void row(const Field& f, const std::string& def, const std::string& allowed) {
    std::string section;
    for (const std::string& p : path_) section += (section.empty() ? "" : ".") + p;
    if (section != want_) return;
    // The unit has its own column: "(0, 10] s" is written "(0, 10]".
    std::string range = allowed;
    const std::string unit_suffix = std::string(" ") + f.unit;
    if (*f.unit != '\0' && range.size() > unit_suffix.size() &&
        range.compare(range.size() - unit_suffix.size(), unit_suffix.size(), unit_suffix) == 0) {
      range.resize(range.size() - unit_suffix.size());
    }
    rows += "| `" + std::string(f.key) + "` | " + def + " | " + f.unit + " | " + range + " | " +
            doc_prefix + f.doc + " |\n";
  }
  std::string want_;
  std::vector<std::string> path_;
};

}  // namespace

const std::vector<std::string>& config_sections_with_tables() {
  static const std::vector<std::string> s = {"scenario",
                                             "scenario.humans_distribution",
                                             "scenario.robot",
                                             "sim",
                                             "observation",
                                             "reward",
                                             "env",
                                             "policy",
                                             "ppo",
                                             "train"};
  return s;
}

std::string config_keys_markdown(const std::string& section) {
  DocsTable t(section);
  if (section == "scenario") {
    // name and humans choose the kind (the scenario catalogue), read before the field table.
    std::string kinds;
    for (const std::string& n : built_in_scenario_names()) kinds += "`" + n + "`, ";
    const std::vector<std::string>& scenes = recorded_scene_names();  // replayed, then reactive
    const std::string replayed = code_list({scenes.begin(), scenes.begin() + scenes.size() / 2});
    t.rows += "| `name` | `circle_crossing` | | " + kinds + "a recorded scene (" + replayed +
              ", each also `_reactive`), "
              "a mixture of these joined by `+` with optional weights `*W` "
              "(`circle_crossing*4+hotel+univ`), or a scene file path ending in `.yaml`/`.yml` | "
              "the scenario (docs/scenarios.md). `circle_crossing` draws HO or HE with probability "
              "1/2 each; a mixture draws one part per episode |\n"
              "| `humans` | 7 (passing, standing: 2; scene file: its count) | | " +
              IntRange{1, kMaxHumans}.allowed() +
              " | number of humans. Passing and standing have exactly 2; a scene file fixes its "
              "own count (a different value is an error); a recorded scene has none to set; a "
              "mixture's are those of its circle or square crossing |\n"
              "| `humans_distribution` | | | map, below | the random humans' parameters, each "
              "drawn uniformly from `[min, max]` per human |\n"
              "| `robot` | | | map, below | the robot |\n";
    // The scenario's own keys: every kind's, from default specs of each kind.
    DocsTable circle(section), square(section), recorded(section);
    circle.doc_prefix = "circle_crossing*: ";
    square.doc_prefix = "square_crossing: ";
    recorded.doc_prefix = "the recorded scenes: ";
    CircleCrossing cc;
    circle.begin_section("scenario");
    for_each_field(cc, circle);
    SquareCrossing sq;
    square.begin_section("scenario");
    for_each_field(sq, square);
    RecordedScene rs;
    recorded.begin_section("scenario");
    for_each_field(rs, recorded);
    t.rows += circle.rows + square.rows + recorded.rows;
  } else if (section.rfind("scenario.", 0) == 0) {
    ScenarioSpec spec = named_scenario("circle_crossing");
    t.begin_section("scenario");
    for_each_field(spec, t);
  } else {
    ExperimentConfig c;
    for_each_field(c, t);
  }
  return "| key | default | unit | allowed | meaning |\n|---|---|---|---|---|\n" + t.rows;
}

}  // namespace sinav

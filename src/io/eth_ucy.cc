#include "sinav/io/eth_ucy.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include "sinav/base/convex_hull.h"
#include "sinav/base/files.h"
#include "yaml_strict.h"

namespace sinav {
namespace {

constexpr int64_t kFrameStep = 10;  // frame numbers between two annotations

// biwi_eth's annotations are 10 frame numbers apart like the others', but they were resampled
// (linearly) from the original ETH annotation, whose 0.4 s steps are 6 frames apart (the
// dataset's info.txt; Trajectron++ issue #67, Social-GAN issue #84): 10 frames are 2/3 s. Read
// at 0.4 s, its people walk at a median 2.45 m/s (the other files: 0.5-1.3 m/s).
double seconds_per_frame_of(const std::string& name) {
  return name == "biwi_eth" ? 0.4 / 6.0 : 0.4 / 10.0;
}

[[noreturn]] void fail(const std::string& source, int64_t line, const std::string& what) {
  throw std::invalid_argument(source + ":" + std::to_string(line) + ": " + what);
}

// At most this much of a bad line is quoted in an error, its control and non-ASCII bytes escaped.
constexpr size_t kQuotedBytes = 60;

std::string quoted_excerpt(const std::string& raw) {
  std::string out = "'";
  for (size_t k = 0; k < raw.size() && k < kQuotedBytes; ++k) {
    const unsigned char c = static_cast<unsigned char>(raw[k]);
    if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c >= 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  out += "'";
  if (raw.size() > kQuotedBytes) out += "... (" + std::to_string(raw.size()) + " bytes)";
  return out;
}

// Whether `t` is a number as the files write them (and as the scene files' YAML reads them): an
// optional sign, digits with an optional decimal point, an optional exponent. Not hex
// (`0x10`, which strtod reads as 16), not `inf`.
bool is_decimal(const std::string& t) {
  size_t k = t[0] == '+' || t[0] == '-' ? 1 : 0;
  size_t digits = 0;
  for (; k < t.size() && std::isdigit(static_cast<unsigned char>(t[k])); ++k) ++digits;
  if (k < t.size() && t[k] == '.') {
    for (++k; k < t.size() && std::isdigit(static_cast<unsigned char>(t[k])); ++k) ++digits;
  }
  if (digits == 0) return false;
  if (k < t.size() && (t[k] == 'e' || t[k] == 'E')) {
    ++k;
    if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
    const size_t first = k;
    for (; k < t.size() && std::isdigit(static_cast<unsigned char>(t[k])); ++k) {
    }
    if (k == first) return false;
  }
  return k == t.size();
}

// `nan`, `inf`, `infinity`, signed, in any case: read as a number that is then refused by name.
bool is_non_finite_word(std::string t) {
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return t == "nan" || t == "inf" || t == "infinity";
}

// An integer written as a number ("780" or "780.0"), refused when fractional or huge.
int64_t whole(double v, const std::string& source, int64_t line, const char* what) {
  if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 1e15) {
    fail(source, line, std::string(what) + " must be a whole number");
  }
  return static_cast<int64_t>(v);
}

std::string shortest(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

struct OpenTrack {
  size_t person;       // index into Recording::people
  int64_t last_frame;  // of its newest point
  int64_t last_line;
};

struct Annotation {
  int64_t frame, id;
  double x, y;
};

// One line's annotation, its numbers checked: four decimal numbers ("nan" and "inf" are read as
// numbers, to be refused by name), a whole frame and id, coordinates within the scene files'
// limit.
Annotation parse_line(const std::string& raw, const std::string& source, int64_t line) {
  std::istringstream fields(raw);
  std::vector<std::string> tokens;
  for (std::string t; tokens.size() <= 4 && fields >> t;) tokens.push_back(t);
  double values[4] = {0, 0, 0, 0};
  bool numbers = tokens.size() == 4;
  for (size_t k = 0; numbers && k < 4; ++k) {
    numbers = is_decimal(tokens[k]) || is_non_finite_word(tokens[k]);
    if (numbers) values[k] = std::strtod(tokens[k].c_str(), nullptr);
  }
  if (!numbers) {
    fail(source, line, "expected four numbers 'frame id x y', got " + quoted_excerpt(raw));
  }
  const Annotation a{whole(values[0], source, line, "the frame"),
                     whole(values[1], source, line, "the pedestrian id"), values[2], values[3]};
  if (a.frame < 0) fail(source, line, "the frame is negative");
  if (!std::isfinite(a.x) || !std::isfinite(a.y)) {
    fail(source, line, "pedestrian " + std::to_string(a.id) + ": x and y must be finite numbers");
  }
  if (std::fabs(a.x) > io::kMaxCoordinate || std::fabs(a.y) > io::kMaxCoordinate) {
    fail(source, line,
         "pedestrian " + std::to_string(a.id) + " at (" + shortest(a.x) + ", " + shortest(a.y) +
             "): coordinates must lie within ±" + std::to_string(int(io::kMaxCoordinate)) +
             " m (the scene files' limit)");
  }
  return a;
}

// A recording as its lines are read.
struct RecordingReader {
  Recording rec;
  std::unordered_map<int64_t, OpenTrack> by_id;
  int64_t frame_before = -1, people_in_frame = 0;

  // Frames in order, at most kMaxHumans people in one, each person's track contiguous.
  void add(const Annotation& a, const std::string& source, int64_t line) {
    if (a.frame < frame_before) {
      fail(source, line,
           "frame " + std::to_string(a.frame) + " comes after frame " +
               std::to_string(frame_before) + " (frames must not go backwards)");
    }
    if (a.frame != frame_before) {
      ++rec.annotated_frames;
      people_in_frame = 0;
    }
    frame_before = a.frame;
    if (++people_in_frame > kMaxHumans) {
      fail(source, line,
           "frame " + std::to_string(a.frame) + " holds more than " + std::to_string(kMaxHumans) +
               " people, the most a scene may hold");
    }
    rec.max_people_in_frame = std::max<int>(rec.max_people_in_frame, people_in_frame);
    auto it = by_id.find(a.id);
    if (it == by_id.end()) {
      by_id[a.id] = {rec.people.size(), a.frame, line};
      rec.people.push_back({a.id, a.frame, {{a.x, a.y}}});
      return;
    }
    OpenTrack& t = it->second;
    const std::string who = "pedestrian " + std::to_string(a.id);
    if (a.frame == t.last_frame) {
      fail(source, line,
           who + " appears twice in frame " + std::to_string(a.frame) + " (also line " +
               std::to_string(t.last_line) + ")");
    }
    if (a.frame != t.last_frame + kFrameStep) {
      fail(source, line,
           who + " reappears at frame " + std::to_string(a.frame) + " after frame " +
               std::to_string(t.last_frame) + " (line " + std::to_string(t.last_line) +
               "): tracks must be contiguous, " + std::to_string(kFrameStep) + " frames apart");
    }
    t.last_frame = a.frame;
    t.last_line = line;
    rec.people[t.person].points.push_back({a.x, a.y});
  }
};

}  // namespace

Recording parse_eth_ucy(const std::string& text, const std::string& source) {
  RecordingReader reader;
  Recording& rec = reader.rec;
  const size_t slash = source.find_last_of('/');
  rec.name = source.substr(slash == std::string::npos ? 0 : slash + 1);
  if (rec.name.size() > 4 && rec.name.compare(rec.name.size() - 4, 4, ".txt") == 0) {
    rec.name.resize(rec.name.size() - 4);
  }
  rec.seconds_per_frame = seconds_per_frame_of(rec.name);
  std::istringstream in(text);
  std::string raw;
  int64_t line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (raw.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank
    reader.add(parse_line(raw, source, line), source, line);
  }
  if (rec.people.empty()) {
    throw std::invalid_argument(
        source + ": no pedestrians (" +
        (line == 0 ? std::string("the file is empty") : std::to_string(line) + " blank lines") +
        ")");
  }
  sort_people(&rec.people);
  std::vector<Vec2> all;
  for (const RecordedPerson& p : rec.people) {
    all.insert(all.end(), p.points.begin(), p.points.end());
  }
  rec.area = convex_hull(std::move(all));
  return std::move(reader.rec);
}

Recording read_eth_ucy(const std::string& path) {
  std::string text;
  try {
    text = read_file(path, kMaxRecordingBytes);
  } catch (const std::runtime_error& e) {
    // Nothing unbounded is read: a link to /dev/zero ends here, named.
    throw std::runtime_error(std::string(e.what()) + " (an ETH/UCY recording is at most " +
                             std::to_string(kMaxRecordingBytes >> 20) + " MiB)");
  }
  try {
    return parse_eth_ucy(text, path);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());  // the file's contents, not what was typed (exit 1)
  }
}

std::string eth_ucy_dir() {
  const char* env = std::getenv("SINAV_DATA_DIR");
  if (env != nullptr && *env != '\0') return std::string(env) + "/eth_ucy";
  return std::string(SINAV_DATA_DIR) + "/eth_ucy";
}

namespace {

// Nobody is annotated beyond the camera's view, where a robot crossing a scene may start or end
// its path: someone who enters at the view's edge walked in from beyond it, and someone who
// leaves there walks on, for `scenario.walks_beyond_view` seconds at their velocity at the edge
// (docs/recorded.md; 3 s at walking speed reach about as far as the robot's paths leave the
// view, hotel: up to 4 m).
constexpr double kViewEdgeBand = 1.0;  // m inside the area's edge: a person appearing there entered

// A scene's recording with walks beyond the camera's view of `walk_seconds`, read once while any
// scenario holds it (a file changed after that is read again).
std::shared_ptr<const Recording> cached_recording(const std::string& file, double walk_seconds) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, double>, std::weak_ptr<const Recording>> cache;
  const std::string path = eth_ucy_dir() + "/" + file + ".txt";
  std::lock_guard<std::mutex> lock(mutex);
  std::weak_ptr<const Recording>& entry = cache[{path, walk_seconds}];
  std::shared_ptr<const Recording> recording = entry.lock();
  if (recording == nullptr) {
    recording = std::make_shared<const Recording>(
        with_walks_beyond_view(read_eth_ucy(path), walk_seconds, kViewEdgeBand));
    entry = recording;
  }
  return recording;
}

}  // namespace

void load_recordings(RecordedScene* rs) {
  rs->recordings.clear();
  rs->max_people = 0;
  for (const std::string& file : rs->files) {
    rs->recordings.push_back(cached_recording(file, rs->walks_beyond_view));
    rs->max_people = std::max(rs->max_people, rs->recordings.back()->max_people_in_frame);
  }
}

void set_walks_beyond_view(ScenarioSpec& spec, double seconds) {
  auto set = [seconds](ScenarioSpec& part) {
    auto* rs = std::get_if<RecordedScene>(&part.kind);
    if (rs == nullptr) return;
    rs->walks_beyond_view = seconds;
    load_recordings(rs);
  };
  set(spec);
  if (auto* mixture = std::get_if<ScenarioMixture>(&spec.kind)) {
    for (ScenarioSpec& part : mixture->parts) set(part);
  }
}

}  // namespace sinav

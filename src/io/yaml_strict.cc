#include "yaml_strict.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "sinav/base/files.h"

namespace sinav::io {

void NodeOrigins::add(const YAML::Node& node, const std::string& label) {
  if (!node.IsDefined()) return;
  nodes_.emplace_back(node, label);
  if (node.IsMap()) {
    for (const auto& kv : node) {
      add(kv.first, label);
      add(kv.second, label);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) add(item, label);
  }
}

const std::string* NodeOrigins::find(const YAML::Node& node) const {
  if (!node.IsDefined()) return nullptr;
  for (const auto& [n, label] : nodes_) {
    if (n.is(node)) return &label;
  }
  return nullptr;
}

std::string located(const std::string& file, const YAML::Node& at, const std::string& message,
                    const NodeOrigins* origins) {
  if (origins != nullptr) {
    if (const std::string* label = origins->find(at)) return *label + ": " + message;
  }
  std::ostringstream s;
  s << file;
  if (at.IsDefined() && at.Mark().line >= 0) s << ":" << at.Mark().line + 1;
  s << ": " << message;
  return s.str();
}

namespace {

// Node visits allowed when checking a document: aliases are visited again at every use, so an
// "alias bomb" (billion laughs) of a few lines exceeds this instead of running for hours.
constexpr int64_t kMaxNodeVisits = 2'000'000;

// yaml-cpp keeps both entries of a repeated map key and lookups find the first: a second
// `reward:` block would be dropped silently. Every map of the document is checked.
void check_duplicate_keys(const YAML::Node& node, const std::string& file, int64_t* budget) {
  if (--*budget < 0) {
    throw std::invalid_argument(file + ": the document is too large (more than " +
                                std::to_string(kMaxNodeVisits) +
                                " nodes, aliases counted at every use)");
  }
  if (node.IsMap()) {
    std::unordered_map<std::string, int> seen;  // key -> line (linear in the keys of a map)
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        // `{[0, 0]: 1}` or `? {a: 1}`: YAML allows any node as a key, sinav's files only names.
        throw std::invalid_argument(located(
            file, kv.first,
            std::string("a key must be a name, got ") + (kv.first.IsSequence() ? "a list" : "a map")));
      }
      const auto [it, fresh] = seen.emplace(kv.first.Scalar(), kv.first.Mark().line);
      if (!fresh) {
        throw std::invalid_argument(located(file, kv.first,
                                            "duplicate key '" + it->first + "' (first at line " +
                                                std::to_string(it->second + 1) + ")"));
      }
      check_duplicate_keys(kv.second, file, budget);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) check_duplicate_keys(item, file, budget);
  }
}

}  // namespace

std::vector<std::string> override_list(StrictMap& m, const char* key) {
  const YAML::Node n = m.node(key);
  std::vector<std::string> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) m.fail(n, key, "expected a list of key.path=value overrides");
  for (const YAML::Node& item : n) {
    if (!item.IsScalar() || item.Scalar().find('=') == std::string::npos) {
      m.fail(item, key, "expected an override key.path=value");
    }
    out.push_back(item.Scalar());
  }
  return out;
}

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream s;
    s << file << ":" << e.mark.line + 1 << ": malformed YAML: " << e.msg;
    throw std::invalid_argument(s.str());
  }
  int64_t budget = kMaxNodeVisits;
  check_duplicate_keys(root, file, &budget);
  return root;
}

std::string read_text_file(const std::string& path) {
  // The one whole-file reader (base/files.h); a config's errors are invalid_argument.
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) &&
      std::filesystem::file_size(path, ec) > kMaxTextFileBytes) {
    throw std::invalid_argument(path + ": larger than " +
                                std::to_string(kMaxTextFileBytes >> 20) +
                                " MiB; not a sinav config or scene file");
  }
  try {
    return read_file(path, kMaxTextFileBytes);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
}

StrictMap::StrictMap(const YAML::Node& node, std::string file, std::string path,
                     std::shared_ptr<const NodeOrigins> origins)
    // A missing key's node is invalid in yaml-cpp (any Type() query throws): hold a null instead.
    : node_(node.IsDefined() ? node : YAML::Node()),
      file_(std::move(file)),
      path_(std::move(path)),
      origins_(std::move(origins)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw std::invalid_argument(located(
        file_, node_,
        "'" + (path_.empty() ? std::string("<top>") : path_) + "' must be a map of key: value",
        origins_.get()));
  }
}

std::string StrictMap::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool StrictMap::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node StrictMap::node(const std::string& key) const {
  known_.insert(key);
  if (!node_.IsMap()) return YAML::Node();
  const YAML::Node n = node_[key];
  // A missing key: yaml-cpp returns an invalid node whose Type() throws its own InvalidNode;
  // callers get an undefined one, so that "is it a list?" is false and their error names the key.
  if (!n.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  return n;
}

std::string StrictMap::where(const YAML::Node& at, const std::string& key,
                             const std::string& what) const {
  return located(file_, at.IsDefined() ? at : node_, "key '" + key_path(key) + "': " + what,
                 origins_.get());
}

void StrictMap::fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  throw std::invalid_argument(where(at, key, what));
}

double StrictMap::number(const std::string& key, double fallback, double lo, double hi,
                         const char* allowed) {
  const YAML::Node n = node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  double v;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    fail(n, key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : "a non-scalar") + "'");
  }
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << v << " is out of range (allowed: " << allowed << ")";
    fail(n, key, s.str());
  }
  return v;
}

int StrictMap::integer(const std::string& key, int fallback, int lo, int hi) {
  const YAML::Node n = node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  long long v;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
    fail(n, key, "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : "a non-scalar") + "'");
  }
  if (v < lo || v > hi) {
    fail(n, key,
         std::to_string(v) + " is out of range (allowed: " + std::to_string(lo) + " to " +
             std::to_string(hi) + ")");
  }
  return static_cast<int>(v);
}

uint64_t StrictMap::seed(const std::string& key, uint64_t fallback) {
  const YAML::Node n = node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  uint64_t v = 0;
  if (!n.IsScalar() || n.Scalar().empty() ||
      n.Scalar().find_first_not_of("0123456789") != std::string::npos ||
      !YAML::convert<uint64_t>::decode(n, v)) {
    fail(n, key, "expected a seed 0 to 2^64 - 1, got '" +
                     (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
  }
  return v;
}

bool StrictMap::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  bool v;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    fail(n, key,
         "expected true or false, got '" + (n.IsScalar() ? n.Scalar() : "a non-scalar") + "'");
  }
  return v;
}

std::string StrictMap::text(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& choices) {
  const YAML::Node n = node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) fail(n, key, "expected a string");
  const std::string v = n.Scalar();
  if (!choices.empty()) {
    bool ok = false;
    std::string list;
    for (const std::string& c : choices) {
      ok = ok || c == v;
      list += (list.empty() ? "" : ", ") + c;
    }
    if (!ok) fail(n, key, "'" + v + "' is not allowed (allowed: " + list + ")");
  }
  return v;
}

Vec2 StrictMap::vec2(const std::string& key) {
  const YAML::Node n = node(key);
  if (!n.IsDefined() || n.IsNull()) fail(n, key, "is required (a list [x, y] in metres)");
  double x, y;
  if (!n.IsSequence() || n.size() != 2 || !YAML::convert<double>::decode(n[0], x) ||
      !YAML::convert<double>::decode(n[1], y)) {
    fail(n, key, "expected a list [x, y] of two numbers");
  }
  if (!std::isfinite(x) || !std::isfinite(y)) {
    fail(n, key, "[" + n[0].Scalar() + ", " + n[1].Scalar() + "]: coordinates must be finite numbers");
  }
  if (std::fabs(x) > kMaxCoordinate || std::fabs(y) > kMaxCoordinate) {
    fail(n, key, "coordinates must lie within ±" + std::to_string(int(kMaxCoordinate)) + " m");
  }
  return {x, y};
}

StrictMap StrictMap::child(const std::string& key) {
  return StrictMap(node(key), file_, key_path(key), origins_);
}

namespace {

// Keys that were renamed, with what replaces them, so an older config's error says what to write.
const char* renamed_key(const std::string& path) {
  if (path == "observation.ego_frame") {
    return "; it was replaced by observation.frame (ego_frame: true is frame: heading)";
  }
  return "";
}

}  // namespace

void StrictMap::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (known_.count(key) == 0) {
      std::string list;
      for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument(
          located(file_, kv.first,
                  "unknown key '" + key_path(key) + "' (allowed: " + list + ")" +
                      renamed_key(key_path(key)),
                  origins_.get()));
    }
  }
}

}  // namespace sinav::io

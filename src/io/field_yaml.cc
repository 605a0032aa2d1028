#include "field_yaml.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <sstream>

namespace sinav::io {
namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  return n.IsSequence() ? "a list" : "a map";
}

enum class IntParse { kOk, kNotInteger, kTooLarge };

// A plain integer, or a number with an integral value (2e6, 2048.0).
IntParse to_int64(const std::string& s, int64_t* out) {
  if (s.empty()) return IntParse::kNotInteger;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() && *end == '\0') {
    if (errno == ERANGE) return IntParse::kTooLarge;
    *out = v;
    return IntParse::kOk;
  }
  const double d = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(d) || d != std::floor(d)) {
    return IntParse::kNotInteger;
  }
  if (std::fabs(d) > 9.0e15) return IntParse::kTooLarge;
  *out = static_cast<int64_t>(d);
  return IntParse::kOk;
}

}  // namespace

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

// ---------------------------------------------------------------------------------------------

YamlFieldReader::YamlFieldReader(StrictMap& map) { maps_.push_back(&map); }

void YamlFieldReader::finish() const { maps_.back()->finish(); }

void YamlFieldReader::begin_section(const char* name) {
  owned_.push_back(std::make_unique<StrictMap>(current().child(name)));
  maps_.push_back(owned_.back().get());
}

void YamlFieldReader::end_section() {
  maps_.back()->finish();
  maps_.pop_back();
  owned_.pop_back();
}

void YamlFieldReader::real(const Field& f, double& v, const RealRange& r) {
  v = current().number(f.key, v, r.lo, r.hi, r.allowed);
}

void YamlFieldReader::integer(const Field& f, int64_t& v, const IntRange& r) {
  StrictMap& m = current();
  const YAML::Node n = m.node(f.key);
  if (!n.IsDefined() || n.IsNull()) return;
  int64_t value = 0;
  const IntParse p = n.IsScalar() ? to_int64(n.Scalar(), &value) : IntParse::kNotInteger;
  if (p == IntParse::kNotInteger) {
    m.fail(n, f.key, "expected an integer, got '" + describe(n) + "'");
  }
  if (p == IntParse::kTooLarge || !r.contains(value)) {
    m.fail(n, f.key, n.Scalar() + " is out of range (allowed: " + r.allowed() + ")");
  }
  v = value;
}

void YamlFieldReader::seed(const Field& f, uint64_t& v) {
  StrictMap& m = current();
  const YAML::Node n = m.node(f.key);
  if (!n.IsDefined() || n.IsNull()) return;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  if (digits) {
    errno = 0;
    const unsigned long long value = std::strtoull(s.c_str(), nullptr, 10);
    if (errno == ERANGE) m.fail(n, f.key, s + " is out of range (allowed: 0 to 2^64 - 1)");
    v = value;
    return;
  }
  int64_t value = 0;
  const IntParse p = n.IsScalar() ? to_int64(s, &value) : IntParse::kNotInteger;
  if (p == IntParse::kNotInteger) {
    m.fail(n, f.key, "expected an integer, got '" + describe(n) + "'");
  }
  if (p == IntParse::kTooLarge || value < 0) {
    m.fail(n, f.key, s + " is out of range (allowed: 0 to 2^64 - 1)");
  }
  v = static_cast<uint64_t>(value);
}

void YamlFieldReader::boolean(const Field& f, bool& v) { v = current().boolean(f.key, v); }

void YamlFieldReader::choice(const Field& f, int& v, const std::vector<std::string>& names) {
  const std::string fallback = v >= 0 && v < static_cast<int>(names.size()) ? names[v] : "";
  const std::string text = current().text(f.key, fallback, names);
  v = static_cast<int>(std::find(names.begin(), names.end(), text) - names.begin());
}

void YamlFieldReader::interval(const Field& f, double& lo, double& hi, const RealRange& r) {
  StrictMap& m = current();
  const YAML::Node n = m.node(f.key);
  if (!n.IsDefined() || n.IsNull()) return;
  double a = 0.0, b = 0.0;
  if (!n.IsSequence() || n.size() != 2 || !YAML::convert<double>::decode(n[0], a) ||
      !YAML::convert<double>::decode(n[1], b) || !std::isfinite(a) || !std::isfinite(b)) {
    m.fail(n, f.key, "expected a list [min, max] of two numbers, got '" + describe(n) + "'");
  }
  std::ostringstream value;
  value << "[" << a << ", " << b << "]";
  if (!r.contains(a) || !r.contains(b)) {
    m.fail(n, f.key,
           value.str() + " is out of range (allowed: min and max in " + r.allowed + ")");
  }
  if (a > b) {
    m.fail(n, f.key, value.str() + " has min > max (allowed: [min, max] with min <= max)");
  }
  lo = a;
  hi = b;
}

void YamlFieldReader::widths(const Field& f, std::vector<int>& v, const IntRange& count,
                             const IntRange& width) {
  StrictMap& m = current();
  const YAML::Node n = m.node(f.key);
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsSequence()) {
    m.fail(n, f.key,
           "expected a list of layer widths like [256, 256], got '" + describe(n) + "'");
  }
  if (!count.contains(static_cast<int64_t>(n.size()))) {
    m.fail(n, f.key,
           "has " + std::to_string(n.size()) + " layers (allowed: " + count.allowed() + ")");
  }
  std::vector<int> out;
  for (size_t i = 0; i < n.size(); ++i) {
    int64_t w = 0;
    const IntParse p = n[i].IsScalar() ? to_int64(n[i].Scalar(), &w) : IntParse::kNotInteger;
    if (p != IntParse::kOk || !width.contains(w)) {
      m.fail(n[i], f.key,
             "layer " + std::to_string(i) + " is '" + describe(n[i]) +
                 "' (allowed: integer widths " + width.allowed() + ")");
    }
    out.push_back(static_cast<int>(w));
  }
  v = std::move(out);
}

void YamlFieldReader::point(const Field& f, Vec2& v, const RealRange& r) {
  StrictMap& m = current();
  v = m.vec2(f.key);
  if (!r.contains(v.x) || !r.contains(v.y)) {
    m.fail(m.node(f.key), f.key, "coordinates must lie within " + std::string(r.allowed));
  }
}

// ---------------------------------------------------------------------------------------------

void FieldTextWriter::real(const Field& f, double& v, const RealRange&) {
  emit(f, shortest(v), f.unit);
}
void FieldTextWriter::integer(const Field& f, int64_t& v, const IntRange&) {
  emit(f, std::to_string(v), f.unit);
}
void FieldTextWriter::seed(const Field& f, uint64_t& v) { emit(f, std::to_string(v), f.unit); }
void FieldTextWriter::boolean(const Field& f, bool& v) { emit(f, v ? "true" : "false", f.unit); }
void FieldTextWriter::choice(const Field& f, int& v, const std::vector<std::string>& names) {
  emit(f, names[v], f.unit);
}
void FieldTextWriter::interval(const Field& f, double& lo, double& hi, const RealRange&) {
  const std::string unit = f.unit;
  emit(f, "[" + shortest(lo) + ", " + shortest(hi) + "]",
       (unit.empty() ? "" : unit + ", ") + "U[min, max]");
}
void FieldTextWriter::widths(const Field& f, std::vector<int>& v, const IntRange&,
                             const IntRange&) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  emit(f, s + "]", f.unit);
}

void FieldTextWriter::point(const Field& f, Vec2& v, const RealRange&) {
  emit(f, "[" + shortest(v.x) + ", " + shortest(v.y) + "]", f.unit);
}

void FieldValuesWriter::widths(const Field&, std::vector<int>& v, const IntRange&,
                               const IntRange&) {
  for (int w : v) add(std::to_string(w));
}

// ---------------------------------------------------------------------------------------------

void YamlFieldWriter::emit(const Field& f, const std::string& value, const std::string& comment) {
  out_ << std::string(2 * indent_, ' ') << f.key << ": " << value;
  if (!comment.empty()) out_ << "  # " << comment;
  out_ << "\n";
}

void YamlFieldWriter::begin_section(const char* name) {
  out_ << std::string(2 * indent_, ' ') << name << ":\n";
  ++indent_;
}
void YamlFieldWriter::end_section() { --indent_; }

// ---------------------------------------------------------------------------------------------

void FingerprintWriter::emit(const Field& f, const std::string& value, const std::string&) {
  std::string path;
  for (const std::string& p : path_) path += p + ".";
  path += f.key;
  if (std::find(skip_.begin(), skip_.end(), path) != skip_.end()) return;
  out_ << path << " = " << value << "\n";
}

}  // namespace sinav::io

#include "sinav/base/fields.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace sinav {

namespace {

// Large powers of two as "2^30" (the caps of step counts), everything else in decimal.
std::string integer_text(int64_t v) {
  if (v >= (int64_t{1} << 20) && (v & (v - 1)) == 0) {
    int k = 0;
    while ((int64_t{1} << k) != v) ++k;
    return "2^" + std::to_string(k);
  }
  return std::to_string(v);
}

}  // namespace

std::string IntRange::allowed() const {
  if (hi == std::numeric_limits<int64_t>::max()) return ">= " + integer_text(lo);
  return integer_text(lo) + " to " + integer_text(hi);
}

bool TopLevelKeys::contains(const std::string& key) const {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}
void TopLevelKeys::begin_section(const char* name) {
  if (depth_++ == 0) keys.push_back(name);
}
void TopLevelKeys::add(const Field& f) {
  if (depth_ == 0) keys.push_back(f.key);
}

RangeCheck::RangeCheck(std::string prefix) {
  if (!prefix.empty()) sections_.push_back(std::move(prefix));
}

void RangeCheck::begin_section(const char* name) { sections_.push_back(name); }
void RangeCheck::end_section() { sections_.pop_back(); }

std::string RangeCheck::path(const char* key) const {
  std::string p;
  for (const std::string& s : sections_) p += s + ".";
  return p + key;
}

void RangeCheck::real(const Field& f, double& v, const RealRange& r) {
  if (r.contains(v)) return;
  std::ostringstream s;
  s << path(f.key) << " = " << v << " is out of range (allowed: " << r.allowed << ")";
  throw std::invalid_argument(s.str());
}

void RangeCheck::integer(const Field& f, int64_t& v, const IntRange& r) {
  if (r.contains(v)) return;
  throw std::invalid_argument(path(f.key) + " = " + std::to_string(v) +
                              " is out of range (allowed: " + r.allowed() + ")");
}

void RangeCheck::choice(const Field& f, int& v, const std::vector<std::string>& names) {
  if (v >= 0 && v < static_cast<int>(names.size())) return;
  throw std::invalid_argument(path(f.key) + " is not a known value (allowed: " + join_names(names) +
                              ")");
}

void RangeCheck::interval(const Field& f, double& lo, double& hi, const RealRange& r) {
  std::ostringstream value;
  value << "[" << lo << ", " << hi << "]";
  if (!r.contains(lo) || !r.contains(hi)) {
    throw std::invalid_argument(path(f.key) + " = " + value.str() +
                                " is out of range (allowed: each in " + r.allowed + ")");
  }
  if (lo > hi) {
    throw std::invalid_argument(path(f.key) + " = " + value.str() +
                                " is not an interval (allowed: [min, max], min <= max)");
  }
}

void RangeCheck::point(const Field& f, Vec2& v, const RealRange& r) {
  if (r.contains(v.x) && r.contains(v.y)) return;
  std::ostringstream s;
  s << path(f.key) << " = [" << v.x << ", " << v.y << "] is out of range (allowed: each in "
    << r.allowed << ")";
  throw std::invalid_argument(s.str());
}

void RangeCheck::widths(const Field& f, std::vector<int>& v, const IntRange& count,
                        const IntRange& width) {
  if (!count.contains(static_cast<int64_t>(v.size()))) {
    throw std::invalid_argument(path(f.key) + " has " + std::to_string(v.size()) +
                                " layers (allowed: " + count.allowed() + ")");
  }
  for (int w : v) {
    if (!width.contains(w)) {
      throw std::invalid_argument(path(f.key) + " has a layer of width " + std::to_string(w) +
                                  " (allowed: widths " + width.allowed() + ")");
    }
  }
}

}  // namespace sinav

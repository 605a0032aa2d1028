// Config fields declared once. Every config struct has a `for_each_field(struct&, visitor)` that
// names each field with its key, unit, allowed range and meaning (in the spirit of Box2D's
// documented def structs); the YAML reader and writer, validate(), `sinav config show`, the
// checkpoint fingerprint and the generated tables of docs/configs.md are visitors of these
// lists, so a key is added in one place. A visitor receives references: the readers write into
// them, the others only read.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sinav/base/math.h"
#include "sinav/base/name_table.h"

namespace sinav {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPositive = std::numeric_limits<double>::min();  // smallest normal: "> 0"

struct RealRange {
  double lo, hi;
  const char* allowed;  // how the docs and errors write it, e.g. "(0, 10] m"
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};

struct IntRange {
  int64_t lo, hi;
  bool contains(int64_t v) const { return v >= lo && v <= hi; }
  std::string allowed() const;  // "1 to 4096" or ">= 0"
};

// What every field says about itself.
struct Field {
  const char* key;   // within its section: "R_g"
  const char* unit;  // "m", "s", "m/s", "" for none
  const char* doc;   // one line for docs/configs.md
};

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  // Fields between begin_section(name) and end_section() belong to `name` (sections nest).
  virtual void begin_section(const char* name) = 0;
  virtual void end_section() = 0;

  virtual void real(const Field& f, double& v, const RealRange& r) = 0;
  virtual void integer(const Field& f, int64_t& v, const IntRange& r) = 0;
  virtual void seed(const Field& f, uint64_t& v) = 0;  // any 64-bit value
  virtual void boolean(const Field& f, bool& v) = 0;
  // One of `names`; v is its index.
  virtual void choice(const Field& f, int& v, const std::vector<std::string>& names) = 0;
  // [min, max], both in r, min <= max.
  virtual void interval(const Field& f, double& lo, double& hi, const RealRange& r) = 0;
  // A list of `count` positive layer widths.
  virtual void widths(const Field& f, std::vector<int>& v, const IntRange& count,
                      const IntRange& width) = 0;
  // A position, both coordinates in r. Readers require it (no place is a default).
  virtual void point(const Field& f, Vec2& v, const RealRange& r) = 0;
};

// Adapters for fields stored as int or as an enum (the visitor sees int64 / an index).
inline void int_field(FieldVisitor& v, const Field& f, int& value, const IntRange& r) {
  int64_t wide = value;
  v.integer(f, wide, r);
  value = static_cast<int>(wide);
}

template <typename Enum>
void enum_field(FieldVisitor& v, const Field& f, Enum& value, const NameTable<Enum>& names) {
  int index = static_cast<int>(value);
  v.choice(f, index, names.names());
  value = static_cast<Enum>(index);
}

// Throws std::invalid_argument "path = value is out of range (allowed: ...)" for the first field
// of `visit` outside its range (the key path as the YAML file writes it, `prefix` first).
template <typename Struct>
void check_fields(const Struct& s, const std::string& prefix);

// The checking visitor behind check_fields (exposed so a struct's for_each_field can be run on it
// directly).
class RangeCheck : public FieldVisitor {
 public:
  explicit RangeCheck(std::string prefix);
  void begin_section(const char* name) override;
  void end_section() override;
  void real(const Field& f, double& v, const RealRange& r) override;
  void integer(const Field& f, int64_t& v, const IntRange& r) override;
  void seed(const Field&, uint64_t&) override {}
  void boolean(const Field&, bool&) override {}
  void choice(const Field& f, int& v, const std::vector<std::string>& names) override;
  void interval(const Field& f, double& lo, double& hi, const RealRange& r) override;
  void widths(const Field& f, std::vector<int>& v, const IntRange& count,
              const IntRange& width) override;
  void point(const Field& f, Vec2& v, const RealRange& r) override;

 private:
  std::string path(const char* key) const;
  std::vector<std::string> sections_;
};

// Collects the keys and sub-section names a visit reaches at its top level, in visiting order.
class TopLevelKeys : public FieldVisitor {
 public:
  std::vector<std::string> keys;
  bool contains(const std::string& key) const;
  void begin_section(const char* name) override;
  void end_section() override { --depth_; }
  void real(const Field& f, double&, const RealRange&) override { add(f); }
  void integer(const Field& f, int64_t&, const IntRange&) override { add(f); }
  void seed(const Field& f, uint64_t&) override { add(f); }
  void boolean(const Field& f, bool&) override { add(f); }
  void choice(const Field& f, int&, const std::vector<std::string>&) override { add(f); }
  void interval(const Field& f, double&, double&, const RealRange&) override { add(f); }
  void widths(const Field& f, std::vector<int>&, const IntRange&, const IntRange&) override {
    add(f);
  }
  void point(const Field& f, Vec2&, const RealRange&) override { add(f); }

 private:
  void add(const Field& f);
  int depth_ = 0;
};

template <typename Struct>
void check_fields(const Struct& s, const std::string& prefix) {
  Struct copy = s;  // visitors take references; the check only reads
  RangeCheck check(prefix);
  for_each_field(copy, check);
}

}  // namespace sinav

// The YAML side of the field tables (sinav/base/fields.h): a visitor that reads every field it is
// shown from a StrictMap tree (strict: wrong types and out-of-range values are errors naming
// file:line and the key path), one that writes them as `key: value  # unit`, and one that writes
// the checkpoint fingerprint. Private to src/io.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "sinav/base/fields.h"
#include "yaml_strict.h"

namespace sinav::io {

class YamlFieldReader : public FieldVisitor {
 public:
  // Reads the fields into the visited struct; absent or null keys keep the struct's value.
  explicit YamlFieldReader(StrictMap& map);
  // Checks the innermost open map for unknown keys (each end_section() does it for its own).
  void finish() const;
  StrictMap& current() { return *maps_.back(); }

  void begin_section(const char* name) override;
  void end_section() override;
  void real(const Field& f, double& v, const RealRange& r) override;
  void integer(const Field& f, int64_t& v, const IntRange& r) override;
  void seed(const Field& f, uint64_t& v) override;
  void boolean(const Field& f, bool& v) override;
  void choice(const Field& f, int& v, const std::vector<std::string>& names) override;
  void interval(const Field& f, double& lo, double& hi, const RealRange& r) override;
  void widths(const Field& f, std::vector<int>& v, const IntRange& count,
              const IntRange& width) override;
  void point(const Field& f, Vec2& v, const RealRange& r) override;

 private:
  std::vector<StrictMap*> maps_;
  std::vector<std::unique_ptr<StrictMap>> owned_;
};

// Writes every field as text (doubles at full precision, shortest form); the two writers below
// differ only in how a line looks (`emit`) and how sections nest.
class FieldTextWriter : public FieldVisitor {
 public:
  void real(const Field& f, double& v, const RealRange&) override;
  void integer(const Field& f, int64_t& v, const IntRange&) override;
  void seed(const Field& f, uint64_t& v) override;
  void boolean(const Field& f, bool& v) override;
  void choice(const Field& f, int& v, const std::vector<std::string>& names) override;
  void interval(const Field& f, double& lo, double& hi, const RealRange&) override;
  void widths(const Field& f, std::vector<int>& v, const IntRange&, const IntRange&) override;
  void point(const Field& f, Vec2& v, const RealRange&) override;

 protected:
  // `comment`: the unit, or for an interval "unit, U[min, max]".
  virtual void emit(const Field& f, const std::string& value, const std::string& comment) = 0;
};

// `key: value  # unit` lines, sections as nested maps, indented by two spaces per level.
class YamlFieldWriter : public FieldTextWriter {
 public:
  YamlFieldWriter(std::ostream& out, int indent) : out_(out), indent_(indent) {}
  void begin_section(const char* name) override;
  void end_section() override;

 private:
  void emit(const Field& f, const std::string& value, const std::string& comment) override;
  std::ostream& out_;
  int indent_;
};

// `path = value` lines with every value at full precision: two configs train the same run if and
// only if their fingerprints agree (`skip`: keys left out, e.g. train.total_steps).
class FingerprintWriter : public FieldTextWriter {
 public:
  FingerprintWriter(std::ostream& out, std::vector<std::string> skip)
      : out_(out), skip_(std::move(skip)) {}
  void begin_section(const char* name) override { path_.push_back(name); }
  void end_section() override { path_.pop_back(); }

 private:
  void emit(const Field& f, const std::string& value, const std::string& comment) override;
  std::ostream& out_;
  std::vector<std::string> skip_;
  std::vector<std::string> path_;
};

// The shortest text that reads back as the same double.
std::string shortest(double v);

// Every value on one line, separated by spaces, at full precision (a point as "x y", a choice as
// its index): a record's fields in the checkpoint fingerprint (a scene file's agents).
class FieldValuesWriter : public FieldVisitor {
 public:
  std::string line;
  void begin_section(const char*) override {}
  void end_section() override {}
  void real(const Field&, double& v, const RealRange&) override { add(shortest(v)); }
  void integer(const Field&, int64_t& v, const IntRange&) override { add(std::to_string(v)); }
  void seed(const Field&, uint64_t& v) override { add(std::to_string(v)); }
  void boolean(const Field&, bool& v) override { add(v ? "1" : "0"); }
  void choice(const Field&, int& v, const std::vector<std::string>&) override {
    add(std::to_string(v));
  }
  void interval(const Field&, double& lo, double& hi, const RealRange&) override {
    add(shortest(lo) + " " + shortest(hi));
  }
  void widths(const Field&, std::vector<int>& v, const IntRange&, const IntRange&) override;
  void point(const Field&, Vec2& v, const RealRange&) override {
    add(shortest(v.x) + " " + shortest(v.y));
  }

 private:
  void add(const std::string& value) { line += (line.empty() ? "" : " ") + value; }
};

}  // namespace sinav::io

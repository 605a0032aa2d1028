// A field table (fields.h) written to and read from a binary stream (binary.h), field by field in
// the table's order: the checkpoint's copy of a config struct needs no list of its own, and a new
// key is saved with it. Reading refuses a choice index outside its names (corrupt data).
#pragma once

#include "sinav/base/binary.h"
#include "sinav/base/fields.h"

namespace sinav {

class BinaryFieldWriter : public FieldVisitor {
 public:
  explicit BinaryFieldWriter(BinaryWriter& out) : out_(out) {}
  void begin_section(const char*) override {}
  void end_section() override {}
  void real(const Field&, double& v, const RealRange&) override { out_.put(v); }
  void integer(const Field&, int64_t& v, const IntRange&) override { out_.put(v); }
  void seed(const Field&, uint64_t& v) override { out_.put(v); }
  void boolean(const Field&, bool& v) override { out_.put<uint8_t>(v ? 1 : 0); }
  void choice(const Field&, int& v, const std::vector<std::string>&) override {
    out_.put<int32_t>(v);
  }
  void interval(const Field&, double& lo, double& hi, const RealRange&) override {
    out_.put(lo);
    out_.put(hi);
  }
  void widths(const Field&, std::vector<int>& v, const IntRange&, const IntRange&) override {
    out_.put_vector(v);
  }
  void point(const Field&, Vec2& v, const RealRange&) override {
    out_.put(v.x);
    out_.put(v.y);
  }

 private:
  BinaryWriter& out_;
};

// Throws std::runtime_error naming the field for an index outside its choice's names.
class BinaryFieldReader : public FieldVisitor {
 public:
  explicit BinaryFieldReader(BinaryReader& in) : in_(in) {}
  void begin_section(const char*) override {}
  void end_section() override {}
  void real(const Field&, double& v, const RealRange&) override { v = in_.get<double>(); }
  void integer(const Field&, int64_t& v, const IntRange&) override { v = in_.get<int64_t>(); }
  void seed(const Field&, uint64_t& v) override { v = in_.get<uint64_t>(); }
  void boolean(const Field&, bool& v) override { v = in_.get<uint8_t>() != 0; }
  void choice(const Field& f, int& v, const std::vector<std::string>& names) override;
  void interval(const Field&, double& lo, double& hi, const RealRange&) override {
    lo = in_.get<double>();
    hi = in_.get<double>();
  }
  void widths(const Field&, std::vector<int>& v, const IntRange&, const IntRange&) override {
    in_.get_vector(&v);
  }
  void point(const Field&, Vec2& v, const RealRange&) override {
    v.x = in_.get<double>();
    v.y = in_.get<double>();
  }

 private:
  BinaryReader& in_;
};

// A struct written and read by its field table (`for_each_field(T&, FieldVisitor&)`), every field
// in the table's order.
template <typename T>
void write_fields(T value, BinaryWriter& out) {
  BinaryFieldWriter w(out);
  for_each_field(value, w);
}
template <typename T>
T read_fields(BinaryReader& in) {
  T value;
  BinaryFieldReader r(in);
  for_each_field(value, r);
  return value;
}

}  // namespace sinav

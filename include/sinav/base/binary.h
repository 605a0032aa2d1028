// A minimal little-endian binary writer/reader for saving and restoring state (checkpoints of the
// vector env). Reading past the end or a bad tag throws std::runtime_error.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace sinav {

class BinaryWriter {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    data_.append(p, sizeof(T));
  }
  template <typename T>
  void put_vector(const std::vector<T>& v) {
    put<uint64_t>(v.size());
    if (!v.empty()) data_.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
  }
  void put_string(const std::string& s) {
    put<uint64_t>(s.size());
    data_.append(s);
  }
  const std::string& data() const { return data_; }

 private:
  std::string data_;
};

class BinaryReader {
 public:
  explicit BinaryReader(const std::string& data) : data_(data) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <typename T>
  void get_vector(std::vector<T>* v, uint64_t max_size = 1ull << 32) {
    const uint64_t n = get<uint64_t>();
    if (n > max_size) throw std::runtime_error("state data is corrupt (vector too large)");
    need(n * sizeof(T));
    v->resize(n);
    if (n > 0) std::memcpy(v->data(), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  std::string get_string() {
    const uint64_t n = get<uint64_t>();
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void expect_tag(uint32_t tag, const char* what) {
    if (get<uint32_t>() != tag) throw std::runtime_error(std::string("state data is corrupt (") + what + ")");
  }
  bool at_end() const { return pos_ == data_.size(); }

 private:
  void need(uint64_t n) const {
    if (n > data_.size() - pos_) throw std::runtime_error("state data is truncated");
  }
  const std::string& data_;
  size_t pos_ = 0;
};

}  // namespace sinav

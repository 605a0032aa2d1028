#include "sinav/io/model_seal.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sinav {
namespace {

constexpr size_t kEndRecord = 22;  // the end-of-central-directory record without its comment
constexpr uint32_t kEndSignature = 0x06054b50;
constexpr char kSealPrefix[] = "sinav-seal-1 fnv1a64 ";
constexpr size_t kPrefix = sizeof(kSealPrefix) - 1;
constexpr size_t kSeal = kPrefix + 16;  // prefix and 16 hex digits

uint32_t u32_at(const std::string& b, size_t at) {
  uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

uint16_t u16_at(const std::string& b, size_t at) {
  return static_cast<uint16_t>(static_cast<unsigned char>(b[at]) |
                               (static_cast<unsigned char>(b[at + 1]) << 8));
}

// Is there an end record at `at` whose comment runs exactly to the end of the file?
bool end_record_at(const std::string& b, size_t at, size_t comment) {
  return at + kEndRecord + comment == b.size() && u32_at(b, at) == kEndSignature &&
         u16_at(b, at + kEndRecord - 2) == comment;
}

// FNV-1a over everything but the seal's hex digits (the record's comment length included).
std::string seal_hex(const std::string& b) {
  uint64_t h = 0xcbf29ce484222325ull;
  const size_t n = b.size() - (kSeal - kPrefix);
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(b[i]);
    h *= 0x100000001b3ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace

std::string seal_model_file(std::string zip) {
  if (zip.size() < kEndRecord || !end_record_at(zip, zip.size() - kEndRecord, 0)) {
    throw std::invalid_argument("not a zip archive ending in an end record without a comment");
  }
  zip[zip.size() - 2] = static_cast<char>(kSeal & 0xff);
  zip[zip.size() - 1] = static_cast<char>(kSeal >> 8);
  zip += kSealPrefix;
  zip += std::string(16, '0');
  const std::string hex = seal_hex(zip);
  zip.replace(zip.size() - 16, 16, hex);
  return zip;
}

ModelSeal check_model_seal(const std::string& bytes, const std::string& name) {
  if (bytes.size() >= kEndRecord + kSeal && end_record_at(bytes, bytes.size() - kEndRecord - kSeal, kSeal) &&
      bytes.compare(bytes.size() - kSeal, kPrefix, kSealPrefix) == 0) {
    if (bytes.compare(bytes.size() - 16, 16, seal_hex(bytes)) != 0) {
      throw std::runtime_error("policy model " + name +
                               " is damaged: its bytes do not match its seal (the file changed "
                               "after sinav wrote it)");
    }
    return ModelSeal::kSealed;
  }
  if (bytes.size() >= kEndRecord && end_record_at(bytes, bytes.size() - kEndRecord, 0)) {
    return ModelSeal::kUnsealed;
  }
  throw std::runtime_error("policy model " + name +
                           " is damaged or not a model file: no zip end record with a sinav seal "
                           "at its end");
}

}  // namespace sinav

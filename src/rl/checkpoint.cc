#include "rl/checkpoint.h"

#include <stdexcept>

#include "sinav/base/binary.h"

namespace sinav::rl {
namespace {

constexpr char kMagic[8] = {'S', 'I', 'N', 'A', 'V', 'C', 'K', 'P'};
// 1 was a libtorch archive ("sinav-checkpoint-1"); 2 stored the config fingerprint of the
// hand-written writer that the field tables (include/sinav/base/fields.h) replaced.
constexpr uint32_t kVersion = 3;

}  // namespace

uint64_t checkpoint_checksum(const char* data, size_t n) {
  uint64_t h = 0xCBF29CE484222325ull;  // 64-bit FNV-1a
  for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 0x100000001B3ull;
  return h;
}

std::string encode_checkpoint(const TrainerCheckpoint& c) {
  BinaryWriter w;
  for (char ch : kMagic) w.put(ch);
  w.put(kVersion);
  w.put_string(c.config);
  w.put(c.steps);
  w.put(c.updates);
  w.put(c.episodes);
  w.put(c.rng_state);
  w.put<uint64_t>(c.window.size());
  for (const EpisodeWindow::Episode& e : c.window) {
    w.put<int32_t>(static_cast<int32_t>(e.end));
    w.put<float>(e.ep_return);
    w.put<int32_t>(e.length);
  }
  w.put_vector(c.learner.params);
  w.put_vector(c.learner.adam.exp_avg);
  w.put_vector(c.learner.adam.exp_avg_sq);
  w.put(c.learner.adam.step);
  w.put_string(c.env_state);
  std::string bytes = w.data();
  const uint64_t sum = checkpoint_checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return bytes;
}

TrainerCheckpoint decode_checkpoint(const std::string& bytes, const std::string& source) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("cannot load checkpoint " + source + ": " + what);
  };
  if (bytes.size() < sizeof kMagic || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == 'K') {
      fail("it is a checkpoint of an older sinav (format sinav-checkpoint-1); start a new run or "
           "resume it with the sinav that wrote it");
    }
    fail("not a sinav checkpoint");
  }
  if (bytes.size() < sizeof kMagic + sizeof(uint32_t) + sizeof(uint64_t)) fail("truncated");
  uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  const std::string body = bytes.substr(0, bytes.size() - sizeof stored);
  BinaryReader r(body);
  for (size_t i = 0; i < sizeof kMagic; ++i) (void)r.get<char>();
  const uint32_t version = r.get<uint32_t>();
  if (version < kVersion) {
    fail("format version " + std::to_string(version) + " of an older sinav (its config record "
         "differs from this one's); start a new run or resume it with the sinav that wrote it");
  }
  if (version != kVersion) {
    fail("format version " + std::to_string(version) + ", this sinav reads " +
         std::to_string(kVersion));
  }
  if (checkpoint_checksum(body.data(), body.size()) != stored) fail("checksum mismatch: the file is damaged");
  TrainerCheckpoint c;
  try {
    c.config = r.get_string();
    c.steps = r.get<int64_t>();
    c.updates = r.get<int64_t>();
    c.episodes = r.get<int64_t>();
    c.rng_state = r.get<uint64_t>();
    const uint64_t n = r.get<uint64_t>();
    if (n > (1u << 20)) fail("episode window too large");
    for (uint64_t i = 0; i < n; ++i) {
      EpisodeWindow::Episode e;
      const int32_t end = r.get<int32_t>();
      if (end < 0 || end > static_cast<int32_t>(EpisodeEnd::kTimeout)) fail("bad episode end");
      e.end = static_cast<EpisodeEnd>(end);
      e.ep_return = r.get<float>();
      e.length = r.get<int32_t>();
      c.window.push_back(e);
    }
    r.get_vector(&c.learner.params);
    r.get_vector(&c.learner.adam.exp_avg);
    r.get_vector(&c.learner.adam.exp_avg_sq);
    c.learner.adam.step = r.get<int64_t>();
    c.env_state = r.get_string();
  } catch (const std::runtime_error& e) {
    fail(e.what());
  }
  if (!r.at_end()) fail("trailing data");
  const size_t n = c.learner.params.size();
  if (c.learner.adam.exp_avg.size() != n || c.learner.adam.exp_avg_sq.size() != n) {
    fail("Adam state and parameters differ in size");
  }
  return c;
}

}  // namespace sinav::rl

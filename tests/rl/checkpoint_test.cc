// Checkpoints (src/rl/checkpoint.cc): a missing, truncated, damaged or older-format file is a
// clear error; identical runs write identical bytes; a resume falls back to the newest intact one.
#include "rl/checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rl/rl_fixtures.h"
#include "sinav/rl/trainer.h"

namespace sinav::rl {
namespace {
namespace fs = std::filesystem;
using test::fresh_dir;
using test::read_bytes;
using test::tiny_config;

TEST(Trainer, MissingOrCorruptCheckpointIsAClearError) {
  Trainer t(tiny_config());
  const std::string missing = fresh_dir("missing") + ".pt";
  try {
    t.load_checkpoint(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string corrupt = fresh_dir("corrupt") + ".pt";
  std::ofstream(corrupt) << "garbage";
  try {
    t.load_checkpoint(corrupt);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load checkpoint " + corrupt), std::string::npos)
        << e.what();
  }
  // A truncated real checkpoint.
  const std::string good = fresh_dir("good") + ".pt";
  t.save_checkpoint(good);
  const auto size = fs::file_size(good);
  fs::resize_file(good, size / 2);
  EXPECT_THROW(t.load_checkpoint(good), std::runtime_error);
}

TEST(Checkpoint, IdenticalRunsWriteIdenticalBytes) {
  std::ostringstream quiet;
  std::string bytes[2];
  for (int r = 0; r < 2; ++r) {
    TrainOptions o;
    o.out_dir = fresh_dir("identical" + std::to_string(r));
    o.log = &quiet;
    run_training(tiny_config(), o);
    bytes[r] = read_bytes(latest_checkpoint(o.out_dir + "/checkpoints"));
  }
  EXPECT_GT(bytes[0].size(), 1000u);
  EXPECT_EQ(bytes[0], bytes[1]);
}

TEST(Checkpoint, DamageIsDetectedAndResumeFallsBackToTheNewestIntactOne) {
  const ExperimentConfig c = tiny_config();  // checkpoints at 1024 and 2048 steps
  std::ostringstream log;
  TrainOptions o;
  o.out_dir = fresh_dir("damaged");
  o.log = &log;
  run_training(c, o);
  const std::vector<std::string> ckpts = checkpoints_newest_first(o.out_dir + "/checkpoints");
  ASSERT_EQ(ckpts.size(), 2u);
  // Flip 64 bytes in the middle of the newest one (its parameters).
  std::string bytes = read_bytes(ckpts[0]);
  for (size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i) bytes[i] ^= 0x5A;
  std::ofstream(ckpts[0], std::ios::binary) << bytes;
  Trainer t(c);
  try {
    t.load_checkpoint(ckpts[0]);
    FAIL() << "a damaged checkpoint loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  // --resume says so and continues from the older one: the same end state as an undamaged run.
  TrainOptions resumed = o;
  resumed.resume = true;
  const TrainOutcome b = run_training(c, resumed);
  EXPECT_NE(log.str().find("trying an older checkpoint"), std::string::npos);
  EXPECT_EQ(b.updates, 4);  // updates 3 and 4 again, from the checkpoint of update 2
  TrainOptions full;
  full.out_dir = fresh_dir("undamaged");
  full.log = &log;
  run_training(c, full);
  Trainer ta(c), tb(c);
  ta.load_checkpoint(latest_checkpoint(full.out_dir + "/checkpoints"));
  tb.load_checkpoint(latest_checkpoint(o.out_dir + "/checkpoints"));
  EXPECT_EQ(ta.flat_parameters(), tb.flat_parameters());
}

TEST(Checkpoint, OlderFormatIsRefusedWithAClearMessage) {
  const std::string path = fresh_dir("format1") + ".pt";
  std::ofstream(path, std::ios::binary) << std::string("PK\x03\x04 an old torch archive", 24);
  Trainer t(tiny_config());
  try {
    t.load_checkpoint(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("older sinav"), std::string::npos) << e.what();
  }
  // Format 2 (the config record before the field tables): a checkpoint of today with its
  // version field (after the 8-byte magic) set to 2.
  TrainOptions o;
  o.out_dir = fresh_dir("format2");
  std::ostringstream quiet;
  o.log = &quiet;
  run_training(tiny_config(), o);
  std::string bytes = read_bytes(latest_checkpoint(o.out_dir + "/checkpoints"));
  const uint32_t two = 2;
  bytes.replace(8, sizeof two, reinterpret_cast<const char*>(&two), sizeof two);
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    t.load_checkpoint(path);
    FAIL() << "a format-2 checkpoint loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("format version 2 of an older sinav"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sinav::rl

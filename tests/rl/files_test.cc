// Crash-safe run files (src/rl/files.cc): atomic replacement leaves no temporary behind and
// replaces the whole file; a run directory has one writer, and a second one is told its PID.
#include "rl/files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "rl/rl_fixtures.h"

namespace sinav::rl {
namespace {

namespace fs = std::filesystem;

TEST(Files, AtomicWriteReplacesTheWholeFile) {
  const std::string dir = test::fresh_dir("files_atomic");
  fs::create_directories(dir);
  const std::string path = dir + "/summary.json";
  write_file_atomic(path, std::string(10000, 'a'));
  write_file_atomic(path, "short");
  EXPECT_EQ(read_file(path), "short");
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 1u) << "a temporary file was left behind";
  try {
    write_file_atomic(dir + "/no_such_dir/x", "y");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/no_such_dir/x"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_file(dir + "/missing"), std::runtime_error);
}

TEST(Files, ASecondWriterOfARunDirectoryIsRefusedNamingTheFirst) {
  const std::string dir = test::fresh_dir("files_lock");
  {
    RunDirLock first(dir);
    try {
      RunDirLock second(dir);  // another open file description: flock conflicts in one process too
      FAIL() << "a second lock was granted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("PID " + std::to_string(::getpid())), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(RunDirLock again(dir));  // released with its owner
}

}  // namespace
}  // namespace sinav::rl

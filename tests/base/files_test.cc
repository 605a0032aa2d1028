// Crash-safe run files (src/rl/files.cc): atomic replacement leaves no temporary behind and
// replaces the whole file; a run directory has one writer, and a second one is told its PID.
#include "sinav/base/files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include <fstream>

namespace sinav {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("sinav_base_" + name);
  fs::remove_all(p);
  return p.string();
}

size_t regular_files(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

TEST(Files, AtomicWriteReplacesTheWholeFile) {
  const std::string dir = fresh_dir("files_atomic");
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

TEST(Files, AnUncommittedFileLeavesTheOldOneAndNoTemporary) {
  const std::string dir = fresh_dir("files_uncommitted");
  fs::create_directories(dir);
  const std::string path = dir + "/report.csv";
  write_file_atomic(path, "old");
  {
    AtomicFile f(path);
    std::ofstream(f.temp_path()) << "half of a new";
    // A writer that fails here (a full disk, an exception) never calls commit().
  }
  EXPECT_EQ(read_file(path), "old");
  EXPECT_EQ(regular_files(dir), 1u);
  {
    AtomicFile f(path);
    std::ofstream(f.temp_path()) << "new";
    f.commit();
  }
  EXPECT_EQ(read_file(path), "new");
  EXPECT_EQ(regular_files(dir), 1u);
  AtomicFile never_written(dir + "/x");
  EXPECT_THROW(never_written.commit(), std::runtime_error);
}

TEST(Files, ReadFileRefusesDirectoriesAndFilesOverTheLimit) {
  const std::string dir = fresh_dir("files_read");
  fs::create_directories(dir);
  write_file_atomic(dir + "/f", std::string(1000, 'x'));
  EXPECT_EQ(read_file(dir + "/f", 1000).size(), 1000u);
  EXPECT_THROW(read_file(dir + "/f", 999), std::runtime_error);
  try {
    read_file(dir);
    FAIL() << "a directory was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(Files, ASecondWriterOfARunDirectoryIsRefusedNamingTheFirst) {
  const std::string dir = fresh_dir("files_lock");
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

// An output file has one writer too (two `eval --out` into one directory lost A's 300 episodes);
// its lock beside it is removed when released, and one left by a killed writer is taken.
TEST(Files, ASecondWriterOfAnOutputFileIsRefusedAndNoLockIsLeft) {
  const std::string dir = fresh_dir("files_output_lock");
  fs::create_directories(dir);
  const std::string out = dir + "/t.csv";
  {
    OutputFileLock first(out);
    try {
      OutputFileLock second(out);
      FAIL() << "a second lock was granted";
    } catch (const OutputInUse& e) {
      EXPECT_EQ(std::string(e.what()), out + " is in use by another sinav process (PID " +
                                           std::to_string(::getpid()) +
                                           "); wait for it to finish or stop it first");
    }
  }
  EXPECT_FALSE(fs::exists(out + ".lock"));
  std::ofstream(out + ".lock") << "12345\n";  // a writer killed with -9 left it
  EXPECT_NO_THROW(OutputFileLock again(out));
  EXPECT_FALSE(fs::exists(out + ".lock"));
  EXPECT_THROW(OutputFileLock nowhere(dir + "/missing/t.csv"), std::runtime_error);
}

}  // namespace
}  // namespace sinav

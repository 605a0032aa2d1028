// Crash-safe files, for every output sinav writes: atomic replacement (temp file beside the
// target, fsync, rename, fsync of the directory), so a reader sees the old or the new file and
// never a torn one, and a failure (a full disk, a killed process) leaves the old file intact and no
// partial one. Also the one whole-file reader and the run-directory lock.
#pragma once

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace sinav {

// A file written under a temporary name beside `path` and renamed onto it by commit(). Write the
// content to temp_path() (any writer: a stream, cairo, a C FILE*), close it, then commit().
// Destroyed without commit(), it removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }
  // fsyncs the temporary file, renames it onto path() and fsyncs the directory. Throws
  // std::runtime_error naming the file (the temporary file is removed).
  void commit();

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

// Writes `bytes` to `path` atomically. Throws std::runtime_error naming the file.
void write_file_atomic(const std::string& path, const std::string& bytes);

// Reads a whole file. Throws std::runtime_error naming the file when it is missing, a directory,
// unreadable or larger than `max_bytes`.
std::string read_file(const std::string& path,
                      size_t max_bytes = std::numeric_limits<size_t>::max());

// Thrown when another process holds an output's lock (a run directory's or an output file's).
class OutputInUse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One writer per output (docs/reliability.md): a command holds the lock of the directory or file
// it writes for as long as it runs, and a second writer of the same output is refused with
// OutputInUse naming the holder's PID, before it does any work. The lock is flock on a file that
// holds the owner's PID; the kernel drops it when its process dies, so a killed run leaves no
// stale lock.

// A directory's: DIR/.lock (`train`, `reproduce`, a sweep cell, `eval --out`).
class RunDirLock {
 public:
  explicit RunDirLock(const std::string& dir);  // creates dir if needed
  ~RunDirLock();
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;

 private:
  int fd_ = -1;
};

// A file's: PATH.lock beside it, removed when released (`simulate --trajectories`, `render
// --out`, `calibrate --out`). The file's directory must exist.
class OutputFileLock {
 public:
  explicit OutputFileLock(const std::string& path);
  ~OutputFileLock();
  OutputFileLock(const OutputFileLock&) = delete;
  OutputFileLock& operator=(const OutputFileLock&) = delete;

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace sinav

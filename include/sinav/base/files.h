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

// Thrown when another process holds a run directory's lock.
class RunDirInUse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Exclusive use of a run directory while it lives: flock on DIR/.lock, which holds the owner's
// PID. A second writer (another `sinav train`, `reproduce` or sweep cell on the same directory)
// is refused with RunDirInUse naming that PID. The kernel drops the lock when its
// process dies, so a killed run leaves no stale lock.
class RunDirLock {
 public:
  explicit RunDirLock(const std::string& dir);  // creates dir if needed
  ~RunDirLock();
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace sinav

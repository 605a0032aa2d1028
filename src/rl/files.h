// Crash-safe files for training runs: atomic replacement (temp file, fsync, rename, fsync of the
// directory), so a reader sees the old or the new file and never a torn one. Torch-free.
#pragma once

#include <string>

namespace sinav::rl {

// Writes `bytes` to `path` atomically. Throws std::runtime_error naming the file.
void write_file_atomic(const std::string& path, const std::string& bytes);
// Reads a whole file. Throws std::runtime_error naming the file.
std::string read_file(const std::string& path);

// Exclusive use of a run directory while it lives: flock on DIR/.lock, which holds the owner's
// PID. A second writer (another `sinav train`, `reproduce` or sweep cell on the same directory)
// is refused with a std::runtime_error naming that PID. The kernel drops the lock when its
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

}  // namespace sinav::rl

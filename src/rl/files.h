// Crash-safe files for training runs: atomic replacement (temp file, fsync, rename, fsync of the
// directory), so a reader sees the old or the new file and never a torn one. Torch-free.
#pragma once

#include <string>

namespace sinav::rl {

// Writes `bytes` to `path` atomically. Throws std::runtime_error naming the file.
void write_file_atomic(const std::string& path, const std::string& bytes);
// Reads a whole file. Throws std::runtime_error naming the file.
std::string read_file(const std::string& path);

}  // namespace sinav::rl

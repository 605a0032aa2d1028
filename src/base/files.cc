#include "sinav/base/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sinav {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

// fsync of the directory holding `path`, so a rename onto it survives a crash.
void sync_directory_of(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_(path_ + ".tmp." + std::to_string(::getpid())) {}

AtomicFile::~AtomicFile() {
  if (!committed_) ::unlink(temp_.c_str());
}

void AtomicFile::commit() {
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("cannot reopen the finished", temp_);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    errno = err;
    fail("cannot flush", temp_);
  }
  ::close(fd);
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    errno = err;
    fail("cannot rename onto", path_);
  }
  committed_ = true;
  sync_directory_of(path_);
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  AtomicFile file(path);
  const int fd =
      ::open(file.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create", file.temp_path());
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      errno = err;
      fail("cannot write", path);
    }
    done += static_cast<size_t>(w);
  }
  if (::close(fd) != 0) fail("cannot write", path);
  file.commit();
}

std::string read_file(const std::string& path, size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error(path + ": is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  std::string bytes;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    bytes.append(buf, static_cast<size_t>(in.gcount()));
    if (bytes.size() > max_bytes) {
      throw std::runtime_error(path + ": larger than " + std::to_string(max_bytes) + " bytes");
    }
  }
  if (in.bad()) throw std::runtime_error("cannot read " + path);
  return bytes;
}

namespace {

// Opens `lock_path` and takes its flock, or throws OutputInUse naming `what` and the holder's PID.
int take_lock(const std::string& lock_path, const std::string& what) {
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot open the lock", lock_path);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {0};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "?";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    ::close(fd);
    if (err == EWOULDBLOCK) {
      throw OutputInUse(what + " is in use by another sinav process (PID " + pid +
                        "); wait for it to finish or stop it first");
    }
    errno = err;
    fail("cannot lock", lock_path);
  }
  return fd;
}

void write_pid(int fd) {
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the PID; only the message of a second writer is poorer.
  }
}

}  // namespace

RunDirLock::RunDirLock(const std::string& dir) {
  std::filesystem::create_directories(dir);
  fd_ = take_lock((std::filesystem::path(dir) / ".lock").string(), dir);
  write_pid(fd_);
}

RunDirLock::~RunDirLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

OutputFileLock::OutputFileLock(const std::string& path) : lock_path_(path + ".lock") {
  for (;;) {
    fd_ = take_lock(lock_path_, path);
    // The holder before us removes the lock file before it lets go of it: a lock taken on the
    // removed file is nobody's, so take the one now at the path.
    struct stat held, named;
    if (::fstat(fd_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
      break;
    }
    ::close(fd_);
  }
  write_pid(fd_);
}

OutputFileLock::~OutputFileLock() {
  ::unlink(lock_path_.c_str());  // while still held: see the constructor
  ::close(fd_);
}

}  // namespace sinav

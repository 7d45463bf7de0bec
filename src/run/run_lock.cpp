#include "run_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "atomic_file.hpp"

namespace unjam {
namespace {

// The pid written by the holder, or "unknown" (it may not have written it yet).
std::string holder_pid(int fd) {
  char buffer[32] = {};
  const ssize_t n = pread(fd, buffer, sizeof buffer - 1, 0);
  std::string pid = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) return "unknown";
  return pid;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, const char* what) {
  const std::filesystem::path file = dir / kFileName;
  fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0)
    throw IoError(fmt::format("cannot lock {} directory {}: {}: {}", what, dir.string(),
                              file.string(), std::strerror(errno)));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string pid = holder_pid(fd_);
    close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw IoError(fmt::format("{} directory {} is in use by process {} (lock {})", what,
                                dir.string(), pid, file.string()));
    throw IoError(fmt::format("cannot lock {}: {}", file.string(), std::strerror(err)));
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  // Best effort: the lock itself is what excludes; the pid only names the holder.
  [[maybe_unused]] const bool written =
      ftruncate(fd_, 0) == 0 && pwrite(fd_, pid.data(), pid.size(), 0) > 0;
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace unjam

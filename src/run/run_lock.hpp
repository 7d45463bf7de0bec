// An advisory lock (flock(2)) on a run or ensemble directory, held for as long as the object
// lives: two processes never run, resume or replace one directory at once. The lock file
// DIR/.unjam-lock holds the pid of its holder, so the refused process can name it.
//
// flock, not fcntl record locks: a record lock is dropped when the process closes *any*
// descriptor of the file, and is not held against threads of the same process. The descriptor
// is close-on-exec, so child processes (ensemble jobs) do not inherit the lock.
#pragma once

#include <filesystem>

namespace unjam {

class DirectoryLock {
 public:
  // Locks `dir` (which must exist) or throws IoError: "run directory DIR is in use by process
  // PID (lock DIR/.unjam-lock)". `what` names the directory in messages ("run", "ensemble").
  DirectoryLock(const std::filesystem::path& dir, const char* what);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  static constexpr const char* kFileName = ".unjam-lock";

 private:
  int fd_ = -1;
};

}  // namespace unjam

#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sstream>

#include "atomic_file.hpp"
#include "interrupt.hpp"

extern char** environ;

namespace unjam {
namespace {

// This process's environment with `extra` ("NAME=value") replacing entries of the same name.
std::vector<std::string> merged_environment(const std::vector<std::string>& extra) {
  std::vector<std::string> env(extra);
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('=') + 1);
    bool replaced = false;
    for (const std::string& x : extra) replaced = replaced || x.rfind(name, 0) == 0;
    if (!replaced) env.push_back(entry);
  }
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (std::string& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

// posix_spawn's file actions: standard input from /dev/null, output and error to `output`.
class Redirection {
 public:
  explicit Redirection(const std::filesystem::path& output) : path_(output.string()) {
    posix_spawn_file_actions_init(&actions_);
    if (path_.empty()) return;
    posix_spawn_file_actions_addopen(&actions_, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions_, 1, path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions_, 1, 2);
  }
  ~Redirection() { posix_spawn_file_actions_destroy(&actions_); }
  Redirection(const Redirection&) = delete;
  Redirection& operator=(const Redirection&) = delete;
  const posix_spawn_file_actions_t* actions() const { return &actions_; }

 private:
  std::string path_;  // the output file, kept as long as the actions that name it
  posix_spawn_file_actions_t actions_;
};

// Waits for the child `pid`, polling, and passes an interrupt of this process (interrupt.hpp)
// on to it once: a SIGTERM sent to an ensemble alone reaches the runs it waits for, which
// checkpoint and stop, instead of running to their end. Polling, because the signal may be
// delivered to another thread than the one waiting here.
int wait_forwarding_interrupt(pid_t pid, const std::string& program) {
  int status = 0;
  bool forwarded = false;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR)
      throw IoError("waiting for " + program + ": " + std::strerror(errno));
    if (!forwarded && interrupt_requested()) {
      kill(pid, interrupt_signal());
      forwarded = true;
    }
    const timespec pause{0, 20'000'000};  // 20 ms
    nanosleep(&pause, nullptr);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

int run_process(const std::vector<std::string>& argv, const std::vector<std::string>& environment,
                const std::filesystem::path& output) {
  std::vector<std::string> args = argv, env = merged_environment(environment);
  const Redirection redirection(output);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args.front().c_str(), redirection.actions(), nullptr,
                                  pointers(args).data(), pointers(env).data());
  if (spawned != 0) throw IoError("cannot start " + args.front() + ": " + std::strerror(spawned));
  return wait_forwarding_interrupt(pid, args.front());
}

std::filesystem::path find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (name.empty() || name.find('/') != std::string::npos || !path) return {};
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return {};
}

}  // namespace unjam

#include "child_process.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

#include "atomic_file.hpp"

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

}  // namespace

int run_process(const std::vector<std::string>& argv, const std::vector<std::string>& environment) {
  std::vector<std::string> args = argv, env = merged_environment(environment);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args.front().c_str(), nullptr, nullptr,
                                  pointers(args).data(), pointers(env).data());
  if (spawned != 0) throw IoError("cannot start " + args.front() + ": " + std::strerror(spawned));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw IoError("waiting for " + args.front() + ": " + std::strerror(errno));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace unjam

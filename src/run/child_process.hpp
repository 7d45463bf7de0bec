// Child processes, started without a shell: the program and its arguments go to posix_spawn as
// they are, so no path or name is ever interpreted by /bin/sh.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace unjam {

// Runs argv[0] (a path) with arguments argv[1..], its environment this process's with the
// "NAME=value" entries of `environment` set on top, and waits for it; an interrupt of this
// process (SIGINT, SIGTERM, ... caught by interrupt.hpp's handlers) is passed on to the child,
// once, so it can stop the way it stops when interrupted itself. With an `output` file, the child's
// standard output and error go to it (created or truncated) and its standard input is
// /dev/null. Returns its exit code, or 128 + the signal number when a signal ended it. Throws
// IoError when it cannot be started or waited for.
int run_process(const std::vector<std::string>& argv,
                const std::vector<std::string>& environment = {},
                const std::filesystem::path& output = {});

// The first regular file named `name` that this process may execute in the directories of
// $PATH, as execvp would find it; empty when there is none (or `name` has a '/': not looked up).
std::filesystem::path find_program(const std::string& name);

}  // namespace unjam

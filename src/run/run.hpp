// A run: one pile through one protocol, in its own directory (SPEC §8). `create` makes the
// directory with the resolved configuration and provenance; `execute` starts the run or, when
// the directory holds a checkpoint, resumes it, so an interrupted run continues to the same
// bytes as an uninterrupted one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include "run_config.hpp"

namespace unjam {

enum class RunStatus { complete, interrupted, already_complete };

struct RunOutcome {
  RunStatus status = RunStatus::complete;
  std::int64_t steps = 0;
  std::uint64_t hash = 0;  // state_hash of the final world
  double theta_a = std::numeric_limits<double>::quiet_NaN();
  double theta_r = std::numeric_limits<double>::quiet_NaN();
  std::int64_t unconverged_steps = 0;
};

struct RunOptions {
  bool force = false;                  // replace an existing directory unjam created
  bool quiet = false;                  // no progress on stderr
  bool accept_changed_config = false;  // resume although config.toml changed since creation
};

// Makes `dir` with its marker (run_directory.hpp: the hash of the resolved configuration),
// config.toml (every value written out) and provenance.json. Refuses an existing directory
// unless options.force, and even then anything but a directory unjam created (or an empty one)
// or a directory another process holds (run_lock.hpp).
void create_run(const RunConfig& config, const std::filesystem::path& dir,
                const RunOptions& options);

// True once create_run has finished with DIR: it writes provenance.json last, so a directory a
// kill stopped mid-creation (config.toml without provenance.json) is made again, not resumed.
bool run_is_created(const std::filesystem::path& dir);
// True when the run in `dir` has finished (its summary says complete).
bool run_is_complete(const std::filesystem::path& dir);

// Runs (or resumes) the run in `dir` to its end or to an interrupt (SIGINT, SIGTERM, SIGHUP,
// SIGQUIT), holding the directory's lock throughout. Refuses a config.toml whose resolved
// configuration differs from the one the run was created with, unless
// options.accept_changed_config (then the marker takes the new hash).
RunOutcome execute_run(const std::filesystem::path& dir, const RunOptions& options);

}  // namespace unjam

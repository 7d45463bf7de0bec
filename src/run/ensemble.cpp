#include "ensemble.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>

#include "atomic_file.hpp"
#include "child_process.hpp"
#include "ensemble_plan.hpp"
#include "ensemble_progress.hpp"
#include "interrupt.hpp"
#include "run.hpp"
#include "run_directory.hpp"
#include "run_loop.hpp"

namespace unjam {
namespace {

std::string read_text(const std::filesystem::path& p) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(p);
  return std::string(bytes.begin(), bytes.end());
}

// Runs `unjam resume DIR --quiet` as a child process; its exit code says how it ended. A child
// ended by the interrupt passed on to it (run_process) before it could catch it (while it
// started) was interrupted too: it resumes from its last checkpoint, as after kill -9.
RunStatus run_child(const std::filesystem::path& program, const std::filesystem::path& dir) {
  const int code = run_process({program.string(), "resume", dir.string(), "--quiet"});
  if (code == 0) return RunStatus::complete;
  if (code == kExitResumable) return RunStatus::interrupted;
  if (interrupt_requested() && code == 128 + interrupt_signal()) return RunStatus::interrupted;
  throw IoError(fmt::format("run {} failed (exit {})", dir.string(), code));
}

// One run of a chain: skipped when complete, created when new, then executed (or resumed).
// Returns false when it was interrupted, which ends the chain.
bool execute_member(const EnsembleRun& run, const std::filesystem::path& root,
                    const EnsembleOptions& o, EnsembleOutcome& outcome, std::mutex& mutex,
                    EnsembleProgress& progress) {
  const std::filesystem::path dir = root / run.dir;
  if (run_is_complete(dir)) {
    progress.skipped(run.name);
    std::lock_guard lock(mutex);
    ++outcome.skipped;
    return true;
  }
  progress.started(run.name, dir);
  RunStatus status = RunStatus::interrupted;
  try {
    if (!run_is_created(dir)) create_run(run.config, dir, {true, o.quiet});
    status = o.jobs > 1 ? run_child(o.program, dir) : execute_run(dir, {false, o.quiet}).status;
  } catch (...) {
    progress.ended(run.name, "failed");
    throw;
  }
  progress.ended(run.name, status == RunStatus::interrupted ? "interrupted" : "complete");
  std::lock_guard lock(mutex);
  if (status == RunStatus::interrupted)
    outcome.interrupted = true;
  else
    ++outcome.completed;
  return status != RunStatus::interrupted;
}

}  // namespace

void prepare_ensemble(const EnsembleSpec& spec, const std::filesystem::path& dir,
                      const EnsembleOptions& o) {
  const std::string text = ensemble_spec_toml(spec);
  const std::filesystem::path spec_file = dir / "ensemble.toml";
  if (std::filesystem::exists(spec_file) && read_text(spec_file) != text && !o.force)
    throw IoError("ensemble directory " + dir.string() +
                  " holds another ensemble (ensemble.toml differs): pass --force or choose another "
                  "directory");
  if (o.rank != 0) return;  // the others would see rank 0's first files and judge wrongly
  std::error_code ec;
  if (std::filesystem::exists(dir) && !std::filesystem::exists(spec_file) &&
      !has_directory_marker(dir) && !std::filesystem::is_empty(dir, ec))
    throw IoError("ensemble directory " + dir.string() +
                  " exists and holds files that are not unjam's: choose another directory");
  std::filesystem::create_directories(dir);
  if (!has_directory_marker(dir)) write_directory_marker(dir, "ensemble");
  write_file_atomically(spec_file, text);
  write_file_atomically(dir / "ensemble.json",
                        ensemble_index_json(plan_ensemble(spec, ensemble_base_config(spec))));
}

EnsembleOutcome run_ensemble(const EnsembleSpec& spec, const std::filesystem::path& dir,
                             const EnsembleOptions& o) {
  const auto chains = plan_ensemble(spec, ensemble_base_config(spec));
  const std::vector<std::size_t> mine = chains_of_rank(chains.size(), o.rank, o.ranks);
  std::map<std::string, double> steps;
  for (std::size_t k : mine)
    for (const EnsembleRun& run : chains[k])
      steps[run.name] = static_cast<double>(expected_steps(run_segments(run.config)));
  const std::string log_name = o.rank == 0 ? "log.txt" : fmt::format("log-rank{}.txt", o.rank);
  EnsembleProgress progress(dir / log_name, std::move(steps),
                            ensemble_base_config(spec).output.progress_seconds, !o.progress);
  EnsembleOutcome outcome;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::vector<std::string> errors;
  auto worker = [&] {
    for (std::size_t i; (i = next++) < mine.size();) {
      try {
        for (const EnsembleRun& run : chains[mine[i]])
          if (interrupt_requested() || !execute_member(run, dir, o, outcome, mutex, progress))
            break;
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        ++outcome.failed;
        errors.push_back(e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
  } catch (const std::system_error& e) {  // no more threads: fewer jobs, not a terminate
    if (pool.empty()) throw IoError(fmt::format("cannot start a job thread: {}", e.what()));
  }
  for (std::thread& t : pool) t.join();
  // A signal between two runs ends the chains without interrupting a run.
  outcome.interrupted = outcome.interrupted || interrupt_requested();
  if (!errors.empty())
    throw IoError(fmt::format("{} run(s) failed; first: {}", errors.size(), errors.front()));
  return outcome;
}

}  // namespace unjam

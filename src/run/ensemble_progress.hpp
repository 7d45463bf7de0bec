// Progress of an ensemble (or `reproduce`): runs done / total, the runs in progress with their
// own progress (read from the last progress line of their log.txt, so child processes need no
// channel to the parent), and an ETA. On a terminal one status line rewritten in place; otherwise
// a line every `interval` seconds. Each run's start and end is a line of its own, and everything
// also goes to the ensemble's log file (DIR/log.txt).
//
// The ETA counts work in runs, a run in progress by its fraction of steps, and divides what is
// left by the rate over the whole session: runs differ tenfold in length (a deposition, a
// θ_rev = 18° cycle), so a rate over the last runs alone swings as much.
#pragma once

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace unjam {

class EnsembleProgress {
 public:
  // `total` runs in this rank's share; `quiet` = nothing on stderr (the log file still).
  EnsembleProgress(const std::filesystem::path& log_file, int total, double interval_seconds,
                   bool quiet);
  ~EnsembleProgress();
  EnsembleProgress(const EnsembleProgress&) = delete;
  EnsembleProgress& operator=(const EnsembleProgress&) = delete;

  void skipped(const std::string& name);
  void started(const std::string& name, const std::filesystem::path& run_dir);
  // `how`: complete, interrupted or failed.
  void ended(const std::string& name, const std::string& how);

 private:
  using Clock = std::chrono::steady_clock;
  void event(const std::string& text);  // caller holds mutex_
  void monitor();
  std::string status_line();  // caller holds mutex_

  std::ofstream log_;
  int total_;
  double interval_;
  bool quiet_, terminal_;
  Clock::time_point start_ = Clock::now();
  int done_ = 0, skipped_ = 0, failed_ = 0;
  std::map<std::string, std::filesystem::path> running_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

// Fraction [0, 1] of the run in `run_dir` done, from the last progress line of its log.txt;
// 0 when it has none yet.
double run_fraction_done(const std::filesystem::path& run_dir);

}  // namespace unjam

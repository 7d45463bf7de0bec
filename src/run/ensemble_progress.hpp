// Progress of an ensemble (or `reproduce`): runs done / total, the runs in progress with their
// own progress (read from the last progress line of their log.txt, so child processes need no
// channel to the parent), and an ETA. On a terminal one status line rewritten in place; otherwise
// a line every `interval` seconds. Each run's start and end is a line of its own, and everything
// also goes to the ensemble's log file (DIR/log.txt).
//
// The ETA counts work in steps, each run by its expected length (expected_steps, given by the
// caller) and a run in progress by its fraction of steps, and divides what is left by the rate
// over the whole session: runs differ a hundredfold in length (a deposition, a θ_rev = 18°
// cycle), so a count of runs, or a rate over the last runs alone, swings as much. A resumed run
// counts only what it does in this session (from the fraction its log showed when it started),
// or a resumption's first minutes would look like hours of work done; a completed run counts the
// steps its log last showed, not its expected length (a deposition settles after 3000-5000 of
// the 20 000 steps guessed: counted whole, it made the ETA of the runs after it 4-6 times short).
#pragma once

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace unjam {

class EnsembleProgress {
 public:
  // `steps`: the expected steps of each run of this rank's share, by name; `quiet` = nothing on
  // stderr (the log file still).
  EnsembleProgress(const std::filesystem::path& log_file, std::map<std::string, double> steps,
                   double interval_seconds, bool quiet);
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
  std::map<std::string, double> steps_;
  int total_;
  double steps_left_ = 0;  // expected steps of the runs neither complete nor failed
  double interval_;
  bool quiet_, terminal_;
  Clock::time_point start_ = Clock::now();
  int done_ = 0, skipped_ = 0, failed_ = 0;
  struct Running {
    std::filesystem::path dir;
    double at_start;  // fraction done when it started (a resumed run's earlier sessions)
  };
  std::map<std::string, Running> running_;
  double done_worked_ = 0;  // steps this session ran in the runs it completed
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

// Fraction [0, 1] of the run in `run_dir` done, from the last progress line of its log.txt;
// 0 when it has none yet.
double run_fraction_done(const std::filesystem::path& run_dir);

// A run in progress: its expected steps, its fraction done when this session started it, and now.
struct RunShare {
  double steps, at_start, now;
};

// Seconds left of an ensemble session `elapsed` seconds old: the work left (`steps_left`, the
// expected steps of the runs not complete, less the running ones' steps done) over the rate of
// this session's work (`done_worked` steps in the runs it completed, plus each running one's
// progress since it started). NaN until some work is done.
double ensemble_eta_seconds(double elapsed, double steps_left, double done_worked,
                            const std::vector<RunShare>& running);

}  // namespace unjam

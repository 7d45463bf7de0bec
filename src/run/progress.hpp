// Progress of a long run. Every `interval` seconds of wall time a progress line goes to the
// run's log (log.txt) and, when stderr is not a terminal (a batch job), to stderr as well; on a
// terminal one status line is rewritten in place twice a second instead, cut to the width.
// The line shows step/total, θ_g, steps/s, a smoothed ETA and the solver's sweeps per step:
//
//   tilt step 1200/25000 (4.8%) θg +1.200° 950 steps/s ETA 25 s sweeps/step 12.3 contacts 189
//
// The ETA divides the remaining steps by an exponential moving average of the step rate (time
// constant kRateSeconds), not by the rate of the last interval alone, which swings tenfold
// between a quiet loading and the solver's hundreds of sweeps near an avalanche.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace unjam {

struct ProgressSample {
  std::int64_t step;
  double tilt_deg;
  int sweeps;
  bool converged;
  std::int64_t contacts;
};

class ProgressReporter {
 public:
  static constexpr double kRateSeconds = 30.0;  // time constant of the rate's average [s]

  // `expected_steps` is an estimate of the run's length (for the ETA); `log` receives a line
  // every `interval_seconds`; `quiet` = nothing on stderr.
  ProgressReporter(std::string label, std::int64_t expected_steps, double interval_seconds,
                   std::function<void(const std::string&)> log, bool quiet = false);
  void update(const ProgressSample& s);
  void finish();

 private:
  std::string line(const ProgressSample& s) const;
  void update_rate(std::int64_t step, double seconds);

  using Clock = std::chrono::steady_clock;
  std::string label_;
  std::int64_t expected_steps_;
  double interval_;
  std::function<void(const std::string&)> log_;
  bool quiet_, terminal_;
  Clock::time_point last_log_, last_rate_, last_screen_;
  std::int64_t rate_step_ = -1;  // step at last_rate_
  double rate_ = 0;              // smoothed steps per second; 0 until measured
  std::int64_t sweeps_since_ = 0, steps_since_ = 0, unconverged_ = 0;
};

// "1 h 02 min", "3 min 05 s", "42 s": a duration for people.
std::string human_duration(double seconds);

// The step and total of a progress line ("... step 1200/25000 ..."), for the ensemble's view of
// its runs from their log.txt; nullopt when `line` is not one.
struct ProgressPosition {
  std::int64_t step = 0, total = 0;
};
std::optional<ProgressPosition> parse_progress_line(std::string_view line);

}  // namespace unjam

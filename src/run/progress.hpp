// Progress of a long run: on a terminal one status line rewritten in place; otherwise a log
// line every few seconds. Shows step, θ_g, steps/s, ETA and solver sweeps per step.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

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
  // `expected_steps` is an estimate of the run's length (for the ETA); `log` receives the lines
  // when the output is not a terminal.
  ProgressReporter(std::string label, std::int64_t expected_steps, double interval_seconds,
                   std::function<void(const std::string&)> log, bool quiet = false);
  void update(const ProgressSample& s);
  void finish();

 private:
  std::string line(const ProgressSample& s, double steps_per_second) const;

  using Clock = std::chrono::steady_clock;
  std::string label_;
  std::int64_t expected_steps_;
  double interval_;
  std::function<void(const std::string&)> log_;
  bool terminal_;
  Clock::time_point last_time_;
  std::int64_t last_step_ = -1;
  std::int64_t sweeps_since_ = 0, steps_since_ = 0, unconverged_ = 0;
  bool printed_ = false;
};

}  // namespace unjam

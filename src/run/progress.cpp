#include "progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace unjam {

ProgressReporter::ProgressReporter(std::string label, std::int64_t expected_steps,
                                   double interval_seconds,
                                   std::function<void(const std::string&)> log, bool quiet)
    : label_(std::move(label)),
      expected_steps_(expected_steps),
      interval_(interval_seconds),
      log_(std::move(log)),
      terminal_(!quiet && isatty(STDERR_FILENO) == 1),
      last_time_(Clock::now()) {}

void ProgressReporter::update(const ProgressSample& s) {
  if (last_step_ < 0) last_step_ = s.step;
  sweeps_since_ += s.sweeps;
  ++steps_since_;
  unconverged_ += !s.converged;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - last_time_).count();
  if (elapsed < (terminal_ ? 0.5 : interval_)) return;
  const std::string text = line(s, static_cast<double>(s.step - last_step_) / elapsed);
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K", text.c_str());
    std::fflush(stderr);
    printed_ = true;
  } else {
    log_(text);
  }
  last_time_ = now;
  last_step_ = s.step;
  sweeps_since_ = steps_since_ = unconverged_ = 0;
}

std::string ProgressReporter::line(const ProgressSample& s, double rate) const {
  const double remaining = static_cast<double>(std::max<std::int64_t>(expected_steps_ - s.step, 0));
  const double eta = rate > 0 ? remaining / rate : 0.0;
  return fmt::format(
      "{} step {} θg {:+.3f}° {:.0f} steps/s ETA {:.0f} s sweeps/step {:.1f} "
      "contacts {} unconverged {}",
      label_, s.step, s.tilt_deg, rate, eta,
      steps_since_ ? static_cast<double>(sweeps_since_) / steps_since_ : 0.0, s.contacts,
      unconverged_);
}

void ProgressReporter::finish() {
  if (terminal_ && printed_) std::fprintf(stderr, "\n");
}

}  // namespace unjam

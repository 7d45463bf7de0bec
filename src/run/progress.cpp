#include "progress.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "terminal_line.hpp"

namespace unjam {

ProgressReporter::ProgressReporter(std::string label, std::int64_t expected_steps,
                                   double interval_seconds,
                                   std::function<void(const std::string&)> log, bool quiet)
    : label_(std::move(label)),
      expected_steps_(expected_steps),
      interval_(interval_seconds),
      log_(std::move(log)),
      quiet_(quiet),
      terminal_(!quiet && stderr_is_terminal()),
      last_log_(Clock::now()),
      last_rate_(last_log_),
      last_screen_(last_log_) {}

void ProgressReporter::update_rate(std::int64_t step, double seconds) {
  const double rate = static_cast<double>(step - rate_step_) / seconds;
  const double weight = seconds / (seconds + kRateSeconds);
  rate_ = rate_ > 0 ? weight * rate + (1 - weight) * rate_ : rate;
}

void ProgressReporter::update(const ProgressSample& s) {
  if (rate_step_ < 0) rate_step_ = s.step;
  sweeps_since_ += s.sweeps;
  ++steps_since_;
  unconverged_ += !s.converged;
  const auto now = Clock::now();
  const double since_rate = std::chrono::duration<double>(now - last_rate_).count();
  if (since_rate >= 0.5) {
    update_rate(s.step, since_rate);
    last_rate_ = now;
    rate_step_ = s.step;
  }
  const bool log_due = std::chrono::duration<double>(now - last_log_).count() >= interval_;
  const bool screen_due =
      terminal_ && std::chrono::duration<double>(now - last_screen_).count() >= 0.5;
  if (!log_due && !screen_due) return;
  const std::string text = line(s);
  if (screen_due) {
    show_status_line(text);
    last_screen_ = now;
  }
  if (log_due) {
    log_(text);
    if (!quiet_ && !terminal_) print_line_above_status(text);
    last_log_ = now;
    sweeps_since_ = steps_since_ = unconverged_ = 0;
  }
}

std::string ProgressReporter::line(const ProgressSample& s) const {
  // The estimate of the length is a guess (settling, the avalanche): never below the step.
  const std::int64_t total = std::max(expected_steps_, s.step);
  const double remaining = static_cast<double>(total - s.step);
  const std::string eta = rate_ > 0 ? human_duration(remaining / rate_) : "?";
  return fmt::format(
      "{} step {}/{} ({:.1f}%) θg {:+.3f}° {:.0f} steps/s ETA {} sweeps/step {:.1f} "
      "contacts {} unconverged {}",
      label_, s.step, total, total > 0 ? 100.0 * static_cast<double>(s.step) / total : 100.0,
      s.tilt_deg, rate_, eta,
      steps_since_ ? static_cast<double>(sweeps_since_) / steps_since_ : 0.0, s.contacts,
      unconverged_);
}

void ProgressReporter::finish() {
  if (terminal_) clear_status_line();
}

std::string human_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<std::int64_t>(std::llround(seconds));
  if (s >= 3600) return fmt::format("{} h {:02d} min", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{} min {:02d} s", s / 60, s % 60);
  return fmt::format("{} s", s);
}

std::optional<ProgressPosition> parse_progress_line(std::string_view line) {
  const std::size_t at = line.find(" step ");
  if (at == std::string_view::npos) return std::nullopt;
  const char* p = line.data() + at + 6;
  const char* end = line.data() + line.size();
  ProgressPosition pos;
  auto r = std::from_chars(p, end, pos.step);
  if (r.ec != std::errc() || r.ptr == end || *r.ptr != '/') return std::nullopt;
  r = std::from_chars(r.ptr + 1, end, pos.total);
  if (r.ec != std::errc()) return std::nullopt;
  return pos;
}

}  // namespace unjam

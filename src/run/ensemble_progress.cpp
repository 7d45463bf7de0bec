#include "ensemble_progress.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>

#include "progress.hpp"
#include "terminal_line.hpp"

namespace unjam {
namespace {

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  return fmt::format("{:%Y-%m-%d %H:%M:%S}", tm);
}

// The last `bytes` of a file (less when it is shorter), or "" when it cannot be read.
std::string file_tail(const std::filesystem::path& p, std::size_t bytes) {
  std::ifstream in(p, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const auto size = static_cast<std::size_t>(in.tellg());
  const std::size_t from = size > bytes ? size - bytes : 0;
  in.seekg(static_cast<std::streamoff>(from));
  std::string text(size - from, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text;
}

}  // namespace

double run_fraction_done(const std::filesystem::path& run_dir) {
  const std::string tail = file_tail(run_dir / "log.txt", 16384);
  std::size_t end = tail.size();
  while (end > 0) {
    const std::size_t begin = tail.rfind('\n', end - 1);
    const std::size_t from = begin == std::string::npos ? 0 : begin + 1;
    const std::string_view line(tail.data() + from, end - from);
    if (line.find(" progress ") != std::string_view::npos)
      if (const auto pos = parse_progress_line(line); pos && pos->total > 0)
        return std::clamp(static_cast<double>(pos->step) / static_cast<double>(pos->total), 0.0,
                          1.0);
    if (begin == std::string::npos) break;
    end = begin;
  }
  return 0.0;
}

double ensemble_eta_seconds(double elapsed, double steps_left, double done_worked,
                            const std::vector<RunShare>& running) {
  double worked = done_worked, left = steps_left;
  for (const RunShare& r : running) {
    // a resumed run restarts from its checkpoint, behind its log's last line
    worked += r.steps * std::max(r.now - r.at_start, 0.0);
    left -= r.steps * r.now;
  }
  left = std::max(left, 0.0);
  if (worked <= 0) return std::numeric_limits<double>::quiet_NaN();
  return left * elapsed / worked;
}

EnsembleProgress::EnsembleProgress(const std::filesystem::path& log_file,
                                   std::map<std::string, double> steps, double interval_seconds,
                                   bool quiet)
    : log_(log_file, std::ios::app),
      steps_(std::move(steps)),
      total_(static_cast<int>(steps_.size())),
      interval_(interval_seconds),
      quiet_(quiet),
      terminal_(!quiet && stderr_is_terminal()) {
  for (const auto& [name, n] : steps_) steps_left_ += n;
  std::lock_guard lock(mutex_);
  event(fmt::format("ensemble: {} runs in this share", total_));
  thread_ = std::thread([this] { monitor(); });
}

EnsembleProgress::~EnsembleProgress() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    event(
        fmt::format("ensemble: {} of {} runs complete ({} already were), {} failed, in {}",
                    done_ + skipped_, total_, skipped_, failed_,
                    human_duration(std::chrono::duration<double>(Clock::now() - start_).count())));
  }
  wake_.notify_all();
  thread_.join();
  if (terminal_) clear_status_line();
}

void EnsembleProgress::event(const std::string& text) {
  log_ << timestamp() << ' ' << text << '\n';
  log_.flush();
  if (!quiet_) print_line_above_status(text);
}

void EnsembleProgress::skipped(const std::string& name) {
  std::lock_guard lock(mutex_);
  ++skipped_;
  steps_left_ -= steps_[name];
  event(fmt::format("[{}/{}] {} already complete", done_ + skipped_, total_, name));
}

void EnsembleProgress::started(const std::string& name, const std::filesystem::path& run_dir) {
  std::lock_guard lock(mutex_);
  running_[name] = {run_dir, run_fraction_done(run_dir)};
  event(fmt::format("{} started ({})", name, run_dir.string()));
}

void EnsembleProgress::ended(const std::string& name, const std::string& how) {
  std::lock_guard lock(mutex_);
  if (const auto it = running_.find(name); it != running_.end()) {
    // the steps it ran, not its expected length: a deposition settles long before its guess
    if (how == "complete")
      done_worked_ +=
          steps_[name] * std::max(run_fraction_done(it->second.dir) - it->second.at_start, 0.0);
    running_.erase(it);
  }
  if (how != "interrupted") steps_left_ -= steps_[name];
  if (how == "complete") ++done_;
  if (how == "failed") ++failed_;
  event(fmt::format("[{}/{}] {} {}", done_ + skipped_, total_, name, how));
}

std::string EnsembleProgress::status_line() {
  std::vector<RunShare> shares;
  std::string runs;
  for (const auto& [name, run] : running_) {
    shares.push_back({steps_[name], run.at_start, run_fraction_done(run.dir)});
    runs += fmt::format(" {} {:.0f}%", name, 100 * shares.back().now);
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double seconds = ensemble_eta_seconds(elapsed, steps_left_, done_worked_, shares);
  const std::string eta = std::isnan(seconds) ? "?" : human_duration(seconds);
  return fmt::format("ensemble {}/{} runs done, ETA {}; running:{}", done_ + skipped_, total_, eta,
                     runs.empty() ? " none" : runs);
}

void EnsembleProgress::monitor() {
  std::unique_lock lock(mutex_);
  const auto period = std::chrono::duration<double>(terminal_ ? 0.5 : interval_);
  auto last_line = Clock::now();
  while (!stop_) {
    wake_.wait_for(lock, period);
    if (stop_) break;
    const std::string line = status_line();
    if (terminal_) {
      show_status_line(line);
    } else if (Clock::now() - last_line >= std::chrono::duration<double>(interval_) * 0.99) {
      log_ << timestamp() << ' ' << line << '\n';
      log_.flush();
      if (!quiet_) print_line_above_status(line);
      last_line = Clock::now();
    }
  }
}

}  // namespace unjam

#include "terminal_line.hpp"

#include <spdlog/sinks/base_sink.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace unjam {
namespace {

std::mutex& line_mutex() {
  static std::mutex m;
  return m;
}
std::string& shown() {  // the status line on screen; "" = none
  static std::string s;
  return s;
}

// Warnings and errors of a run's logger, formatted by spdlog, printed above the status line.
class StatusAwareSink final : public spdlog::sinks::base_sink<spdlog::details::null_mutex> {
 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t buf;
    formatter_->format(msg, buf);
    std::string text(buf.data(), buf.size());
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    print_line_above_status(text);
  }
  void flush_() override { std::fflush(stderr); }
};

}  // namespace

bool stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

int terminal_columns() {
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  if (const char* c = std::getenv("COLUMNS")) {
    const int n = std::atoi(c);
    if (n > 0) return n;
  }
  return 80;
}

std::string fit_to_width(std::string_view text, int columns) {
  const int keep = std::max(columns - 1, 1);
  int points = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if ((byte & 0xC0) == 0x80) continue;  // a continuation byte of the same code point
    if (points++ == keep) return std::string(text.substr(0, i));
  }
  return std::string(text);
}

void show_status_line(const std::string& text) {
  std::lock_guard lock(line_mutex());
  shown() = fit_to_width(text, terminal_columns());
  std::fprintf(stderr, "\r%s\033[K", shown().c_str());
  std::fflush(stderr);
}

void clear_status_line() {
  std::lock_guard lock(line_mutex());
  if (shown().empty()) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown().clear();
}

void print_line_above_status(std::string_view text) {
  std::lock_guard lock(line_mutex());
  if (!shown().empty()) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%.*s\n", static_cast<int>(text.size()), text.data());
  if (!shown().empty()) std::fprintf(stderr, "%s", shown().c_str());
  std::fflush(stderr);
}

std::shared_ptr<spdlog::sinks::sink> status_aware_stderr_sink() {
  return std::make_shared<StatusAwareSink>();
}

}  // namespace unjam

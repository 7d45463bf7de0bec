#include "one_line_sink.hpp"

#include <spdlog/details/log_msg.h>

#include <string>
#include <utility>

#include "one_line.hpp"

namespace unjam {
namespace {

class OneLineSink final : public spdlog::sinks::sink {
 public:
  explicit OneLineSink(std::shared_ptr<spdlog::sinks::sink> inner) : inner_(std::move(inner)) {}
  void log(const spdlog::details::log_msg& msg) override {
    const std::string text = one_line(std::string_view(msg.payload.data(), msg.payload.size()));
    spdlog::details::log_msg escaped = msg;
    escaped.payload = spdlog::string_view_t(text.data(), text.size());
    inner_->log(escaped);
  }
  void flush() override { inner_->flush(); }
  void set_pattern(const std::string& pattern) override { inner_->set_pattern(pattern); }
  void set_formatter(std::unique_ptr<spdlog::formatter> formatter) override {
    inner_->set_formatter(std::move(formatter));
  }

 private:
  std::shared_ptr<spdlog::sinks::sink> inner_;
};

}  // namespace

std::shared_ptr<spdlog::sinks::sink> one_line_sink(std::shared_ptr<spdlog::sinks::sink> inner) {
  return std::make_shared<OneLineSink>(std::move(inner));
}

}  // namespace unjam

// A run's log messages are one line each, control characters escaped (one_line_sink.hpp), in
// log.txt and in the console's warnings, as the CLI's errors are.
#include "one_line_sink.hpp"

#include <gtest/gtest.h>
#include <spdlog/logger.h>
#include <spdlog/sinks/ostream_sink.h>

#include <sstream>

#include "one_line.hpp"

namespace unjam {
namespace {

TEST(OneLine, EscapesControlCharactersOnly) {
  EXPECT_EQ(one_line("a\nb\rc\td\x1b[31me\x7f"), "a\\nb\\rc\\td\\x1b[31me\\x7f");
  EXPECT_EQ(one_line("θ_r = 22.5° ok"), "θ_r = 22.5° ok");  // UTF-8 passes
  EXPECT_EQ(one_line(std::string_view("\0x", 2)), "\\x00x");
}

TEST(OneLineSink, AMessageWithNewlinesAndEscapesIsOneLine) {
  std::ostringstream out;
  const auto inner = std::make_shared<spdlog::sinks::ostream_sink_st>(out);
  const auto sink = one_line_sink(inner);
  sink->set_pattern("%l: %v");
  sink->set_level(spdlog::level::warn);
  spdlog::logger log("test", sink);
  log.warn("pile {} is odd\nsecond line \x1b[2J", "/tmp/a\nb.h5");
  log.info("not shown: below the sink's level");
  EXPECT_EQ(out.str(), "warning: pile /tmp/a\\nb.h5 is odd\\nsecond line \\x1b[2J\n");
}

}  // namespace
}  // namespace unjam

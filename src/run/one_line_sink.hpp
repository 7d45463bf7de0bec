// A spdlog sink that passes every message on as one line: the message's control characters (a
// newline in a path, an escape sequence in a value) escaped by one_line (core/one_line.hpp), as
// the CLI's errors are. A run's log.txt and its console warnings go through it, so a message
// cannot split a line of log.txt (which EnsembleProgress and `unjam inspect` read line by line)
// or drive the terminal.
#pragma once

#include <spdlog/sinks/sink.h>

#include <memory>

namespace unjam {

// The level and the pattern are set on the returned sink (the pattern is passed on).
std::shared_ptr<spdlog::sinks::sink> one_line_sink(std::shared_ptr<spdlog::sinks::sink> inner);

}  // namespace unjam

// The one status line of this process on stderr. On a terminal it is rewritten in place and cut
// to the terminal's width; a message printed while it shows (a warning) first clears it, goes on
// its own line, and the status line is drawn again below it. Every write goes through one mutex,
// so runs in threads of one process do not interleave their bytes.
#pragma once

#include <spdlog/sinks/sink.h>

#include <memory>
#include <string>
#include <string_view>

namespace unjam {

// True when stderr is a terminal.
bool stderr_is_terminal();
// Columns of the terminal on stderr (TIOCGWINSZ, else $COLUMNS, else 80).
int terminal_columns();
// `text` cut to at most `columns` - 1 characters (UTF-8 code points, not bytes), so the cursor
// never wraps to the next line.
std::string fit_to_width(std::string_view text, int columns);

// Shows `text` as the status line (terminal only).
void show_status_line(const std::string& text);
// Clears the status line, if one shows, and forgets it.
void clear_status_line();
// Prints `text` and a newline on stderr, on a line of its own above the status line.
void print_line_above_status(std::string_view text);

// A console sink for spdlog (warnings and errors) that prints through print_line_above_status.
std::shared_ptr<spdlog::sinks::sink> status_aware_stderr_sink();

}  // namespace unjam

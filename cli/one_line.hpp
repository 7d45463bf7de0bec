// Every message of the program is one line: control characters in a value (a newline in a
// path, an escape sequence in a key) are written as \n, \t, \xNN, so they cannot split the line
// or drive the terminal.
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace unjam::cli {

inline std::string one_line(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return out;
}

}  // namespace unjam::cli

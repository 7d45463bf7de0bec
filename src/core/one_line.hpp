// Every message of the program is one line: control characters in a value (a newline in a
// path, an escape sequence in a key) are written as \n, \r, \t, \xNN, so they cannot split the
// line or drive the terminal. Used for the CLI's errors and for every message of a run's log
// (run/one_line_sink.hpp: log.txt and the console's warnings).
#pragma once

#include <string>
#include <string_view>

namespace unjam {

inline std::string one_line(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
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
      out += {'\\', 'x', kHex[u >> 4], kHex[u & 15]};
    else
      out += c;
  }
  return out;
}

}  // namespace unjam

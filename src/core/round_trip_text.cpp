#include "round_trip_text.hpp"

#include <charconv>

namespace unjam {

void append_round_trip(std::string& out, double value) {
  char buffer[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, r.ptr);
}

}  // namespace unjam

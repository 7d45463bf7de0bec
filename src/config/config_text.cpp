#include "config_text.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

#include "round_trip_text.hpp"

namespace unjam {

std::string number_text(double value) {
  std::string text;
  append_round_trip(text, value);
  return text;
}

std::string toml_float(double value) {
  std::string text = number_text(value);
  // "4000" would read back as a TOML integer; "inf" and "nan" are TOML floats already.
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";
  return text;
}

std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04X", c);
      out += escape;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string limits_reason(const Limits& l) {
  const bool has_lo = l.lo > -std::numeric_limits<double>::infinity();
  const bool has_hi = l.hi < std::numeric_limits<double>::infinity();
  if (has_lo && has_hi)
    return "must be in " + std::string(l.lo_open ? "(" : "[") + number_text(l.lo) + ", " +
           number_text(l.hi) + (l.hi_open ? ")" : "]");
  if (has_lo) return std::string("must be ") + (l.lo_open ? "> " : ">= ") + number_text(l.lo);
  return std::string("must be ") + (l.hi_open ? "< " : "<= ") + number_text(l.hi);
}

bool within(double value, const Limits& l) {
  const bool above = l.lo_open ? value > l.lo : value >= l.lo;
  const bool below = l.hi_open ? value < l.hi : value <= l.hi;
  return above && below;
}

int edit_distance(std::string_view a, std::string_view b) {
  // d[i][j] = distance between the first i characters of a and the first j of b.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::optional<std::string_view> nearest_name(std::string_view given,
                                             std::span<const std::string_view> candidates) {
  const int allowed = std::max(2, static_cast<int>(given.size()) / 3);
  std::optional<std::string_view> best;
  int best_distance = allowed + 1;
  for (const std::string_view c : candidates) {
    const int d = edit_distance(given, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string name_list(std::span<const std::string_view> names) {
  std::string list;
  for (const std::string_view name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

std::string suggestion(std::string_view given, std::span<const std::string_view> candidates) {
  if (const auto near = nearest_name(given, candidates))
    return "did you mean '" + std::string(*near) + "'?";
  return "expected one of: " + name_list(candidates);
}

}  // namespace unjam

#include "config_limits.hpp"

#include <cmath>
#include <string>

#include "config_text.hpp"

namespace unjam {
namespace {

// A limit [lo, hi] on one key, and why.
void bound(std::vector<ConfigIssue>& issues, const char* key, double value, double lo, double hi,
           const std::string& why) {
  if (value >= lo && value <= hi) return;
  issues.push_back(
      {key, "must be within [" + number_text(lo) + ", " + number_text(hi) + "]: " + why});
}

bool digit(char c) {
  return c >= '0' && c <= '9';
}

}  // namespace

void check_toml_nesting(std::string_view text, std::string_view file_name) {
  int depth = 0, line = 1, dots = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line, dots = 0;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      // A string, basic or literal, one- or multi-line (three quotes), escapes in basic ones.
      const std::string_view triple = c == '"' ? "\"\"\"" : "'''";
      const std::string_view close = text.substr(i, 3) == triple ? triple : text.substr(i, 1);
      i += close.size();
      while (i < text.size() && text.substr(i, close.size()) != close) {
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\') ++i;
        ++i;
      }
      i += close.size() - 1;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == '.' &&
               !(i > 0 && digit(text[i - 1]) && i + 1 < text.size() && digit(text[i + 1]))) {
      ++dots;  // a dot between key components (not inside a number like 1.5)
    }
    if (depth > kMaxTomlNesting || dots >= kMaxTomlNesting)
      throw ConfigError(std::string(file_name), line, "",
                        "nested deeper than " + std::to_string(kMaxTomlNesting) +
                            " levels (arrays, inline tables or dotted key components)");
  }
}

void check_physical_limits(const RunConfig& c, std::vector<ConfigIssue>& issues) {
  const DepositionSettings& p = c.pile;
  if (c.pile_file.empty())
    bound(issues, "pile.disks", p.disks, 2, 1e7,
          "a pile needs at least 2 disks, and more than 1e7 do not fit a run's memory and time");
  bound(issues, "gravity", c.gravity, 1e-3, 1e3,
        "|g| far from 9.81 m/s^2 overflows velocities or never settles a pile");
  bound(issues, "pile.density", p.density, 1, 1e5,
        "grain densities lie between 1 and 1e5 kg/m^3 (osmium is 22600)");
  bound(issues, "pile.d_min", p.d_min, 1e-7, 10,
        "grain diameters from 0.1 um to 10 m keep gaps and impulses within double precision");
  bound(issues, "pile.d_max", p.d_max, 1e-7, 10,
        "grain diameters from 0.1 um to 10 m keep gaps and impulses within double precision");
  bound(issues, "pile.box_length", p.box_length, 2, 1e6,
        "the box holds at least two grains side by side and at most 1e6 across");
  if (!(c.gravity > 0) || !(p.d_min > 0) || !std::isfinite(c.h)) return;
  const double fall = std::sqrt(p.d_min / c.gravity);
  if (c.h > kMaxStepOverFallTime * fall)
    issues.push_back({"h", "must be <= " + number_text(kMaxStepOverFallTime * fall) + " s (" +
                               number_text(kMaxStepOverFallTime) +
                               " x the free-fall time sqrt(d_min/g) = " + number_text(fall) +
                               " s): a grain must fall much less than its size in one step"});
}

void check_ensemble_limits(const EnsembleSpec& spec, std::vector<ConfigIssue>& issues) {
  bound(issues, "piles", spec.piles, 1, kMaxPiles,
        "an ensemble plans its piles in memory; split larger ones by master_seed");
}

}  // namespace unjam

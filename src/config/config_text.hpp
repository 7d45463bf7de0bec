// Text pieces of the configuration's messages and files: numbers and strings in TOML form,
// ranges in words, and the nearest valid name to a misspelt one.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "config_schema.hpp"

namespace unjam {

// Shortest round-trip decimal form of a number, for messages ("30", "0.004", "2e-04").
std::string number_text(double value);
// The same, always readable back as a TOML float ("4000.0", "2e-04").
std::string toml_float(double value);
// A TOML basic string with its quotes and escapes.
std::string toml_string(std::string_view text);

// "must be > 0", "must be >= 1", "must be in [0.5, 1]", "must be in (0, 2)".
std::string limits_reason(const Limits& limits);
bool within(double value, const Limits& limits);

// Optimal-string-alignment distance: insertions, deletions, substitutions and transpositions of
// two adjacent characters, each costing 1 ("tlo" is 1 from "tol").
int edit_distance(std::string_view a, std::string_view b);
// The candidate nearest to `given`, if it is close enough to be a likely typo: at most
// max(2, |given| / 3) edits. Ties go to the earlier candidate.
std::optional<std::string_view> nearest_name(std::string_view given,
                                             std::span<const std::string_view> candidates);
// "a, b, c"
std::string name_list(std::span<const std::string_view> names);
// "did you mean 'x'?" for a near candidate, else "expected one of: a, b, c".
std::string suggestion(std::string_view given, std::span<const std::string_view> candidates);

template <class E>
std::vector<std::string_view> choice_names(const Choices<E>& choices) {
  std::vector<std::string_view> names;
  for (const auto& c : choices.values) names.push_back(c.name);
  return names;
}

// The name of `value` among the choices; "?" if it has none.
template <class T, class E>
std::string_view choice_name(const Choices<E>& choices, const T& value) {
  for (const auto& c : choices.values)
    if (value == c.value) return c.name;
  return "?";
}

// "unknown convergence norm 'x'; did you mean 'qm16'?" (or the list of the names).
template <class E>
std::string unknown_name_reason(const Choices<E>& choices, std::string_view given) {
  return "unknown " + std::string(choices.noun) + " '" + std::string(given) + "'; " +
         suggestion(given, choice_names(choices));
}

}  // namespace unjam

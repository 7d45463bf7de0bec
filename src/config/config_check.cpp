#include "config_check.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "config_limits.hpp"
#include "config_schema.hpp"
#include "config_text.hpp"

namespace unjam {
namespace {

// Walks the schema and checks every value against its key's limits and names.
class RangeChecker {
 public:
  RangeChecker(std::vector<ConfigIssue>& issues, std::string prefix)
      : issues_(issues), prefix_(std::move(prefix)) {}

  void table(std::string_view name, std::string_view) {
    prefix_ = name.empty() ? "" : std::string(name) + ".";
  }

  template <class T>
  void field(std::string_view key, T& value, Limits limits, std::string_view) {
    const std::string path = prefix_ + std::string(key);
    if constexpr (std::is_same_v<T, std::vector<double>>) {
      for (std::size_t i = 0; i < value.size(); ++i)
        check_number(path + "[" + std::to_string(i) + "]", value[i], limits);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      // TOML integers are signed 64-bit.
      if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        issues_.push_back({path, "must be <= 9223372036854775807"});
    } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      check_number(path, static_cast<double>(value), limits);
    }
  }

  template <class T, class E>
  void choice(std::string_view key, T& value, const Choices<E>& choices, std::string_view) {
    if (choice_name(choices, value) != "?") return;
    std::string given = "?";  // an enum without a name: a value cast from a bad integer
    if constexpr (std::is_same_v<T, std::string>) given = value;
    issues_.push_back({prefix_ + std::string(key), unknown_name_reason(choices, given)});
  }

  template <class E>
  void choices(std::string_view key, std::vector<std::string>& values, const Choices<E>& choices,
               std::string_view) {
    for (const std::string& value : values)
      if (choice_name(choices, value) == "?")
        issues_.push_back({prefix_ + std::string(key), unknown_name_reason(choices, value)});
  }

  void segments(std::string_view key, std::vector<Segment>& segments, std::string_view) {
    for (std::size_t i = 0; i < segments.size(); ++i) {
      RangeChecker segment(issues_, prefix_ + std::string(key) + "[" + std::to_string(i) + "].");
      visit_segment(segments[i], segment);
    }
  }

 private:
  void check_number(const std::string& path, double value, const Limits& limits) {
    if (!std::isfinite(value))
      issues_.push_back({path, "must be a finite number"});
    else if (!within(value, limits))
      issues_.push_back({path, limits_reason(limits)});
  }

  std::vector<ConfigIssue>& issues_;
  std::string prefix_;
};

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return name != "." && name != "..";
}

// The rules between keys; each is reported on the key that breaks it, or on the other one.
void check_relations(const RunConfig& c, std::vector<ConfigIssue>& issues) {
  if (!valid_name(c.name))
    issues.push_back({"name", "must be a non-empty name of letters, digits, '.', '_', '-'"});
  const DepositionSettings& p = c.pile;
  if (p.d_max < p.d_min)
    issues.push_back({"pile.d_max", "must be >= pile.d_min (" + number_text(p.d_min) + ")",
                      "pile.d_min", "must be <= pile.d_max (" + number_text(p.d_max) + ")"});
  const SolverSettings& s = c.solver;
  if (s.max_sweeps < s.check_every)
    issues.push_back({"solver.max_sweeps",
                      "must be >= solver.check_every (" + std::to_string(s.check_every) + ")",
                      "solver.check_every",
                      "must be <= solver.max_sweeps (" + std::to_string(s.max_sweeps) + ")"});
  const DetectorSettings& d = c.detector;
  if (d.rest_energy >= d.avalanche_energy)
    issues.push_back(
        {"detector.rest_energy",
         "must be < detector.avalanche_energy (" + number_text(d.avalanche_energy) + ")",
         "detector.avalanche_energy",
         "must be > detector.rest_energy (" + number_text(d.rest_energy) + ")"});
  // The surface fit and the solid-fraction window need room between their wall margins.
  for (const auto& [key, margin] :
       {std::pair{"measure.surface_wall_margin", c.measure.surface_wall_margin},
        std::pair{"measure.window_margin", c.measure.window_margin}}) {
    if (2 * margin >= p.box_length)
      issues.push_back(
          {key, "must be < pile.box_length / 2 (" + number_text(p.box_length / 2) + ")",
           "pile.box_length",
           "must be > 2 x " + std::string(key) + " (" + number_text(2 * margin) + ")"});
  }
}

void check_segments(const ProtocolSettings& p, std::vector<ConfigIssue>& issues) {
  const bool custom = p.preset == ProtocolPreset::custom;
  const std::string preset(preset_name(p.preset));
  if (custom && p.segments.empty())
    issues.push_back({"protocol.preset", "is 'custom' but no [[protocol.segments]] is given"});
  if (!custom && !p.segments.empty())
    issues.push_back({"protocol.segments",
                      "only used when protocol.preset = 'custom' (it is '" + preset + "')",
                      "protocol.preset",
                      "is '" + preset + "' but [[protocol.segments]] are given; use 'custom'"});
}

}  // namespace

std::vector<ConfigIssue> config_issues(const RunConfig& config) {
  std::vector<ConfigIssue> issues;
  RunConfig copy = config;  // the schema visits mutable members; nothing is changed
  RangeChecker checker(issues, "");
  visit_fields(copy, checker);
  check_relations(config, issues);
  check_segments(config.protocol, issues);
  check_physical_limits(config, issues);
  return issues;
}

std::vector<ConfigIssue> ensemble_issues(const EnsembleSpec& spec) {
  std::vector<ConfigIssue> issues;
  EnsembleSpec copy = spec;  // the schema visits mutable members; nothing is changed
  RangeChecker checker(issues, "");
  visit_ensemble_fields(copy, checker);
  check_ensemble_limits(spec, issues);
  return issues;
}

}  // namespace unjam

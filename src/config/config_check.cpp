#include "config_check.hpp"

#include <algorithm>
#include <cctype>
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

  void names(std::string_view, std::vector<std::string>&, std::string_view) {
    // checked with the [[protocol]] names they may refer to: check_protocol_names
  }

  void custom_protocols(std::string_view key, std::vector<CustomProtocol>& protocols,
                        std::string_view) {
    for (std::size_t i = 0; i < protocols.size(); ++i) {
      const std::string path = prefix_ + std::string(key) + "[" + std::to_string(i) + "]";
      if (protocols[i].segments.empty())
        issues_.push_back({path + ".segments", "missing or empty: give at least one segment"});
      RangeChecker segments(issues_, path + ".");
      segments.segments("segments", protocols[i].segments, "");
    }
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
  if (p.fall_friction < 0 && p.fall_friction != -1)
    issues.push_back({"pile.fall_friction", "must be -1 (the contact law's mu) or at least 0"});
  const SolverSettings& s = c.solver;
  if (s.max_sweeps < s.check_every)
    issues.push_back({"solver.max_sweeps",
                      "must be >= solver.check_every (" + std::to_string(s.check_every) + ")",
                      "solver.check_every",
                      "must be <= solver.max_sweeps (" + std::to_string(s.max_sweeps) + ")"});
  if (s.method == SolverMethod::accelerated && s.order == SweepOrder::symmetric)
    issues.push_back({"solver.method",
                      "\"accelerated\" needs solver.order = \"forward\" or \"backward\"",
                      "solver.order",
                      "must not be \"symmetric\" with solver.method = "
                      "\"accelerated\" (the momentum diverges between half-sweeps)"});
  const DetectorSettings& d = c.detector;
  if (d.rest_energy >= d.avalanche_energy)
    issues.push_back(
        {"detector.rest_energy",
         "must be < detector.avalanche_energy (" + number_text(d.avalanche_energy) + ")",
         "detector.avalanche_energy",
         "must be > detector.rest_energy (" + number_text(d.rest_energy) + ")"});
  // The surface fit and the interior windows need room between their wall margins.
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

namespace {

bool valid_run_name(const std::string& name) {
  if (name.empty()) return false;
  for (char ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '_' && ch != '-')
      return false;
  return name != "." && name != "..";
}

// A name of a family at a wrong angle or count is told the forms; a misspelt one the nearest.
std::string protocol_reason(const std::string& name, std::span<const std::string_view> known) {
  const std::string forms(protocol_name_forms());
  for (std::string_view family : {"cycle", "relax", "large_cycle"})
    if (name.starts_with(family))
      return "expected " + forms + " with angles in (0, 90) deg and counts >= 1";
  if (nearest_name(name, known)) return suggestion(name, known);
  return "expected " + forms + " or a [[protocol]] name";
}

// Each [[protocol]] has a new name a directory can have; each entry of `protocols` is a named
// protocol or one of them, once; the list is not empty.
void check_protocol_names(const EnsembleSpec& spec, std::vector<ConfigIssue>& issues) {
  std::vector<std::string_view> known;  // for "did you mean"
  for (const StandardProtocol& p : standard_protocols()) known.push_back(p.name);
  for (std::size_t i = 0; i < spec.custom.size(); ++i) {
    const std::string& name = spec.custom[i].name;
    const std::string path = "protocol[" + std::to_string(i) + "]";
    if (!valid_run_name(name))
      issues.push_back({path + ".name", "missing or not a name: letters, digits, '.', '_', '-'"});
    else if (parse_protocol_name(name) || name == "deposit")
      issues.push_back({path + ".name", "'" + name + "' is a protocol's name already"});
    for (std::size_t j = 0; j < i; ++j)
      if (spec.custom[j].name == name)
        issues.push_back({path + ".name", "'" + name + "' is defined twice"});
    known.push_back(name);
  }
  if (spec.protocols.empty())
    issues.push_back({"protocols", "is empty: name at least one protocol (absent = the paper's)"});
  for (std::size_t i = 0; i < spec.protocols.size(); ++i) {
    const std::string& name = spec.protocols[i];
    const std::string path = "protocols[" + std::to_string(i) + "]";
    const bool custom = std::any_of(spec.custom.begin(), spec.custom.end(),
                                    [&](const CustomProtocol& c) { return c.name == name; });
    if (!custom && !parse_protocol_name(name))
      issues.push_back({path, "unknown protocol '" + name + "'; " + protocol_reason(name, known)});
    for (std::size_t j = 0; j < i; ++j)
      if (spec.protocols[j] == name)
        issues.push_back({path, "'" + name + "' is named twice (one directory per protocol)"});
  }
}

}  // namespace

std::vector<ConfigIssue> ensemble_issues(const EnsembleSpec& spec) {
  std::vector<ConfigIssue> issues;
  EnsembleSpec copy = spec;  // the schema visits mutable members; nothing is changed
  RangeChecker checker(issues, "");
  visit_ensemble_fields(copy, checker);
  check_ensemble_limits(spec, issues);
  check_protocol_names(spec, issues);
  return issues;
}

}  // namespace unjam

// Physical sanity limits: settings every key's range allows but no pile can be simulated with
// (a time step longer than a grain's fall, one disk, gravity of 1e300). Each broken limit is a
// ConfigIssue whose reason says why.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "config_check.hpp"

namespace unjam {

// The largest time step, as a fraction of the free-fall time √(d_min/g) of the smallest grain:
// a grain must fall much less than its own size in one step, or contacts are detected too late
// and the pile is nonsense (h = 1 s gives a solid fraction of −34). The presets use 0.014.
constexpr double kMaxStepOverFallTime = 0.1;
// The largest ensemble: K piles make K chains planned in memory before any run.
constexpr int kMaxPiles = 1000000;

// The deepest nesting of arrays and inline tables, and the most components of a dotted key, a
// configuration may have: toml++ parses them recursively, and a hostile file ten thousand deep
// would overflow the stack. Real configurations use 2.
constexpr int kMaxTomlNesting = 32;
// The largest configuration file read [bytes].
constexpr std::size_t kMaxConfigBytes = 1 << 20;

// Throws ConfigError (file, line) if `text` nests deeper than kMaxTomlNesting. A lexical scan
// (strings and comments skipped), made before the parser sees the text.
void check_toml_nesting(std::string_view text, std::string_view file_name);

void check_physical_limits(const RunConfig& config, std::vector<ConfigIssue>& issues);
void check_ensemble_limits(const EnsembleSpec& spec, std::vector<ConfigIssue>& issues);

}  // namespace unjam

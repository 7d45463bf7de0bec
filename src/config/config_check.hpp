// The rules a configuration must obey: each key's range (from the schema) and the rules that
// tie keys together. The parser reports the first broken rule with its file line; validate()
// reports it for a configuration built in code.
#pragma once

#include <string>
#include <vector>

#include "ensemble_config.hpp"
#include "run_config.hpp"

namespace unjam {

// A broken rule, on `key`. A rule between two keys also names the other key with the reason
// phrased for it, used when only that one is written in the file.
struct ConfigIssue {
  std::string key;
  std::string reason;
  std::string other_key = {};
  std::string other_reason = {};
};

// Every broken rule of `config`, in schema order.
std::vector<ConfigIssue> config_issues(const RunConfig& config);
// The same for an ensemble file: each key's range.
std::vector<ConfigIssue> ensemble_issues(const EnsembleSpec& spec);

}  // namespace unjam

// The ensemble file (SPEC §6): K piles × a set of the paper's protocols. Read through the same
// schema as the run configuration (config_schema.hpp), with the same one-line errors
// "error: FILE:LINE: KEY: reason".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "run_config.hpp"

namespace unjam {

struct EnsembleSpec {
  std::string base = "quick";          // run preset or run configuration file
  int piles = 8;                       // K, number of piles
  std::uint64_t master_seed = 0;       // pile k is deposited with seed mix_seed(master_seed, k)
  std::vector<std::string> protocols;  // names of standard_protocols(); absent = all of them
};

// Reads and checks an ensemble file, and the base configuration it names; throws ConfigError.
EnsembleSpec load_ensemble_spec(const std::filesystem::path& file);
// The same from text; `file_name` is only used in the error messages.
EnsembleSpec parse_ensemble_spec(std::string_view toml_text, std::string_view file_name);
// The resolved specification, as written to DIR/ensemble.toml.
std::string ensemble_spec_toml(const EnsembleSpec& spec);
// The run configuration named by spec.base: a preset name or a file.
RunConfig ensemble_base_config(const EnsembleSpec& spec);

}  // namespace unjam

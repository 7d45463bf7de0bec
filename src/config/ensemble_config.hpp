// The ensemble file (SPEC §6): K piles × a set of the paper's protocols. Read through the same
// schema as the run configuration (config_schema.hpp), with the same one-line errors
// "error: FILE:LINE: KEY: reason".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "protocol_catalogue.hpp"
#include "run_config.hpp"

namespace unjam {

// A protocol of the ensemble file's own, by its segments:
//   [[protocol]]
//   name = "ramp"
//   segments = [{kind = "rotate", target = 5.0, rate = 0.002}, {kind = "hold", steps = 500}]
struct CustomProtocol {
  std::string name;               // as named in `protocols`, and the runs' directory
  std::vector<Segment> segments;  // as [[protocol.segments]] of a run configuration
};

struct EnsembleSpec {
  std::string base = "quick";     // run preset or run configuration file
  int piles = 8;                  // K, number of piles
  std::uint64_t master_seed = 0;  // pile k is deposited with seed mix_seed(master_seed, k)
  // Names of parse_protocol_name (protocol_catalogue.hpp) or of `custom`; absent = the paper's.
  std::vector<std::string> protocols = standard_protocol_names();
  std::vector<CustomProtocol> custom;  // [[protocol]] tables
};

// The protocol settings of `name` in `spec` (a custom one or a named one), from `base`'s.
// Throws ConfigError for a name that is neither (a checked specification has none).
ProtocolSettings ensemble_protocol_settings(const EnsembleSpec& spec, std::string_view name,
                                            const ProtocolSettings& base);

// Reads and checks an ensemble file, and the base configuration it names; throws ConfigError.
EnsembleSpec load_ensemble_spec(const std::filesystem::path& file);
// The same from text; `file_name` is only used in the error messages.
EnsembleSpec parse_ensemble_spec(std::string_view toml_text, std::string_view file_name);
// The resolved specification, as written to DIR/ensemble.toml.
std::string ensemble_spec_toml(const EnsembleSpec& spec);
// The run configuration named by spec.base: a preset name or a file.
RunConfig ensemble_base_config(const EnsembleSpec& spec);

}  // namespace unjam

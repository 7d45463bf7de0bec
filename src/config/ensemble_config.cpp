#include "ensemble_config.hpp"

#include <fmt/format.h>

#include "config_presets.hpp"
#include "config_text.hpp"

namespace unjam {

EnsembleSpec load_ensemble_spec(const std::filesystem::path& file) {
  EnsembleSpec spec = parse_ensemble_spec(config_file_text(file), file.string());
  ensemble_base_config(spec);  // an unknown base fails here, before any run
  return spec;
}

std::string ensemble_spec_toml(const EnsembleSpec& spec) {
  std::string protocols;
  for (const std::string& p : spec.protocols)
    protocols += (protocols.empty() ? "" : ", ") + toml_string(p);
  return fmt::format(
      "# unjam ensemble: K piles x protocols (see ARCHITECTURE.md, ensembles)\n"
      "base = {}         # run preset name or run configuration file\n"
      "piles = {}             # K, number of piles\n"
      "master_seed = {}       # pile k is deposited with seed mix_seed(master_seed, k)\n"
      "protocols = [{}]\n",
      toml_string(spec.base), spec.piles, spec.master_seed, protocols);
}

RunConfig ensemble_base_config(const EnsembleSpec& spec) {
  if (const auto text = preset_toml(spec.base)) return parse_config(*text, "preset " + spec.base);
  return load_config(spec.base);
}

}  // namespace unjam

#include "ensemble_config.hpp"

#include <fmt/format.h>

#include "config_paths.hpp"
#include "config_presets.hpp"
#include "config_text.hpp"

namespace unjam {

EnsembleSpec load_ensemble_spec(const std::filesystem::path& file) {
  EnsembleSpec spec = parse_ensemble_spec(config_file_text(file), file.string());
  // A base file is relative to the ensemble file, like every path of a configuration.
  if (!preset_toml(spec.base)) spec.base = path_from_config(file, spec.base);
  ensemble_base_config(spec);  // an unknown base fails here, before any run
  return spec;
}

namespace {

std::string segment_toml(const Segment& s) {
  switch (s.kind) {
    case SegmentKind::rotate:
      return fmt::format("{{kind = \"rotate\", target = {}, rate = {}}}", toml_float(s.target_deg),
                         toml_float(s.rate_deg_per_step));
    case SegmentKind::hold:
      return fmt::format("{{kind = \"hold\", steps = {}}}", s.steps);
    case SegmentKind::avalanche:
      return fmt::format("{{kind = \"avalanche\", rate = {}}}", toml_float(s.rate_deg_per_step));
    case SegmentKind::settle:
      return fmt::format("{{kind = \"settle\", steps = {}}}", s.steps);
  }
  return "";
}

std::string custom_toml(const CustomProtocol& p) {
  std::string segments;
  for (const Segment& s : p.segments) segments += "  " + segment_toml(s) + ",\n";
  return fmt::format("\n[[protocol]]\nname = {}\nsegments = [\n{}]\n", toml_string(p.name),
                     segments);
}

}  // namespace

ProtocolSettings ensemble_protocol_settings(const EnsembleSpec& spec, std::string_view name,
                                            const ProtocolSettings& base) {
  for (const CustomProtocol& c : spec.custom) {
    if (c.name != name) continue;
    ProtocolSettings p = base;
    p.preset = ProtocolPreset::custom;
    p.final_avalanche = false;
    p.segments = c.segments;
    return p;
  }
  if (const auto named = parse_protocol_name(name)) return named_protocol_settings(*named, base);
  throw ConfigError("", 0, "protocols", "unknown protocol '" + std::string(name) + "'");
}

std::string ensemble_spec_toml(const EnsembleSpec& spec) {
  std::string protocols, custom;
  for (const std::string& p : spec.protocols)
    protocols += (protocols.empty() ? "" : ", ") + toml_string(p);
  for (const CustomProtocol& c : spec.custom) custom += custom_toml(c);
  return fmt::format(
      "# unjam ensemble: K piles x protocols (see ARCHITECTURE.md, ensembles)\n"
      "base = {}         # run preset name or run configuration file\n"
      "piles = {}             # K, number of piles\n"
      "master_seed = {}       # pile k is deposited with seed mix_seed(master_seed, k)\n"
      "protocols = [{}]\n{}",
      toml_string(spec.base), spec.piles, spec.master_seed, protocols, custom);
}

RunConfig ensemble_base_config(const EnsembleSpec& spec) {
  if (const auto text = preset_toml(spec.base)) return parse_config(*text, "preset " + spec.base);
  return load_config(spec.base);
}

}  // namespace unjam

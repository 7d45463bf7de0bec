// The paper's protocols, by the names an ensemble file uses (Deboeuf et al. 2005, Figs. 2-4):
// written once here; `unjam columns --json` prints them for python/unjam.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "protocol.hpp"

namespace unjam {

struct StandardProtocol {
  std::string_view name;  // e.g. "relax11"
  ProtocolPreset preset;  // tilt, cycle, relax; custom for large_cycle
  double angle_deg;       // cycle, large_cycle: θ_rev; relax: θ_stop; tilt: 0 [°]
};

// tilt; cycle10 and cycle18 (two cycles, θ_rev = 10°, 18°); large_cycle (0 → 18° → −18° →
// avalanche, Fig. 3b); relax03, relax11, relax16, relax18, relax20 (Fig. 4), in this order.
std::span<const StandardProtocol> standard_protocols();
// Their names, in that order: the protocols of an ensemble file that names none.
std::vector<std::string> standard_protocol_names();
// The entry named `name`; nullptr when there is none.
const StandardProtocol* find_standard_protocol(std::string_view name);
// The settings of `protocol`, keeping the rate, hold length and limits of `base`.
ProtocolSettings standard_protocol_settings(const StandardProtocol& protocol,
                                            const ProtocolSettings& base);

// A protocol by its name in an ensemble file: the catalogue's, or one of the same families at
// other angles (the angle as written, "05" = 5°, "7.5" = 7.5°):
//   tilt
//   cycle<θ_rev>[x<cycles>]       cycle14 = two cycles at θ_rev = 14°; cycle7.5x3 = three
//   relax<θ_stop>[h<steps>]       relax05 = rotate to 5°, hold the base's hold_steps;
//                                 relax11h50000 = hold 50000 steps
//   large_cycle[<θ_rev>]          large_cycle = 0 -> 18° -> -18° -> avalanche; large_cycle12
struct NamedProtocol {
  ProtocolPreset preset = ProtocolPreset::tilt;  // tilt, cycle, relax; custom for large_cycle
  double angle_deg = 0;                          // cycle, large_cycle: θ_rev; relax: θ_stop [°]
  int cycles = 2;                                // cycle: number of cycles
  std::int64_t hold_steps = -1;                  // relax: steps held; -1 = the base's [steps]
};
// nullopt when `name` is none of these, or its angle is outside (0, 90)° or its count < 1.
std::optional<NamedProtocol> parse_protocol_name(std::string_view name);
// The settings of a named protocol, keeping the rate and limits of `base`.
ProtocolSettings named_protocol_settings(const NamedProtocol& protocol,
                                         const ProtocolSettings& base);
// The forms of parse_protocol_name, for messages: "tilt, cycle<deg>[x<n>], ...".
std::string_view protocol_name_forms();

}  // namespace unjam

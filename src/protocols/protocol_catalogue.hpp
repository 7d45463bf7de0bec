// The paper's protocols, by the names an ensemble file uses (Deboeuf et al. 2005, Figs. 2-4):
// written once here; `unjam columns --json` prints them for python/unjam.
#pragma once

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
// Their names, in that order.
std::vector<std::string> standard_protocol_names();
// The entry named `name`; nullptr when there is none.
const StandardProtocol* find_standard_protocol(std::string_view name);
// The settings of `protocol`, keeping the rate, hold length and limits of `base`.
ProtocolSettings standard_protocol_settings(const StandardProtocol& protocol,
                                            const ProtocolSettings& base);

}  // namespace unjam

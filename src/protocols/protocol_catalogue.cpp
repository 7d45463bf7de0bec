#include "protocol_catalogue.hpp"

#include <algorithm>
#include <array>

namespace unjam {
namespace {

constexpr std::array<StandardProtocol, 9> kCatalogue{{
    {"tilt", ProtocolPreset::tilt, 0.0},
    {"cycle10", ProtocolPreset::cycle, 10.0},
    {"cycle18", ProtocolPreset::cycle, 18.0},
    {"large_cycle", ProtocolPreset::custom, 18.0},
    {"relax03", ProtocolPreset::relax, 3.0},
    {"relax11", ProtocolPreset::relax, 11.0},
    {"relax16", ProtocolPreset::relax, 16.0},
    {"relax18", ProtocolPreset::relax, 18.0},
    {"relax20", ProtocolPreset::relax, 20.0},
}};

}  // namespace

std::span<const StandardProtocol> standard_protocols() {
  return kCatalogue;
}

std::vector<std::string> standard_protocol_names() {
  std::vector<std::string> names;
  for (const StandardProtocol& p : kCatalogue) names.emplace_back(p.name);
  return names;
}

const StandardProtocol* find_standard_protocol(std::string_view name) {
  const auto it = std::find_if(kCatalogue.begin(), kCatalogue.end(),
                               [name](const StandardProtocol& p) { return p.name == name; });
  return it == kCatalogue.end() ? nullptr : &*it;
}

ProtocolSettings standard_protocol_settings(const StandardProtocol& protocol,
                                            const ProtocolSettings& base) {
  ProtocolSettings p = base;
  p.preset = protocol.preset;
  p.final_avalanche = false;
  switch (protocol.preset) {
    case ProtocolPreset::cycle:
      p.theta_rev = protocol.angle_deg;
      p.cycles = 2;
      break;
    case ProtocolPreset::relax:
      p.theta_stop = protocol.angle_deg;
      break;
    case ProtocolPreset::custom: {  // Fig. 3b: 0 → θ_rev → −θ_rev → avalanche
      const double rate = base.rate_deg_per_step;
      p.segments = {{SegmentKind::rotate, protocol.angle_deg, rate, 0},
                    {SegmentKind::rotate, -protocol.angle_deg, rate, 0},
                    {SegmentKind::avalanche, base.theta_max, rate, 0}};
      break;
    }
    default:
      break;
  }
  return p;
}

}  // namespace unjam

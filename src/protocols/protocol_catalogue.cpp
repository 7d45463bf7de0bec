#include "protocol_catalogue.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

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

namespace {

// A positive decimal number at the start of `text` ("14", "05", "7.5"; no sign, no exponent);
// the rest of the text in `rest`.
std::optional<double> leading_number(std::string_view text, std::string_view& rest) {
  std::size_t n = 0;
  while (n < text.size() && (std::isdigit(static_cast<unsigned char>(text[n])) || text[n] == '.'))
    ++n;
  if (n == 0) return std::nullopt;
  double value = 0;
  const auto r = std::from_chars(text.data(), text.data() + n, value);
  if (r.ec != std::errc() || r.ptr != text.data() + n) return std::nullopt;
  rest = text.substr(n);
  return value;
}

// A count after `tag` ("x3", "h50000"), at least 1; the whole of `text` must be it.
std::optional<std::int64_t> count_after(std::string_view text, char tag) {
  if (text.size() < 2 || text[0] != tag) return std::nullopt;
  std::int64_t value = 0;
  const auto r = std::from_chars(text.data() + 1, text.data() + text.size(), value);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || value < 1) return std::nullopt;
  return value;
}

bool inside_open_quadrant(double angle) {
  return angle > 0 && angle < 90;
}

}  // namespace

std::optional<NamedProtocol> parse_protocol_name(std::string_view name) {
  if (name == "tilt") return NamedProtocol{};
  std::string_view rest;
  if (name == "large_cycle") return NamedProtocol{ProtocolPreset::custom, 18.0};
  if (name.starts_with("large_cycle")) {
    const auto angle = leading_number(name.substr(11), rest);
    if (!angle || !rest.empty() || !inside_open_quadrant(*angle)) return std::nullopt;
    return NamedProtocol{ProtocolPreset::custom, *angle};
  }
  if (name.starts_with("cycle")) {
    const auto angle = leading_number(name.substr(5), rest);
    if (!angle || !inside_open_quadrant(*angle)) return std::nullopt;
    NamedProtocol p{ProtocolPreset::cycle, *angle};
    if (rest.empty()) return p;
    const auto cycles = count_after(rest, 'x');
    if (!cycles || *cycles > 1000000) return std::nullopt;
    p.cycles = static_cast<int>(*cycles);
    return p;
  }
  if (name.starts_with("relax")) {
    const auto angle = leading_number(name.substr(5), rest);
    if (!angle || !inside_open_quadrant(*angle)) return std::nullopt;
    NamedProtocol p{ProtocolPreset::relax, *angle};
    if (rest.empty()) return p;
    const auto steps = count_after(rest, 'h');
    if (!steps) return std::nullopt;
    p.hold_steps = *steps;
    return p;
  }
  return std::nullopt;
}

ProtocolSettings named_protocol_settings(const NamedProtocol& protocol,
                                         const ProtocolSettings& base) {
  ProtocolSettings p = standard_protocol_settings({"", protocol.preset, protocol.angle_deg}, base);
  if (protocol.preset == ProtocolPreset::cycle) p.cycles = protocol.cycles;
  if (protocol.preset == ProtocolPreset::relax && protocol.hold_steps > 0)
    p.hold_steps = protocol.hold_steps;
  return p;
}

std::string_view protocol_name_forms() {
  return "tilt, cycle<deg>[x<cycles>], relax<deg>[h<steps>], large_cycle[<deg>]";
}

}  // namespace unjam

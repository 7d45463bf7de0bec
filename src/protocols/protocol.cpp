#include "protocol.hpp"

namespace unjam {
namespace {
Segment rotate(double target, double rate) {
  return {SegmentKind::rotate, target, rate, 0};
}
}  // namespace

std::vector<Segment> build_segments(const ProtocolSettings& s) {
  const double rate = s.rate_deg_per_step;
  const Segment avalanche{SegmentKind::avalanche, s.theta_max, rate, 0};
  switch (s.preset) {
    case ProtocolPreset::deposit:
      return {};  // the pile's own settling only
    case ProtocolPreset::tilt:
      return {avalanche};
    case ProtocolPreset::relax:
      return {rotate(s.theta_stop, rate), {SegmentKind::hold, 0.0, 0.0, s.hold_steps}};
    case ProtocolPreset::custom:
      return s.segments;
    case ProtocolPreset::cycle:
      break;
  }
  // 0 → θ_rev, then each cycle θ_rev → −θ_rev → θ_rev (Fig. 2).
  std::vector<Segment> segments{rotate(s.theta_rev, rate)};
  for (int c = 0; c < s.cycles; ++c) {
    segments.push_back(rotate(-s.theta_rev, rate));
    segments.push_back(rotate(s.theta_rev, rate));
  }
  // Fig. 3b: from −θ_rev, load towards the avalanche.
  if (s.final_avalanche) {
    segments.push_back(rotate(-s.theta_rev, rate));
    segments.push_back(avalanche);
  }
  return segments;
}

}  // namespace unjam

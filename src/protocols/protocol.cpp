#include "protocol.hpp"

#include <stdexcept>

namespace unjam {
namespace {
Segment rotate(double target, double rate) {
  return {SegmentKind::rotate, target, rate, 0};
}
}  // namespace

std::vector<Segment> build_segments(const ProtocolSettings& s) {
  const double rate = s.rate_deg_per_step;
  if (s.preset == "deposit") return {};  // the pile's own settling only
  const Segment avalanche{SegmentKind::avalanche, s.theta_max, rate, 0};
  if (s.preset == "tilt") return {avalanche};
  if (s.preset == "relax")
    return {rotate(s.theta_stop, rate), {SegmentKind::hold, 0.0, 0.0, s.hold_steps}};
  if (s.preset == "custom") return s.segments;
  if (s.preset != "cycle") throw std::invalid_argument("unknown protocol preset: " + s.preset);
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

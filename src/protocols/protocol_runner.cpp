#include "protocol_runner.hpp"

#include <algorithm>
#include <cmath>

#include "energy.hpp"
#include "surface.hpp"

namespace unjam {

std::string_view onset_rule_name(OnsetRule rule) {
  switch (rule) {
    case OnsetRule::none:
      return "none";
    case OnsetRule::energy:
      return "energy";
    case OnsetRule::displacement:
      return "displacement";
  }
  return "?";
}

ProtocolRunner::ProtocolRunner(std::vector<Segment> segments, DetectorSettings detector,
                               MeasureSettings measure)
    : segments_(std::move(segments)), detector_(detector), measure_(measure) {
  state_.done = segments_.empty();
}

bool ProtocolRunner::prepare_step(World& world) {
  while (!state_.done) {
    if (state_.segment_step < 0) begin_segment(world);
    const Segment& seg = segments_[state_.segment];
    if (!segment_over(seg, world)) {
      state_.previous_tilt_deg = world.tilt_deg;
      world.tilt_deg = next_angle(seg, world);
      ++state_.segment_step;
      return true;
    }
    end_segment();
  }
  return false;
}

void ProtocolRunner::after_step(const World& world) {
  if (state_.done || state_.segment_step < 0) return;
  const Segment& seg = segments_[state_.segment];
  if (energy_unit_ == 0.0) energy_unit_ = grain_energy_unit(world.disks, world.gravity);
  const double ek = kinetic_energy_in_unit(world.disks, energy_unit_);
  if (seg.kind == SegmentKind::settle) {
    state_.calm_steps = ek < detector_.settle_energy ? state_.calm_steps + 1 : 0;
    state_.at_rest = state_.calm_steps >= detector_.settle_steps;
  }
  if (seg.kind == SegmentKind::avalanche) watch_avalanche(world, ek);
  state_.ek_previous = ek;
}

SampleLabels ProtocolRunner::labels(const World& world) const {
  const int segment = std::min(state_.segment, static_cast<int>(segments_.size()) - 1);
  const SegmentKind kind = segments_.empty() ? SegmentKind::hold : segments_[segment].kind;
  Branch branch = Branch::hold;
  const bool rotating =
      kind == SegmentKind::rotate || (kind == SegmentKind::avalanche && !state_.avalanching);
  if (rotating && !state_.done && state_.segment_step > 0) {
    // Loading while |θ_g| grows; a step across 0 that keeps |θ_g| moves away from 0: loading.
    const double now = std::abs(world.tilt_deg), before = std::abs(state_.previous_tilt_deg);
    const bool loading =
        now > before || (now == before && world.tilt_deg != state_.previous_tilt_deg);
    branch = loading ? Branch::loading : Branch::unloading;
  }
  // The first loading is cycle 0; each later pair of reversals starts a new cycle.
  return {segment, branch, (state_.reversals + 1) / 2};
}

void ProtocolRunner::begin_segment(const World& world) {
  state_.segment_step = 0;
  state_.segment_start_deg = world.tilt_deg;
  state_.avalanching = false;
  state_.at_rest = false;
  state_.calm_steps = 0;
  const Segment& seg = segments_[state_.segment];
  int direction = 0;
  if (seg.kind == SegmentKind::rotate && seg.target_deg != world.tilt_deg)
    direction = seg.target_deg > world.tilt_deg ? 1 : -1;
  if (seg.kind == SegmentKind::avalanche) direction = 1;
  if (direction != 0) {
    if (state_.last_direction != 0 && direction != state_.last_direction) ++state_.reversals;
    state_.last_direction = direction;
  }
  mark_surface(world);
}

// The surface grains and their positions: the reference of the displacement criterion.
void ProtocolRunner::mark_surface(const World& world) {
  const FreeSurface surface = free_surface(world.disks, world.box, measure_);
  state_.surface_disks.clear();
  state_.surface_x0.clear();
  state_.surface_y0.clear();
  for (std::int32_t i : surface.top_disk) {
    if (i < 0) continue;
    state_.surface_disks.push_back(i);
    state_.surface_x0.push_back(world.disks.x[i]);
    state_.surface_y0.push_back(world.disks.y[i]);
  }
}

void ProtocolRunner::end_segment() {
  ++state_.segment;
  state_.segment_step = -1;
  if (state_.segment >= static_cast<int>(segments_.size())) state_.done = true;
}

bool ProtocolRunner::segment_over(const Segment& seg, const World& world) const {
  switch (seg.kind) {
    case SegmentKind::rotate:
      return world.tilt_deg == seg.target_deg;
    case SegmentKind::hold:
      return state_.segment_step >= seg.steps;
    case SegmentKind::settle:
      return state_.at_rest || (seg.steps > 0 && state_.segment_step >= seg.steps);
    case SegmentKind::avalanche:
      // No onset up to the give-up angle (if any): θ_a and θ_r stay undefined (NaN).
      return state_.at_rest ||
             (!state_.avalanching && seg.target_deg > 0 && world.tilt_deg >= seg.target_deg);
  }
  return true;
}

// θ_g for the next step. A rotation's angle after k steps is computed from k, not accumulated,
// so every pile follows exactly the same θ_g(t) and the last step lands on the target.
double ProtocolRunner::next_angle(const Segment& seg, const World& world) const {
  const double k = static_cast<double>(state_.segment_step + 1);
  const double start = state_.segment_start_deg;
  if (seg.kind == SegmentKind::rotate) {
    const double span = seg.target_deg - start, travelled = seg.rate_deg_per_step * k;
    return std::abs(span) <= travelled ? seg.target_deg : start + std::copysign(travelled, span);
  }
  if (seg.kind == SegmentKind::avalanche && !state_.avalanching)
    return start + seg.rate_deg_per_step * k;
  return world.tilt_deg;
}

// Onset (SPEC §4): E_k above the threshold and still rising, or the median surface grain moved
// by more than avalanche_displacement·d̄ within avalanche_window steps (SPEC: since the segment
// began; but over a slow loading to 15° the whole surface creeps by more than d̄, so the
// reference positions are renewed every window). Rest: E_k below rest_energy; θ_r is the slope
// then. An event that lowers the slope by less than avalanche_min_drop is a rearrangement, not
// the avalanche: the rotation goes on from where it stopped (4000-disk piles have surface flows
// of 0.2–0.3° before the avalanche proper).
void ProtocolRunner::watch_avalanche(const World& world, double ek) {
  const double slope = world.tilt_deg - free_surface(world.disks, world.box, measure_).slope_deg;
  if (!state_.avalanching) {
    if (state_.segment_step % detector_.avalanche_window == 0) mark_surface(world);
    const bool energetic = ek > detector_.avalanche_energy && ek > state_.ek_previous;
    if (energetic || surface_moved(world)) {
      state_.avalanching = true;
      state_.theta_a = world.tilt_deg;
      state_.onset_step = world.step;
      state_.onset_slope = slope;
      state_.onset_rule = energetic ? OnsetRule::energy : OnsetRule::displacement;
      state_.onset_ek = ek;
    }
    return;
  }
  if (ek >= detector_.rest_energy) return;
  if (state_.onset_slope - slope >= detector_.avalanche_min_drop) {
    state_.at_rest = true;
    state_.theta_r = slope;
    return;
  }
  // A rearrangement: resume the rotation at the current angle.
  ++state_.rearrangements;
  state_.avalanching = false;
  state_.segment_step = 0;
  state_.segment_start_deg = world.tilt_deg;
  state_.theta_a = std::numeric_limits<double>::quiet_NaN();
  state_.onset_rule = OnsetRule::none;
  state_.onset_ek = std::numeric_limits<double>::quiet_NaN();
  mark_surface(world);
}

// The median, not the mean of SPEC §4: one grain rolling down the free surface to the wall moves
// the mean by L / (bins) ≈ d̄ on its own (seen on 4000-disk piles at 15°, far from the
// avalanche); the median moves only when most of the surface does.
bool ProtocolRunner::surface_moved(const World& world) const {
  const std::size_t n = state_.surface_disks.size();
  if (n == 0) return false;
  std::vector<double> moved(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t i = state_.surface_disks[k];
    moved[k] = std::hypot(world.disks.x[i] - state_.surface_x0[k],
                          world.disks.y[i] - state_.surface_y0[k]);
  }
  std::nth_element(moved.begin(), moved.begin() + n / 2, moved.end());
  return moved[n / 2] > detector_.avalanche_displacement * world.disks.mean_diameter();
}

}  // namespace unjam

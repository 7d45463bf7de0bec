#include "run_events.hpp"

#include <fmt/format.h>

#include "run_files.hpp"

namespace unjam {
namespace {

std::string describe(const Segment& s) {
  switch (s.kind) {
    case SegmentKind::rotate:
      return fmt::format("rotate to {:+g}° at {:g}°/step", s.target_deg, s.rate_deg_per_step);
    case SegmentKind::hold:
      return fmt::format("hold for {} steps", s.steps);
    case SegmentKind::avalanche:
      return fmt::format("rotate at {:g}°/step to the avalanche (give up at {:g}°)",
                         s.rate_deg_per_step, s.target_deg);
    case SegmentKind::settle:
      return s.friction < 0 ? "settle (deposition)"
                            : fmt::format("settle (deposition), the fall at mu = {:g}", s.friction);
  }
  return "?";
}

}  // namespace

ProtocolMarks protocol_marks(const ProtocolState& s) {
  return {s.segment, s.segment_step >= 0, s.avalanching, s.at_rest, s.done, s.rearrangements};
}

void RunEvents::before_step(const ProtocolMarks& before, const ProtocolRunner& runner,
                            const World& world) {
  const ProtocolState& now = runner.state();
  if (now.segment == before.segment && (before.begun || now.segment_step < 0)) return;
  if (before.begun && before.segment < now.segment) segment_ended(before, runner, world);
  if (!now.done) segment_began(runner, world);
}

void RunEvents::after_step(const ProtocolMarks& before, const ProtocolRunner& runner,
                           const World& world) {
  const ProtocolState& now = runner.state();
  if (!before.avalanching && now.avalanching) onset(runner, world);
  if (now.rearrangements > before.rearrangements)
    log_->info("rearrangement at step {} (θg {:.4f}°): slope drop below {:g}°, rotation resumes",
               world.step, world.tilt_deg, config_.detector.avalanche_min_drop);
  const bool in_avalanche =
      !now.done && runner.segments()[now.segment].kind == SegmentKind::avalanche;
  if (in_avalanche && !before.at_rest && now.at_rest && now.segment == before.segment)
    log_->info("rest at step {} (θg {:.4f}°): θ_r = {:.4f}° (θ_a = {:.4f}°)", world.step,
               world.tilt_deg, now.theta_r, now.theta_a);
}

void RunEvents::segment_began(const ProtocolRunner& runner, const World& world) {
  const int k = runner.state().segment;
  log_->info("segment {}/{} begins at step {} (θg {:.4f}°): {}", k + 1, runner.segments().size(),
             world.step, world.tilt_deg, describe(runner.segments()[k]));
}

void RunEvents::segment_ended(const ProtocolMarks& before, const ProtocolRunner& runner,
                              const World& world) {
  const Segment& seg = runner.segments()[before.segment];
  if (seg.kind == SegmentKind::settle) {
    const PileFigures f = pile_figures(world, config_);
    log_->info("deposition {} at step {}: C = {:.4f}, Z = {:.3f}, thickness = {:.2f} d",
               before.at_rest ? "settled" : "stopped at its step cap (not at rest)", world.step,
               f.solid_fraction, f.coordination, f.thickness);
  }
  if (seg.kind == SegmentKind::avalanche && !before.at_rest)
    log_->warn("no avalanche up to θg = {:g}° (theta_max): θ_a, θ_r undefined", seg.target_deg);
}

// The rule that fired, as the detector recorded it.
void RunEvents::onset(const ProtocolRunner& runner, const World& world) {
  const ProtocolState& s = runner.state();
  const DetectorSettings& d = config_.detector;
  const std::string rule = s.onset_rule == OnsetRule::energy
                               ? fmt::format("E_k > avalanche_energy = {:g}", d.avalanche_energy)
                               : fmt::format("median surface displacement > {:g} d within {} steps",
                                             d.avalanche_displacement, d.avalanche_window);
  log_->info("avalanche onset at step {}: θ_a = {:.4f}°, rule: {}, E_k = {:.6g} m g d", world.step,
             s.theta_a, rule, s.onset_ek);
}

}  // namespace unjam

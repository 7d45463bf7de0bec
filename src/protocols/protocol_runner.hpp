// Drives a pile through the segments of a protocol, one step at a time: sets θ_g before each
// step, watches the avalanche and rest detectors after it (SPEC §4), and labels every sample
// with its segment, branch and cycle. Its whole state is a plain struct, saved in checkpoints.
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "measure_settings.hpp"
#include "protocol.hpp"
#include "world.hpp"

namespace unjam {

// The rule of SPEC §4 that found the avalanche onset: E_k above avalanche_energy and rising
// (energy, which wins when both hold at the same step), or the median surface grain moving by
// avalanche_displacement·d̄ within avalanche_window steps (displacement).
enum class OnsetRule : std::uint8_t { none, energy, displacement };
std::string_view onset_rule_name(OnsetRule rule);  // "none", "energy", "displacement"

struct ProtocolState {
  int segment = 0;                 // index of the current segment
  std::int64_t segment_step = -1;  // steps taken in it; −1 until it has begun
  double segment_start_deg = 0.0;  // θ_g when it began
  double previous_tilt_deg = 0.0;  // θ_g before the last step
  int reversals = 0;               // changes of rotation direction so far
  int last_direction = 0;          // sign of the last rotation, 0 before any
  bool avalanching = false;        // onset seen in the current avalanche segment
  bool at_rest = false;            // the current avalanche or settle segment has come to rest
  std::int64_t calm_steps = 0;     // consecutive steps below the settle threshold
  double ek_previous = 0.0;        // E_k per grain at the previous step
  double theta_a = std::numeric_limits<double>::quiet_NaN();   // avalanche angle [°]
  double theta_r = std::numeric_limits<double>::quiet_NaN();   // repose angle [°]
  std::int64_t onset_step = -1;                                // world step of the avalanche onset
  double onset_slope = 0.0;                                    // pile slope θ at the onset [°]
  OnsetRule onset_rule = OnsetRule::none;                      // the rule that fired
  double onset_ek = std::numeric_limits<double>::quiet_NaN();  // E_k at the onset [m̄ |g| d̄]
  int rearrangements = 0;                   // events with a slope drop below avalanche_min_drop
  std::vector<std::int32_t> surface_disks;  // surface grains at the start of the window
  std::vector<double> surface_x0, surface_y0;
  bool done = false;
};

struct SampleLabels {
  int segment;
  Branch branch;
  int cycle;
};

class ProtocolRunner {
 public:
  ProtocolRunner(std::vector<Segment> segments, DetectorSettings detector, MeasureSettings measure);

  // Sets world.tilt_deg for the next step. Returns false once the protocol is finished.
  bool prepare_step(World& world);
  // Updates the detectors from the state after the step.
  void after_step(const World& world);

  SampleLabels labels(const World& world) const;
  bool finished() const { return state_.done; }
  // The current segment has begun and is over with the state `world` (the next prepare_step
  // ends it).
  bool segment_over(const World& world) const {
    return !state_.done && state_.segment_step >= 0 &&
           segment_over(segments_[state_.segment], world);
  }
  const ProtocolState& state() const { return state_; }
  void restore(const ProtocolState& state) { state_ = state; }
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  void begin_segment(const World& world);
  void mark_surface(const World& world);
  void end_segment();
  bool segment_over(const Segment& seg, const World& world) const;
  double next_angle(const Segment& seg, const World& world) const;
  void watch_avalanche(const World& world, double ek);
  bool surface_moved(const World& world) const;

  std::vector<Segment> segments_;
  DetectorSettings detector_;
  MeasureSettings measure_;
  ProtocolState state_;
  double energy_unit_ = 0.0;  // m̄ g d̄ of the world's disks, computed at the first step
};

}  // namespace unjam

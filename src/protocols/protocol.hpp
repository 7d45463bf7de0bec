// Protocols (SPEC §4): lists of segments applied to a pile, one step at a time.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace unjam {

enum class SegmentKind {
  rotate,     // θ_g to target_deg at rate_deg_per_step (the sign follows the direction)
  hold,       // θ_g fixed for `steps` steps (relaxation)
  avalanche,  // rotate at rate_deg_per_step until avalanche onset, then hold until rest;
              // target_deg > 0 is the angle where the search gives up (theta_max)
  settle,     // θ_g fixed until rest (deposition), at most `steps` steps
};

struct Segment {
  SegmentKind kind = SegmentKind::hold;
  double target_deg = 0.0;         // rotate: target θ_g; avalanche: give-up angle [°]
  double rate_deg_per_step = 0.0;  // rotate, avalanche: |dθ_g| per step [°], > 0
  std::int64_t steps = 0;          // hold: duration; settle: cap [steps]
  double friction = -1;            // settle: μ of every contact during it; < 0: the law's
};

// Branch of a sample row: loading when |θ_g| increases, unloading when it decreases.
enum class Branch : int { hold = 0, loading = 1, unloading = -1 };

// What a run does to its pile after any settling (protocol.preset).
enum class ProtocolPreset {
  tilt,     // 0 → avalanche → rest
  cycle,    // 0 → θ_rev → −θ_rev → θ_rev …, `cycles` times
  relax,    // rotate to θ_stop, then hold
  custom,   // the segments given
  deposit,  // nothing: the pile's own settling only
};

// The preset's name in configuration files and summaries.
constexpr std::string_view preset_name(ProtocolPreset preset) {
  switch (preset) {
    case ProtocolPreset::tilt:
      return "tilt";
    case ProtocolPreset::cycle:
      return "cycle";
    case ProtocolPreset::relax:
      return "relax";
    case ProtocolPreset::custom:
      return "custom";
    case ProtocolPreset::deposit:
      return "deposit";
  }
  return "?";
}

struct ProtocolSettings {
  ProtocolPreset preset = ProtocolPreset::cycle;
  double rate_deg_per_step = 0.001;  // tilt rate [°/step]
  double theta_rev = 18.0;           // cycle: reversal angle θ_rev [°]
  int cycles = 2;                    // cycle: number of cycles
  bool final_avalanche = false;      // cycle: end with a rotation to the avalanche (Fig. 3b)
  double theta_stop = 11.0;          // relax: angle where the rotation stops [°]
  std::int64_t hold_steps = 20000;   // relax: steps held at θ_stop
  double theta_max = 60.0;           // avalanche: give up the search beyond this θ_g [°]
  std::vector<Segment> segments;     // custom: the segments themselves
};

// Thresholds of the avalanche and rest detectors (SPEC §4); energies per grain / (m̄ g d̄).
struct DetectorSettings {
  double avalanche_energy = 1e-2;        // onset: E_k above this and still rising
  double avalanche_displacement = 1.0;   // or median surface-grain displacement above this [d̄]
  std::int64_t avalanche_window = 1000;  // ... within this many steps
  double avalanche_min_drop = 1.0;       // slope drop onset → rest that makes an avalanche [°]
  double rest_energy = 1e-6;             // rest after an avalanche: E_k below this
  double settle_energy = 1e-8;           // rest of a deposition: E_k below this ...
  std::int64_t settle_steps = 1000;      // ... for this many consecutive steps
};

// The segments of a preset: tilt = [avalanche]; cycle = 0 → θ_rev → −θ_rev → θ_rev … (n cycles,
// optional final avalanche); relax = [rotate to θ_stop, hold]; custom = settings.segments.
std::vector<Segment> build_segments(const ProtocolSettings& settings);

}  // namespace unjam

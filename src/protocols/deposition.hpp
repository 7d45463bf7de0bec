// Pile preparation (SPEC §3): disks placed at random without overlap in a tall column above the
// box, at rest, from a seed; the fall and settling are the `settle` segments of a protocol, at
// the contact law's μ or first at a friction of the fall's own.
#pragma once

#include <cstdint>
#include <vector>

#include "protocol.hpp"
#include "world.hpp"

namespace unjam {

struct DepositionSettings {
  int disks = 4000;                 // N
  double d_min = 2e-3;              // smallest diameter [m]
  double d_max = 3e-3;              // largest diameter [m]; d uniform in [d_min, d_max]
  double density = 2600;            // ρ [kg/m³]
  double box_length = 120;          // L [mean diameters]
  double column_fraction = 0.35;    // solid fraction of the loose column the disks start in
  std::uint64_t seed = 0;           // seed of the placement
  std::int64_t max_steps = 400000;  // cap of the settling [steps]
  double fall_friction = -1;  // μ of the fall, grain–grain and grain–wall; < 0: the law's
};

// The disks at rest in a column of width L above the floor, placed by seeded random sequential
// addition; disks are numbered from the bottom up. θ_g = 0, no contacts.
World place_disks(const DepositionSettings& settings);

// The settle segments of a deposition with the contact law `law`: one at the law's μ; with a
// fall friction that differs from the law's μ, the fall at that friction, then a second settling
// at the law's μ, each capped at max_steps.
std::vector<Segment> deposition_segments(const DepositionSettings& settings, const ContactLaw& law);

// The contact law during segment `segment`: `law` with the segment's friction, if it has one.
ContactLaw segment_law(const Segment& segment, const ContactLaw& law);

}  // namespace unjam

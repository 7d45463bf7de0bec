// Pile preparation (SPEC §3): disks placed at random without overlap in a tall column above the
// box, at rest, from a seed; the fall and settling is the `settle` segment of a protocol.
#pragma once

#include <cstdint>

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
};

// The disks at rest in a column of width L above the floor, placed by seeded random sequential
// addition; disks are numbered from the bottom up. θ_g = 0, no contacts.
World place_disks(const DepositionSettings& settings);

}  // namespace unjam

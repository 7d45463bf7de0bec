// Critical contacts (SPEC §5.1): a contact is critical when its friction is fully mobilised,
// |T| = μN, i.e. its status is slide. ν is the paper's "density of critical contacts".
#pragma once

#include <vector>

#include "world.hpp"

namespace unjam {

// ν = (active grain–grain contacts with status slide) / (active grain–grain contacts) [-];
// 0 when no contact is active.
double critical_fraction(const World& world);

// The same ratio over the active grain–wall contacts [-].
double wall_critical_fraction(const World& world);

// |T| / (μN) of every contact, in the order of world.contacts [-]: 1 for a sliding contact,
// < 1 for a sticking one, 0 for an inactive one (R_n = 0). For snapshots.
std::vector<double> friction_mobilization(const World& world);

}  // namespace unjam

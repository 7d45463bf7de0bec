// Coordination and wall loads (SPEC §5.8). A grain's contacts are its active contacts
// (R_n > 0), grain–grain and grain–wall: a wall contact counts once, for its grain.
#pragma once

#include <array>

#include "box.hpp"
#include "world.hpp"

namespace unjam {

// Z = Σ_p (active contacts of p) / N = (2 n_grain + n_wall) / N [-].
double coordination_number(const World& world);

// Z over the grains that are not rattlers: grains with fewer than 2 active contacts are removed
// and the removal is repeated, since it can leave a neighbour with fewer than 2, until every
// remaining grain has at least 2 contacts with remaining grains or walls; Z is then
// Σ (contacts of a remaining grain among remaining bodies) / (remaining grains) [-]; 0 if none.
double coordination_number_without_rattlers(const World& world);

// Total force the grains exert on each wall, Σ −f_c over its active contacts, in the box frame
// [N/m], indexed by Wall (bottom, left, right). At rest Σ_walls = Σ_p m_p g.
std::array<Vec2, kWallCount> wall_forces(const World& world, double h);

}  // namespace unjam

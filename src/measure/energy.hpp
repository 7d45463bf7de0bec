// Kinetic energy per grain in units of the potential energy of a mean grain raised by one mean
// diameter: E_k = ⟨½mv² + ½Iω²⟩ / (m̄ g d̄) (SPEC §5.7).
#pragma once

#include "disks.hpp"

namespace unjam {

double kinetic_energy_per_grain(const Disks& disks, double gravity);

}  // namespace unjam

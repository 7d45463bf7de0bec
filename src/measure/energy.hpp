// Kinetic energy per grain in units of the potential energy of a mean grain raised by one mean
// diameter: E_k = ⟨½mv² + ½Iω²⟩ / (m̄ g d̄) (SPEC §5.7).
#pragma once

#include "disks.hpp"

namespace unjam {

double kinetic_energy_per_grain(const Disks& disks, double gravity);
// The unit m̄ g d̄ [J/m]: fixed by a run's disks, so a caller that needs E_k every step computes
// it once and passes it to kinetic_energy_in_unit (the same bits as kinetic_energy_per_grain).
double grain_energy_unit(const Disks& disks, double gravity);
double kinetic_energy_in_unit(const Disks& disks, double unit);

}  // namespace unjam

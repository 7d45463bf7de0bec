#include "energy.hpp"

namespace unjam {

double kinetic_energy_per_grain(const Disks& d, double gravity) {
  if (d.size() == 0) return 0.0;
  return kinetic_energy(d) / d.size() / (d.mean_mass() * gravity * d.mean_diameter());
}

}  // namespace unjam

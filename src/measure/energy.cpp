#include "energy.hpp"

namespace unjam {

double kinetic_energy_per_grain(const Disks& d, double gravity) {
  return kinetic_energy_in_unit(d, grain_energy_unit(d, gravity));
}

double grain_energy_unit(const Disks& d, double gravity) {
  return d.mean_mass() * gravity * d.mean_diameter();
}

double kinetic_energy_in_unit(const Disks& d, double unit) {
  return d.size() == 0 ? 0.0 : kinetic_energy(d) / d.size() / unit;
}

}  // namespace unjam

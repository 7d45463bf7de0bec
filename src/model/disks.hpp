// The grains: rigid disks stored as a structure of arrays, one entry per disk.
#pragma once

#include <cstddef>
#include <vector>

#include "vec2.hpp"

namespace unjam {

struct Disks {
  std::vector<double> x, y;    // centre [m], box frame
  std::vector<double> phi;     // rotation angle [rad], counter-clockwise
  std::vector<double> vx, vy;  // centre velocity [m/s]
  std::vector<double> w;       // angular velocity [rad/s], counter-clockwise
  std::vector<double> r;       // radius [m]
  std::vector<double> m;       // mass per unit thickness [kg/m]: m = ρπr²
  std::vector<double> inv_m;   // 1/m
  std::vector<double> inv_i;   // 1/I with I = m r²/2

  std::size_t size() const { return x.size(); }
  // Appends a disk at rest at `centre` with radius `radius` [m] and density `density` [kg/m³].
  void add(Vec2 centre, double radius, double density);
  // Reorders every array by `order` (new index k holds old disk order[k]).
  void permute(const std::vector<std::size_t>& order);

  Vec2 centre(std::size_t i) const { return {x[i], y[i]}; }
  Vec2 velocity(std::size_t i) const { return {vx[i], vy[i]}; }
  double mean_diameter() const;
  double mean_mass() const;
  double min_radius() const;
  double max_radius() const;
};

// E_k = Σ ½ m v² + ½ I ω² [J/m].
double kinetic_energy(const Disks& disks);

}  // namespace unjam

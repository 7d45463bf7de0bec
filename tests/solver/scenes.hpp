// Small scenes for the solver tests, built here so that the solver tests need nothing above the
// solver layer (no protocols): a single disk, a column, a jittered lattice pile.
#pragma once

#include <cmath>
#include <cstdint>

#include "moreau_jean.hpp"
#include "rng.hpp"
#include "world.hpp"

namespace unjam::test {

constexpr double kRho = 2600;   // [kg/m³]
constexpr double kDMin = 2e-3;  // [m]
constexpr double kDMax = 3e-3;  // [m]

// The paper's settings: h = 2e-4 s, θ = 1/2, alert 0.1 r_min, μ for grains and walls, and the
// overlap slop a run derives from the default configuration: 1e-4 d̄ with d̄ = (d_min + d_max)/2.
inline StepSettings paper_settings(double r_min, double mu) {
  StepSettings s;
  s.detection.alert = 0.1 * r_min;
  s.law.overlap_slop = 1e-4 * 0.5 * (kDMin + kDMax);
  s.law.mu_grain = mu;
  s.law.mu_wall = mu;
  return s;
}

// One disk of radius r touching the floor (gap 0) at x, at rest, in a box of length L.
inline World disk_on_floor(double r, double x, double length) {
  World w;
  w.box.length = length;
  w.disks.add({x, r}, r, kRho);
  return w;
}

// n disks with diameters uniform in [kDMin, kDMax] on a square lattice of pitch 1.1 kDMax with
// `cols` columns, each centre jittered in x by up to ±0.04 kDMax: neighbours are at least
// 0.1 kDMax − 0.08 kDMax apart, so nothing overlaps. Numbered row by row from the bottom.
inline World lattice_pile(int n, int cols, std::uint64_t seed) {
  Rng rng(seed);
  const double pitch = 1.1 * kDMax;
  World w;
  w.box.length = cols * pitch;
  for (int i = 0; i < n; ++i) {
    const int row = i / cols, col = i % cols;
    const double jitter = rng.uniform(-0.04, 0.04) * kDMax;
    w.disks.add({(col + 0.5) * pitch + jitter, (row + 0.5) * pitch},
                0.5 * rng.uniform(kDMin, kDMax), kRho);
  }
  return w;
}

// Potential energy of the disks in the tilted gravity field: E_p = −Σ m g·x [J/m].
inline double potential_energy(const World& w) {
  const Vec2 g = w.gravity_vector();
  double e = 0.0;
  for (std::size_t i = 0; i < w.disks.size(); ++i)
    e -= w.disks.m[i] * (g.x * w.disks.x[i] + g.y * w.disks.y[i]);
  return e;
}

}  // namespace unjam::test

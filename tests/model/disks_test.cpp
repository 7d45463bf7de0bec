// Disks against hand computations: mass and inertia of a disk, means, permutation.
#include "disks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "disk_arrays.hpp"

namespace unjam {
namespace {

// A disk of radius 0.5 m and density 4/π kg/m³ has mass ρπr² = 1 kg/m and I = m r²/2 = 1/8.
TEST(Disks, MassAndInertiaOfAUnitDisk) {
  Disks d;
  d.add({1.0, 2.0}, 0.5, 4.0 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(d.m[0], 1.0);
  EXPECT_DOUBLE_EQ(d.inv_m[0], 1.0);
  EXPECT_DOUBLE_EQ(d.inv_i[0], 8.0);
  EXPECT_EQ(d.vx[0], 0.0);
  EXPECT_EQ(d.w[0], 0.0);
}

// Radii 1 and 3 mm: mean diameter 4 mm, r_min 1 mm, r_max 3 mm; masses in the ratio 1 : 9.
TEST(Disks, MeansAndExtremes) {
  Disks d;
  d.add({0, 0}, 1e-3, 2500);
  d.add({1, 0}, 3e-3, 2500);
  EXPECT_DOUBLE_EQ(d.mean_diameter(), 4e-3);
  EXPECT_EQ(d.min_radius(), 1e-3);
  EXPECT_EQ(d.max_radius(), 3e-3);
  EXPECT_DOUBLE_EQ(d.mean_mass(), 0.5 * (1 + 9) * 2500 * std::numbers::pi * 1e-6);
}

// E_k of a disk m = 1 moving at v = (3, 4) and spinning at ω = 2 with I = 1/8:
// ½·1·25 + ½·(1/8)·4 = 12.75.
TEST(Disks, KineticEnergyOfOneDisk) {
  Disks d;
  d.add({0, 0}, 0.5, 4.0 / std::numbers::pi);
  d.vx[0] = 3;
  d.vy[0] = 4;
  d.w[0] = 2;
  EXPECT_DOUBLE_EQ(kinetic_energy(d), 12.75);
}

// permute moves every array listed in kDiskArrays: new disk k is old disk order[k].
TEST(Disks, PermuteMovesEveryArray) {
  Disks d;
  for (int i = 0; i < 3; ++i) d.add({double(i), 10.0 + i}, 1.0 + i, 1.0);
  for (int i = 0; i < 3; ++i) d.w[i] = 100.0 + i;
  const Disks before = d;
  d.permute({2, 0, 1});
  for (const auto& [name, array] : kDiskArrays) {
    EXPECT_EQ((d.*array)[0], (before.*array)[2]) << name;
    EXPECT_EQ((d.*array)[1], (before.*array)[0]) << name;
    EXPECT_EQ((d.*array)[2], (before.*array)[1]) << name;
  }
}

}  // namespace
}  // namespace unjam

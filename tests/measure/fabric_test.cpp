#include "fabric.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "measure_scenes.hpp"
#include "surface.hpp"

namespace unjam {
namespace {

// n disks of diameter d touching along the axis at `deg` clockwise from the vertical, with a
// contact between neighbours.
World line_of_disks(int n, double deg, double d) {
  const Vec2 u{std::sin(deg_to_rad(deg)), std::cos(deg_to_rad(deg))};
  World w;
  w.box.length = 1.0;
  for (int i = 0; i < n; ++i) w.disks.add(Vec2{0.5, 0.5} + (i * d) * u, 0.5 * d, test::kRho);
  for (int i = 0; i + 1 < n; ++i) w.contacts.push_back(test::pair_contact(w, i, i + 1, 1e-6));
  return w;
}

class AlongOneDirection : public testing::TestWithParam<double> {};

// All normals along u: t = u ⊗ u, eigenvalues 1 and 0, so Λ = 2 and Φ is u's angle. Tolerances
// are rounding of sums of a few products of unit vectors (1e-12).
TEST_P(AlongOneDirection, GivesFullAnisotropyAndThatDirection) {
  const double deg = GetParam();
  const World w = line_of_disks(6, deg, 2.5e-3);
  const Tensor2 t = fabric_tensor(w);
  EXPECT_NEAR(t.trace(), 1.0, 1e-12);
  EXPECT_NEAR(fabric_anisotropy(t), 2.0, 1e-12);
  EXPECT_NEAR(fabric_direction(t, {0, 1}), deg, 1e-9);
}

// 90° is the horizontal axis, which the half-open range (−90°, 90°] reports as +90°.
INSTANTIATE_TEST_SUITE_P(Angles, AlongOneDirection, testing::Values(0.0, 30.0, -60.0, 89.0, 90.0));

// The six neighbours of a hexagonal packing: Σ n⊗n over six unit vectors 60° apart is 3 I, so
// t = I/2, trace 1, Λ = 0 for any orientation of the hexagon.
TEST(Fabric, HexagonalNeighboursAreIsotropic) {
  for (double offset : {0.0, 17.0, 45.0}) {
    World w;
    w.box.length = 1.0;
    const double d = 2.5e-3;
    w.disks.add({0.5, 0.5}, 0.5 * d, test::kRho);
    for (int k = 0; k < 6; ++k)
      w.disks.add(Vec2{0.5, 0.5} + d * test::rotate({1, 0}, offset + 60.0 * k), 0.5 * d,
                  test::kRho);
    for (int k = 1; k <= 6; ++k) w.contacts.push_back(test::pair_contact(w, 0, k, 1e-6 * k));
    const Tensor2 t = fabric_tensor(w);
    EXPECT_NEAR(t.trace(), 1.0, 1e-12);
    EXPECT_NEAR(t.xx, 0.5, 1e-12);
    EXPECT_NEAR(t.xy, 0.0, 1e-12);
    EXPECT_NEAR(fabric_anisotropy(t), 0.0, 1e-12);
  }
}

// Inactive contacts (R_n = 0) and wall contacts are not in the fabric: adding horizontal ones
// to a vertical line leaves Λ = 2 and Φ = 0.
TEST(Fabric, CountsActiveGrainContactsOnly) {
  World w = line_of_disks(4, 0.0, 2.5e-3);
  w.disks.add({0.5 + 2.5e-3, 0.5}, 1.25e-3, test::kRho);
  w.contacts.push_back(test::pair_contact(w, 0, 4, 0.0));
  w.contacts.push_back(test::wall_contact(w, Wall::left, 4, 1e-6));
  const Tensor2 t = fabric_tensor(w);
  EXPECT_NEAR(fabric_anisotropy(t), 2.0, 1e-12);
  EXPECT_NEAR(fabric_direction(t, {0, 1}), 0.0, 1e-9);
}

// Φ is measured from n_S: vertical contacts under a surface rising to the right by 5° (n_S
// leaning 5° counter-clockwise, to −x) are 5° clockwise from n_S, Φ = +5°.
TEST(Fabric, DirectionIsMeasuredFromTheSurfaceNormal) {
  const World w = line_of_disks(4, 0.0, 2.5e-3);
  FreeSurface surface;
  surface.slope = std::tan(deg_to_rad(5.0));
  const Vec2 n_s = surface_normal(surface);
  EXPECT_NEAR(n_s.x, -std::sin(deg_to_rad(5.0)), 1e-15);
  EXPECT_NEAR(fabric_direction(fabric_tensor(w), n_s), 5.0, 1e-9);
}

}  // namespace
}  // namespace unjam

#include "coordination.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "contact_geometry.hpp"
#include "measure_scenes.hpp"
#include "static_scenes.hpp"

namespace unjam {
namespace {

constexpr double kD = 2.5e-3;  // [m]

// Four disks in a row on the floor (0–1–2–3), disk 4 on disk 3 and disk 5 on disk 4 only.
// Contacts per grain: 2, 3, 3, 3, 2, 1: Z = (2·5 + 4)/6 = 14/6. Removing rattlers once drops
// disk 5 only; iterating then drops disk 4 (left with one contact), leaving 0–3 with 2, 3, 3, 2:
// Z = 10/4. An inactive contact counts for nothing.
TEST(Coordination, RattlersAreRemovedUntilNoneIsLeft) {
  World w = test::square_lattice(4, 1, kD, 0.0);
  w.disks.add({3.5 * kD, 1.5 * kD}, 0.5 * kD, test::kRho);
  w.disks.add({3.5 * kD, 2.5 * kD}, 0.5 * kD, test::kRho);
  for (int i = 0; i < 4; ++i) w.contacts.push_back(test::wall_contact(w, Wall::bottom, i, 1e-6));
  for (int i = 0; i < 3; ++i) w.contacts.push_back(test::pair_contact(w, i, i + 1, 1e-6));
  w.contacts.push_back(test::pair_contact(w, 3, 4, 1e-6));
  w.contacts.push_back(test::pair_contact(w, 4, 5, 1e-6));
  w.contacts.push_back(test::pair_contact(w, 0, 2, 0.0));  // inactive
  EXPECT_DOUBLE_EQ(coordination_number(w), 14.0 / 6.0);
  EXPECT_DOUBLE_EQ(coordination_number_without_rattlers(w), 10.0 / 4.0);
}

// The rattler-free Z by its definition, written out independently: full passes that each drop
// every grain left with fewer than two contacts, until a pass drops none.
double z_by_repeated_passes(const World& w) {
  std::vector<std::uint8_t> kept(w.disks.size(), 1);
  std::vector<int> degree;
  for (bool dropped = true; dropped;) {
    degree.assign(w.disks.size(), 0);
    for (const Contact& c : w.contacts) {
      const bool wall = is_wall_contact(w, c);
      if (!is_active(c) || !kept[c.b] || (!wall && !kept[c.a])) continue;
      ++degree[c.b];
      if (!wall) ++degree[c.a];
    }
    dropped = false;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (!kept[i] || degree[i] >= 2) continue;
      kept[i] = 0;
      dropped = true;
    }
  }
  long ends = 0, grains = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (!kept[i]) continue;
    ends += degree[i];
    ++grains;
  }
  return grains == 0 ? 0.0 : static_cast<double>(ends) / static_cast<double>(grains);
}

// Sparse random contact graphs (mean degree 1.5–3.5, a third of the grains on the floor, some
// contacts inactive), where peeling goes many grains deep: the 2-core is unique, so the queue
// must keep exactly the grains the repeated passes keep and give the same bits.
TEST(Coordination, PeelingKeepsTheSameGrainsAsRepeatedPasses) {
  std::mt19937_64 gen(7);
  World w = test::square_lattice(20, 10, kD, 0.0);
  const int n = static_cast<int>(w.disks.size());
  int cores = 0;
  for (int graph = 0; graph < 40; ++graph) {
    w.contacts.clear();
    const int pairs = n * (3 + graph % 5) / 4;
    for (int k = 0; k < pairs; ++k) {
      const int a = static_cast<int>(gen() % n), b = static_cast<int>(gen() % n);
      if (a != b) w.contacts.push_back(test::pair_contact(w, a, b, gen() % 5 ? 1e-6 : 0.0));
    }
    for (int i = 0; i < n; i += 3)
      w.contacts.push_back(test::wall_contact(w, Wall::bottom, i, 1e-6));
    const double reference = z_by_repeated_passes(w);
    cores += reference > 0.0;
    EXPECT_EQ(coordination_number_without_rattlers(w), reference) << "graph " << graph;
  }
  EXPECT_GT(cores, 20);  // most graphs keep a non-empty core: the comparison is not 0 = 0
}

// In force balance the walls carry the weight: Σ_walls F = −Σ (forces on grains by walls)
// = Σ_p m_p g (the grain–grain forces cancel). The side walls carry what the construction put
// on them (force on the wall = −force on the disk). Tolerance: rounding of ~0.1 N/m (1e-14).
TEST(WallForces, WallsCarryTheWeightOfAStaticPile) {
  const World w = test::two_layer_pile(12.0, test::kH);
  const auto f = wall_forces(w, test::kH);
  Vec2 weight{};
  for (std::size_t p = 0; p < w.disks.size(); ++p)
    weight = weight + w.disks.m[p] * w.gravity_vector();
  const Vec2 total = f[0] + f[1] + f[2];
  EXPECT_NEAR(total.x, weight.x, 1e-14);
  EXPECT_NEAR(total.y, weight.y, 1e-14);
  // Left wall: normal (1, 0), tangent (0, 1); the disk gets (0.2 m₀ g, 0.01), the wall the
  // opposite.
  EXPECT_NEAR(f[static_cast<int>(Wall::left)].x, -0.2 * w.disks.m[0] * w.gravity, 1e-15);
  EXPECT_NEAR(f[static_cast<int>(Wall::left)].y, -0.01, 1e-15);
  EXPECT_LT(f[static_cast<int>(Wall::bottom)].y, 0.0);  // pushed down
  // Z: the 3 top disks have 2 contacts each, the 4 bottom ones 3 each: 18/7.
  EXPECT_DOUBLE_EQ(coordination_number(w), 18.0 / 7.0);
}

}  // namespace
}  // namespace unjam

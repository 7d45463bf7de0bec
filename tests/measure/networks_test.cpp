#include "networks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "contact_geometry.hpp"
#include "measure_scenes.hpp"

namespace unjam {
namespace {

constexpr double kD = 2.5e-3;  // [m]

// A 20 × 30 lattice under a flat surface (depth = top − y). Normal forces grow with depth as
// F(y) = F0 (1 + 0.1 y/d̄) and alternate between (1 + ½) F and (1 − ½) F from one contact to the
// next. Within a depth bin of 2 d̄, F varies by at most 0.2/1.0 = 20 % while the two groups
// differ by a factor 3, so the local mean lies between them: exactly the (1 + ½) contacts are
// strong. A global mean (≈ 2.5 F0) would instead call the shallow strong ones weak and the
// deep weak ones strong, which the test would catch.
World graded_lattice() {
  const int nx = 20, ny = 30;
  World w = test::square_lattice(nx, ny, kD, 0.0);
  test::add_lattice_contacts(w, nx, ny, 1.0);
  const double top = ny * kD;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    Contact& c = w.contacts[k];
    const double depth = top - contact_point(w, c).y;
    c.rn = 1e-6 * (1 + 0.1 * depth / kD) * (k % 2 == 0 ? 1.5 : 0.5);
    c.rt = 0.1 * c.rn;
  }
  return w;
}

TEST(Networks, StrongContactsExceedTheMeanAtTheirDepth) {
  World w = graded_lattice();
  w.contacts[7].rn = 0.0;  // an inactive contact is in neither network
  w.contacts[7].rt = 0.0;
  const MeasureSettings s;
  const FreeSurface surface = free_surface(w.disks, w.box, s);
  ASSERT_NEAR(surface.slope, 0.0, 1e-12);
  const NetworkSplit split = split_networks(w, surface, s);
  int strong = 0, active = 0;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    if (k == 7) {
      EXPECT_FALSE(split.strong[k] || split.weak[k]);
      continue;
    }
    EXPECT_EQ(split.strong[k], k % 2 == 0) << "contact " << k;
    EXPECT_EQ(split.weak[k], k % 2 == 1) << "contact " << k;
    strong += split.strong[k];
    ++active;
  }
  EXPECT_DOUBLE_EQ(split.strong_fraction, static_cast<double>(strong) / active);
}

// σ is linear in the forces: σ^s + σ^w = σ with the same V. Tolerance: rounding.
TEST(Networks, StrongAndWeakStressesAddUpToTheTotal) {
  const World w = graded_lattice();
  const MeasureSettings s;
  const FreeSurface surface = free_surface(w.disks, w.box, s);
  const NetworkSplit split = split_networks(w, surface, s);
  const double volume = pile_volume(surface, w.box);
  const Vec2 n_s = surface_normal(surface);
  const NetworkObservables all = network_observables(w, test::kH, volume, n_s);
  const NetworkObservables strong = network_observables(w, test::kH, volume, n_s, split.strong);
  const NetworkObservables weak = network_observables(w, test::kH, volume, n_s, split.weak);
  const double scale = all.stress.yy;
  EXPECT_NEAR(strong.stress.xx + weak.stress.xx, all.stress.xx, 1e-12 * scale);
  EXPECT_NEAR(strong.stress.yy + weak.stress.yy, all.stress.yy, 1e-12 * scale);
  EXPECT_NEAR(strong.stress.xy + weak.stress.xy, all.stress.xy, 1e-12 * scale);
  // The strong network carries 3/4 of each depth's load: (1.5)/(1.5 + 0.5) per pair.
  EXPECT_GT(strong.stress.yy, 0.7 * all.stress.yy);
}

void expect_same_bits(const NetworkObservables& a, const NetworkObservables& b) {
  for (auto [x, y] : {std::pair{a.stress.xx, b.stress.xx},
                      {a.stress.xy, b.stress.xy},
                      {a.stress.yx, b.stress.yx},
                      {a.stress.yy, b.stress.yy},
                      {a.fabric.xx, b.fabric.xx},
                      {a.fabric.xy, b.fabric.xy},
                      {a.fabric.yy, b.fabric.yy},
                      {a.surface.ratio, b.surface.ratio},
                      {a.surface.psi_deg, b.surface.psi_deg},
                      {a.anisotropy, b.anisotropy},
                      {a.fabric_deg, b.fabric_deg}})
    EXPECT_EQ(x, y);
}

// The one pass of a sample row gives what network_observables gives for each mask, exactly
// (the same terms summed in the same order). The scene has every kind of contact: strong and
// weak ones, wall contacts (in the stress, not in the fabric), an open one, and one with R_n = 0
// but R_t ≠ 0 (in the whole pile's moment only).
TEST(Networks, OnePassGivesEachNetworkBitForBit) {
  World w = graded_lattice();
  for (int i = 0; i < 20; ++i)
    w.contacts.push_back(test::wall_contact(w, Wall::bottom, i, 3e-6 + 1e-7 * i, 1e-7));
  w.contacts.push_back(test::wall_contact(w, Wall::left, 0, 2e-6));
  w.contacts[7].rn = w.contacts[7].rt = 0.0;
  w.contacts[9].rn = 0.0;
  const MeasureSettings s;
  const FreeSurface surface = free_surface(w.disks, w.box, s);
  const NetworkSplit split = split_networks(w, surface, s);
  const double volume = pile_volume(surface, w.box);
  const Vec2 n_s = surface_normal(surface);
  const PileNetworks one_pass = pile_networks(w, test::kH, volume, n_s, split);
  expect_same_bits(one_pass.all, network_observables(w, test::kH, volume, n_s));
  expect_same_bits(one_pass.strong, network_observables(w, test::kH, volume, n_s, split.strong));
  expect_same_bits(one_pass.weak, network_observables(w, test::kH, volume, n_s, split.weak));
  EXPECT_GT(one_pass.strong.stress.yy, 0.0);  // the networks are not empty
  EXPECT_GT(one_pass.weak.stress.yy, 0.0);
}

}  // namespace
}  // namespace unjam

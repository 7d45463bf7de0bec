#include "networks.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace unjam

// Placement of a pile's disks (SPEC §3): a function of the seed alone, without overlap, inside
// the box, diameters in [d_min, d_max], numbered from the bottom up.
#include "deposition.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "broad_phase.hpp"

namespace unjam {
namespace {

DepositionSettings small(std::uint64_t seed) {
  DepositionSettings s;
  s.disks = 300;
  s.box_length = 20;
  s.seed = seed;
  return s;
}

TEST(PlaceDisks, SameSeedSamePileOtherSeedOtherPile) {
  EXPECT_EQ(state_hash(place_disks(small(7))), state_hash(place_disks(small(7))));
  EXPECT_NE(state_hash(place_disks(small(7))), state_hash(place_disks(small(8))));
}

TEST(PlaceDisks, NoOverlapInsideTheBoxBottomUp) {
  const DepositionSettings s = small(3);
  const World w = place_disks(s);
  const Disks& d = w.disks;
  ASSERT_EQ(d.size(), 300u);
  EXPECT_DOUBLE_EQ(w.box.length, 20 * 0.5 * (s.d_min + s.d_max));
  // Zero alert: any pair found would overlap. The broad phase is tested against brute force.
  BroadPhase bp;
  EXPECT_TRUE(bp.find_pairs(d.x, d.y, d.r, 0.0).empty());
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_GE(2 * d.r[i], s.d_min);
    EXPECT_LE(2 * d.r[i], s.d_max);
    EXPECT_GE(d.x[i] - d.r[i], 0.0);
    EXPECT_LE(d.x[i] + d.r[i], w.box.length);
    EXPECT_GE(d.y[i] - d.r[i], 0.0);
    if (i > 0) {
      EXPECT_LE(d.y[i - 1], d.y[i]);
    }
    EXPECT_EQ(d.vx[i], 0.0);
    // m = ρπr², I = m r²/2 (SPEC §2).
    EXPECT_DOUBLE_EQ(d.m[i], s.density * kPi * d.r[i] * d.r[i]);
    EXPECT_DOUBLE_EQ(d.inv_i[i], 2.0 / (d.m[i] * d.r[i] * d.r[i]));
  }
}

TEST(PlaceDisks, ColumnHoldsTheRequestedFraction) {
  // The column's solid fraction is column_fraction unless placement had to grow the column.
  const DepositionSettings s = small(5);
  const World w = place_disks(s);
  double area = 0, top = 0;
  for (std::size_t i = 0; i < w.disks.size(); ++i) {
    area += kPi * w.disks.r[i] * w.disks.r[i];
    top = std::max(top, w.disks.y[i] + w.disks.r[i]);
  }
  // The topmost disk lies within one diameter of the column's top H = area / (C L).
  const double height = area / (s.column_fraction * w.box.length);
  EXPECT_LE(top, height + 1e-12);
  EXPECT_GT(top, height - s.d_max);
}

}  // namespace
}  // namespace unjam

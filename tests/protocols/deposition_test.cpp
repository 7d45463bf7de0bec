// Placement of a pile's disks (SPEC §3): a function of the seed alone, without overlap, inside
// the box, diameters in [d_min, d_max], numbered from the bottom up; and the settle segments of
// a deposition, with or without a fall friction.
#include "deposition.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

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

// The settle segments follow the rule of deposition.hpp: a fall friction adds a fall at that μ
// before the settling at the law's μ, unless it is the law's μ for both kinds of contact (the
// same pile as without it, bit for bit, since the segments are the same).
TEST(DepositionSegments, AFallFrictionOtherThanTheLawsAddsAFallBeforeTheSettling) {
  DepositionSettings s;
  s.max_steps = 1234;
  ContactLaw law;  // μ = 0.5 grain–grain and grain–wall
  auto kinds_and_frictions = [&] {
    std::vector<std::pair<SegmentKind, double>> list;
    for (const Segment& seg : deposition_segments(s, law)) {
      EXPECT_EQ(seg.steps, 1234);
      list.emplace_back(seg.kind, seg.friction);
    }
    return list;
  };
  using List = std::vector<std::pair<SegmentKind, double>>;
  const List one{{SegmentKind::settle, -1.0}};
  EXPECT_EQ(kinds_and_frictions(), one);  // the default, fall_friction = -1
  s.fall_friction = 0.5;
  EXPECT_EQ(kinds_and_frictions(), one);
  s.fall_friction = 0.0;
  EXPECT_EQ(kinds_and_frictions(), (List{{SegmentKind::settle, 0.0}, {SegmentKind::settle, -1.0}}));
  s.fall_friction = 0.5;
  law.mu_wall = 0.3;  // the walls' μ differs from the fall's: the pile must settle again
  EXPECT_EQ(kinds_and_frictions(), (List{{SegmentKind::settle, 0.5}, {SegmentKind::settle, -1.0}}));
}

TEST(DepositionSegments, ASegmentsFrictionReplacesBothCoefficientsOnly) {
  ContactLaw law;
  law.mu_grain = 0.4;
  law.mu_wall = 0.3;
  law.overlap_recovery = 0.02;
  law.overlap_slop = 1e-7;
  Segment seg{SegmentKind::settle, 0.0, 0.0, 10};
  ContactLaw during = segment_law(seg, law);
  EXPECT_EQ(during.mu_grain, 0.4);
  EXPECT_EQ(during.mu_wall, 0.3);
  seg.friction = 0.0;
  during = segment_law(seg, law);
  EXPECT_EQ(during.mu_grain, 0.0);
  EXPECT_EQ(during.mu_wall, 0.0);
  EXPECT_EQ(during.overlap_recovery, 0.02);
  EXPECT_EQ(during.overlap_slop, 1e-7);
}

}  // namespace
}  // namespace unjam

#include "broad_phase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rng.hpp"

namespace unjam {
namespace {

struct Cloud {
  std::vector<double> x, y, r;
};

// n disks with radii uniform in [r_min, r_max] at uniform random centres in a w × h rectangle;
// overlaps are allowed (the broad phase must not assume a physical configuration).
Cloud random_cloud(int n, double w, double h, double r_min, double r_max, std::uint64_t seed) {
  Rng rng(seed);
  Cloud c;
  for (int i = 0; i < n; ++i) {
    c.x.push_back(rng.uniform(0.0, w));
    c.y.push_back(rng.uniform(0.0, h));
    c.r.push_back(rng.uniform(r_min, r_max));
  }
  return c;
}

// The cell list must return exactly the brute-force list, in the same (i, j) order: the
// reference tests all N(N−1)/2 pairs with the same predicate, so equality is exact.
void expect_same_pairs(BroadPhase& bp, const Cloud& c, double alert) {
  const std::vector<CandidatePair> expected = brute_force_pairs(c.x, c.y, c.r, alert);
  const std::vector<CandidatePair>& got = bp.find_pairs(c.x, c.y, c.r, alert);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    ASSERT_EQ(got[k], expected[k]) << "pair " << k;
    ASSERT_LT(got[k].i, got[k].j);
  }
}

TEST(BroadPhase, MatchesBruteForceOnRandomPolydisperseClouds) {
  BroadPhase bp;  // reused across sizes: its buffers must not leak state between calls
  std::uint64_t seed = 1;
  for (int n : {0, 1, 2, 7, 50, 400, 1500}) {
    for (double ratio : {1.0, 1.5, 4.0}) {
      const double r_min = 1e-3, r_max = ratio * r_min;
      // Dense enough that most disks have neighbours: area ≈ 2 n (2 r_max)².
      const double side = std::sqrt(2.0 * std::max(n, 1)) * 2.0 * r_max;
      const Cloud c = random_cloud(n, 2.0 * side, 0.5 * side, r_min, r_max, seed++);
      SCOPED_TRACE(testing::Message() << "n " << n << " ratio " << ratio);
      expect_same_pairs(bp, c, 0.1 * r_min);
      expect_same_pairs(bp, c, 0.0);
    }
  }
}

// Degenerate layouts: all disks on one horizontal line (a single row of cells), one vertical
// line, and many disks at the same point (every pair is a candidate).
TEST(BroadPhase, MatchesBruteForceOnDegenerateLayouts) {
  BroadPhase bp;
  Cloud row, column, heap;
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const double r = rng.uniform(1e-3, 1.5e-3);
    row.x.push_back(2.3e-3 * i);
    row.y.push_back(0.0);
    row.r.push_back(r);
    column.x.push_back(1.0);
    column.y.push_back(-2.3e-3 * i);
    column.r.push_back(r);
  }
  for (int i = 0; i < 30; ++i) {
    heap.x.push_back(0.5);
    heap.y.push_back(0.5);
    heap.r.push_back(1e-3);
  }
  expect_same_pairs(bp, row, 1e-4);
  expect_same_pairs(bp, column, 1e-4);
  expect_same_pairs(bp, heap, 1e-4);
  EXPECT_EQ(bp.find_pairs(heap.x, heap.y, heap.r, 1e-4).size(), 30u * 29u / 2u);
}

// The neighbour list reused across calls: a cloud moved by random small steps (mostly within
// the skin, sometimes beyond), with the alert changing, a disk resized and the count changed,
// equals the brute force after every move; and it really is reused while the disks move little.
TEST(BroadPhase, NeighbourListMatchesBruteForceAsDisksMove) {
  BroadPhase bp;
  Cloud c = random_cloud(600, 0.12, 0.03, 1e-3, 1.5e-3, 17);
  Rng rng(18);
  for (int step = 0; step < 200; ++step) {
    // Steps of up to 2e-5 m, and every 25th a jump of up to 1e-3 m (beyond the skin 3e-4 m).
    const double amplitude = step % 25 == 24 ? 1e-3 : 2e-5;
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      c.x[k] += rng.uniform(-amplitude, amplitude);
      c.y[k] += rng.uniform(-amplitude, amplitude);
    }
    const double alert = step % 10 == 9 ? 3e-4 : 1e-4;  // the swept alert varies
    if (step == 150) c.r[7] *= 1.01;
    SCOPED_TRACE(testing::Message() << "step " << step);
    expect_same_pairs(bp, c, alert);
    if (HasFailure()) return;
  }
  EXPECT_LT(bp.rebuilds(), 100);  // most calls reused the list
  EXPECT_GT(bp.rebuilds(), 8);    // the jumps, the alert changes and the resize rebuilt it
  c.x.pop_back();
  c.y.pop_back();
  c.r.pop_back();
  expect_same_pairs(bp, c, 1e-4);
}

}  // namespace
}  // namespace unjam

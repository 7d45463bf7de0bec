#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "moreau_jean.hpp"
#include "rng.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

using test::paper_settings;

// k disks stacked on one vertical line from the floor, each touching the next (gap 0), at x.
World column(int k, double x, double length, const std::vector<double>& radii) {
  World w;
  w.box.length = length;
  double y = 0.0;
  for (int i = 0; i < k; ++i) {
    y += radii[i];
    w.disks.add({x, y}, radii[i], test::kRho);
    y += radii[i];
  }
  return w;
}

// The contact below disk j carries the weight of disks j..k−1: N_j = g Σ_{i≥j} m_i; contacts are
// vertical (same x), so T = 0 exactly; side-wall contacts (if any) carry nothing.
void expect_carries_weight_above(const World& w, double h, double rel) {
  const int k = static_cast<int>(w.disks.size());
  std::vector<double> above(k + 1, 0.0);
  for (int i = k - 1; i >= 0; --i) above[i] = above[i + 1] + w.disks.m[i] * w.gravity;
  int seen = 0;
  for (const Contact& c : w.contacts) {
    if (c.a == wall_body(k, Wall::bottom)) {
      EXPECT_EQ(c.b, 0);
      EXPECT_NEAR(c.rn / h, above[0], rel * above[0]);
      ++seen;
    } else if (c.a < k) {
      EXPECT_EQ(c.b, c.a + 1);
      EXPECT_NEAR(c.rn / h, above[c.b], rel * above[0]) << "contact " << c.a << "-" << c.b;
      ++seen;
    } else {
      EXPECT_EQ(c.rn, 0.0);
    }
    EXPECT_EQ(c.rt, 0.0);
  }
  EXPECT_EQ(seen, k);
}

std::vector<double> random_radii(int k, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> r(k);
  for (double& v : r) v = 0.5 * rng.uniform(test::kDMin, test::kDMax);
  return r;
}

class Column : public testing::TestWithParam<int> {};

// The first step from rest, from zero impulses: NLGS on a chain converges like Gauss–Seidel
// on a 1D Laplacian, whose condition number grows as k², so a residual at the level tol of the
// (relative) norms leaves force errors up to ~k² tol of the total weight (measured: 0.5 k² tol
// at both tolerances below). Bound: k² tol.
TEST_P(Column, FirstStepForcesWithinTheSolverTolerance) {
  const int k = GetParam();
  for (double tol : {1.666e-4, 1e-10}) {
    World w = column(k, 0.05, 0.1, random_radii(k, k));
    StepSettings s = paper_settings(0.5 * test::kDMin, 0.5);
    s.solver.tol = tol;
    s.solver.max_sweeps = 100000;
    MoreauJean mj;
    ASSERT_TRUE(mj.step(w, s).solve.converged);
    SCOPED_TRACE(testing::Message() << "tol " << tol);
    expect_carries_weight_above(w, s.h, k * k * tol);
  }
}

// At rest for 1000 steps at the default tolerance with a check every 10 sweeps and no early
// check: every step re-solves the same problem from the last impulses (warm start) with 10
// sweeps, so the sweeps keep converging and the forces reach the exact static ones to rounding
// (1e-12 of the total weight; measured ≈ 1e-16). The overlaps are those left by the first,
// cold-started step, never pushed out: its velocity error up to k² tol g h (see above) acting
// for one step, k² tol g h².
TEST_P(Column, AtRestEachContactCarriesTheWeightAbove) {
  const int k = GetParam();
  World w = column(k, 0.05, 0.1, random_radii(k, k));
  StepSettings s = paper_settings(0.5 * test::kDMin, 0.5);
  s.solver.cadence = CheckCadence::fixed;
  s.solver.first_check = 0;
  MoreauJean mj;
  for (int step = 0; step < 1000; ++step) mj.step(w, s);
  expect_carries_weight_above(w, s.h, 1e-12);
  EXPECT_LT(max_overlap(w), k * k * s.solver.tol * w.gravity * s.h * s.h);
}

// The same with the adaptive cadence and with the defaults' early check (after 5 sweeps): a
// step stops at the first check that passes, so the forces stay within the tolerance bound of
// the first step (k² tol of the total weight, see above) instead of converging to rounding, and
// the error does not accumulate over the 1000 steps: each step starts from the last solution
// and only improves it (measured with the early check: 2e-8 of the weight at k = 20, rounding at
// k ≤ 10). Each step's residual normal velocity (below the bound k² tol g h) may close the
// overlaps a little more every step.
TEST_P(Column, AtRestWithAnEarlyStopForcesStayWithinTheTolerance) {
  const int k = GetParam();
  for (const CheckCadence cadence : {CheckCadence::adaptive, CheckCadence::fixed}) {
    World w = column(k, 0.05, 0.1, random_radii(k, k));
    StepSettings s = paper_settings(0.5 * test::kDMin, 0.5);
    s.solver.cadence = cadence;
    MoreauJean mj;
    for (int step = 0; step < 1000; ++step) ASSERT_TRUE(mj.step(w, s).solve.converged);
    SCOPED_TRACE(cadence == CheckCadence::adaptive ? "adaptive" : "fixed, early check");
    expect_carries_weight_above(w, s.h, k * k * s.solver.tol);
    EXPECT_LT(max_overlap(w), 1000 * k * k * s.solver.tol * w.gravity * s.h * s.h);
  }
}

// Equal disks between the side walls, touching both (L = d, gap 0 on each side): the side walls
// carry nothing (nothing pushes sideways), the floor and the disk–disk contacts as above.
TEST_P(Column, BetweenTheSideWallsEachContactCarriesTheWeightAbove) {
  const int k = GetParam();
  const double r = 1.25e-3;
  World w = column(k, r, 2 * r, std::vector<double>(k, r));
  StepSettings s = paper_settings(r, 0.5);
  s.solver.cadence = CheckCadence::fixed;  // to rounding, as above
  s.solver.first_check = 0;
  MoreauJean mj;
  for (int step = 0; step < 1000; ++step) mj.step(w, s);
  EXPECT_EQ(w.contacts.size(), static_cast<std::size_t>(3 * k));  // floor, k − 1 pairs, 2k sides
  expect_carries_weight_above(w, s.h, 1e-12);
  EXPECT_EQ(w.disks.x[k - 1], r);
}

INSTANTIATE_TEST_SUITE_P(Heights, Column, testing::Values(2, 5, 10, 20));

}  // namespace
}  // namespace unjam

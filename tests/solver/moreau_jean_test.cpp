#include "moreau_jean.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rng.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

constexpr double kR = 1.25e-3;  // [m]
constexpr double kD = 2 * kR;

// Two disks approaching head-on without gravity, each at speed v, from a gap that varies in
// steps much finer than the distance closed per step (2 v h = 8e-4 m at v = 2 m/s, more than
// six times the alert distance 1.25e-4 m). The alert grows by 2 h v_max, the distance a pair can
// close before the next detection, so every such pair is caught with a positive gap: the
// overlap never exceeds 1e-3 d (SPEC §2.3), whatever the phase of the approach. (A margin of
// only 2θh v, the closing until q_{i+1}, lets them meet with up to 2.75e-4 m = 0.11 d overlap.)
TEST(MoreauJean, FastHeadOnPairIsCaughtBeforeItOverlaps) {
  const double v = 2.0;
  StepSettings s = test::paper_settings(kR, 0.5);
  for (int phase = 0; phase < 40; ++phase) {
    World w;
    w.gravity = 0.0;
    w.box.length = 1.0;
    const double gap0 = 2e-2 + phase * 2e-5;  // 40 phases across one step's closing, 8e-4 m
    w.disks.add({0.5 - kR - 0.5 * gap0, 0.5}, kR, test::kRho);
    w.disks.add({0.5 + kR + 0.5 * gap0, 0.5}, kR, test::kRho);
    w.disks.vx = {v, -v};
    MoreauJean mj;
    double worst = 0.0;
    for (int k = 0; k < 100; ++k) worst = std::max(worst, mj.step(w, s).max_overlap);
    EXPECT_LT(worst, 1e-3 * kD) << "phase " << phase;
    // Restitution 0: they end at rest against each other (momentum 0).
    EXPECT_NEAR(w.disks.vx[0], 0.0, 1e-9);
    EXPECT_NEAR(w.disks.vx[1], 0.0, 1e-9);
  }
}

// A disk dropped from 0.2 m (80 d) reaches 2 m/s: 4e-4 m per step, three times the alert
// distance. It lands without penetrating beyond 1e-3 d, at any phase of its fall.
TEST(MoreauJean, FastFallingDiskDoesNotPenetrateTheFloor) {
  const StepSettings s = test::paper_settings(kR, 0.5);
  for (int phase = 0; phase < 20; ++phase) {
    World w = test::disk_on_floor(kR, 0.25, 0.5);
    w.disks.y[0] = kR + 0.2 + phase * 2e-5;
    MoreauJean mj;
    double worst = 0.0;
    for (int k = 0; k < 1200; ++k) worst = std::max(worst, mj.step(w, s).max_overlap);
    EXPECT_LT(worst, 1e-3 * kD) << "phase " << phase;
    EXPECT_NEAR(w.disks.y[0], kR, 1e-3 * kD);
  }
}

// max_overlap against its definition evaluated here with hypot: the largest −gap over the
// contacts at the current positions, walls included. Equal to rounding of the distances
// (1e-15 m, a few ulps of 1e-3 m).
TEST(MoreauJean, MaxOverlapIsTheLargestOverlapOfTheContacts) {
  World w = test::lattice_pile(200, 20, 5);
  MoreauJean mj;
  const StepSettings s = test::paper_settings(0.5 * test::kDMin, 0.5);
  for (int k = 0; k < 400; ++k) mj.step(w, s);
  Rng rng(4);
  for (std::size_t i = 0; i < w.disks.size(); ++i) {  // press them together a little
    w.disks.x[i] += rng.uniform(-2e-5, 2e-5);
    w.disks.y[i] += rng.uniform(-2e-5, 2e-5);
  }
  const auto n = static_cast<std::int32_t>(w.disks.size());
  double expected = 0.0;
  for (const Contact& c : w.contacts) {
    const Disks& d = w.disks;
    const double gap =
        c.a < n ? std::hypot(d.x[c.b] - d.x[c.a], d.y[c.b] - d.y[c.a]) - d.r[c.a] - d.r[c.b]
                : w.box.distance(static_cast<Wall>(c.a - n), d.centre(c.b)) - d.r[c.b];
    expected = std::max(expected, -gap);
  }
  EXPECT_GT(expected, 1e-6);
  EXPECT_NEAR(max_overlap(w), expected, 1e-15);
}

}  // namespace
}  // namespace unjam

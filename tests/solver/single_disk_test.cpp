#include <gtest/gtest.h>

#include <cmath>

#include "moreau_jean.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

using test::disk_on_floor;
using test::paper_settings;

constexpr double kR = 1.25e-3;  // radius [m]
constexpr double kD = 2 * kR;   // diameter [m]
constexpr double kL = 0.5;      // box length [m]: the side walls stay far away

// The single floor contact of a one-disk world.
const Contact& floor_contact(const World& w) {
  EXPECT_EQ(w.contacts.size(), 1u);
  EXPECT_EQ(w.contacts[0].a, wall_body(1, Wall::bottom));
  return w.contacts[0];
}

// At rest on the floor for 10⁴ steps: with one contact the local law is solved exactly, so the
// normal force is N = R_n/h = m g to rounding (1e-12 relative: each step repeats the same
// dozen operations), T = 0 exactly (nothing drives the tangential velocity), and the disk
// stays where it is: its velocity is zeroed each step to rounding, ≲ 1e-18 m/s per step, so
// after 10⁴ steps it has moved by far less than 1e-12 d.
TEST(SingleDisk, RestsOnTheFloorWithoutDrift) {
  World w = disk_on_floor(kR, 0.25, kL);
  const StepSettings s = paper_settings(kR, 0.5);
  MoreauJean mj;
  const double weight = w.disks.m[0] * w.gravity;
  for (int k = 0; k < 10000; ++k) {
    const StepStats st = mj.step(w, s);
    ASSERT_TRUE(st.solve.converged);
    const Contact& c = floor_contact(w);
    ASSERT_NEAR(c.rn / s.h, weight, 1e-12 * weight) << "step " << k;
    ASSERT_EQ(c.rt, 0.0);
    ASSERT_EQ(c.status, ContactStatus::stick);
  }
  EXPECT_NEAR(w.disks.y[0], kR, 1e-12 * kD);
  EXPECT_EQ(w.disks.x[0], 0.25);
  EXPECT_EQ(w.disks.w[0], 0.0);
  EXPECT_LT(std::abs(w.disks.vy[0]), 1e-15);
}

// Dropped from 2 d above the floor: impact speed √(2 g 2d) ≈ 0.31 m/s, so it moves 6e-5 m per
// step, less than the alert distance 1.25e-4 m: the contact is seen before the impact. With
// restitution 0 the normal velocity after the impact is 0: no rebound (the disk never rises
// again by more than rounding, 1e-12 d) and no penetration beyond 1e-3 d (SPEC §2.3).
TEST(SingleDisk, DropsWithoutReboundOrPenetration) {
  World w = disk_on_floor(kR, 0.25, kL);
  w.disks.y[0] = kR + 2 * kD;
  const StepSettings s = paper_settings(kR, 0.5);
  MoreauJean mj;
  bool landed = false;
  double lowest = w.disks.y[0];
  for (int k = 0; k < 2000; ++k) {
    const StepStats st = mj.step(w, s);
    ASSERT_LE(st.max_overlap, 1e-3 * kD);
    const double y = w.disks.y[0];
    ASSERT_GE(y - kR, -1e-3 * kD) << "step " << k;
    if (landed) {
      ASSERT_LE(y, lowest + 1e-12 * kD) << "rebound at step " << k;
    }
    lowest = std::min(lowest, y);
    if (!w.contacts.empty() && w.contacts[0].rn > 0) landed = true;
  }
  EXPECT_TRUE(landed);
  EXPECT_NEAR(w.disks.y[0], kR, 1e-3 * kD);
  EXPECT_LT(std::abs(w.disks.vy[0]), 1e-12);
  EXPECT_NEAR(floor_contact(w).rn / s.h, w.disks.m[0] * w.gravity,
              1e-12 * w.disks.m[0] * w.gravity);
}

struct TiltCase {
  double mu, tan_alpha;
};

// A uniform disk on a floor with gravity at α from its normal. Rolling without slipping needs
// T = m g sin α − m a and T r = I a / r with I = m r²/2, so a = (2/3) g sin α, T = (1/3) m g sin α,
// admissible while T ≤ μ N = μ m g cos α, i.e. tan α ≤ 3μ. Beyond, it slides with |T| = μN:
// a = g (sin α − μ cos α) and angular acceleration μ N r / I = 2 μ g cos α / r (clockwise).
// Forces and accelerations are constant, so the θ = 1/2 scheme (trapezoidal positions) is exact
// and the closed forms hold to rounding: 1e-9 relative after 500 steps.
class TiltedFloor : public testing::TestWithParam<TiltCase> {};

TEST_P(TiltedFloor, RollsOrSlidesAsTheClosedForm) {
  const TiltCase tc = GetParam();
  const double alpha = std::atan(tc.tan_alpha);
  World w = disk_on_floor(kR, 0.1, kL);
  w.tilt_deg = rad_to_deg(alpha);
  const StepSettings s = paper_settings(kR, tc.mu);
  MoreauJean mj;
  const int steps = 500;
  const double x0 = w.disks.x[0], g = w.gravity, m = w.disks.m[0];
  for (int k = 0; k < steps; ++k) mj.step(w, s);
  const double t = steps * s.h;
  const bool rolls = tc.tan_alpha <= 3 * tc.mu;
  const double a =
      rolls ? 2.0 / 3.0 * g * std::sin(alpha) : g * (std::sin(alpha) - tc.mu * std::cos(alpha));
  const double alpha_dot = rolls ? -a / kR : -2 * tc.mu * g * std::cos(alpha) / kR;
  const double rel = 1e-9;
  EXPECT_NEAR(w.disks.vx[0], a * t, rel * a * t);
  EXPECT_NEAR(w.disks.x[0] - x0, 0.5 * a * t * t, rel * 0.5 * a * t * t);
  EXPECT_NEAR(w.disks.w[0], alpha_dot * t, rel * std::abs(alpha_dot) * t);
  EXPECT_NEAR(w.disks.y[0], kR, 1e-12 * kD);
  const Contact& c = floor_contact(w);
  const double normal = c.rn / s.h, tangential = c.rt / s.h;
  EXPECT_NEAR(normal, m * g * std::cos(alpha), rel * m * g);
  // t = (−1, 0) on the floor: R_t > 0 is a friction force pointing uphill (−x).
  if (rolls) {
    EXPECT_EQ(c.status, ContactStatus::stick);
    EXPECT_NEAR(tangential, m * g * std::sin(alpha) / 3.0, rel * m * g);
  } else {
    EXPECT_EQ(c.status, ContactStatus::slide);
    EXPECT_EQ(c.rt, tc.mu * c.rn);  // exactly critical
  }
}

// μ = 0.2: the threshold is tan α = 0.6; 0.5 rolls, 0.7 slides; and just on each side of it.
INSTANTIATE_TEST_SUITE_P(BothRegimes, TiltedFloor,
                         testing::Values(TiltCase{0.2, 0.5}, TiltCase{0.2, 0.7},
                                         TiltCase{0.2, 0.59}, TiltCase{0.2, 0.61},
                                         TiltCase{0.5, 1.0}, TiltCase{0.5, 2.0}));

}  // namespace
}  // namespace unjam

// The accumulated slip of a contact (contact_slip.hpp) against closed forms on a single disk on
// the floor, whose one contact the solver solves exactly each step.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_slip.hpp"
#include "moreau_jean.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

using test::disk_on_floor;
using test::paper_settings;

constexpr double kR = 1.25e-3;  // radius [m]
constexpr double kD = 2 * kR;   // diameter [m]
constexpr double kL = 0.5;      // box length [m]: the side walls stay far away

// A disk sliding down the floor tilted by α has constant accelerations (single_disk_test.cpp):
// the centre a = g (sin α − μ cos α), the rotation −2 μ g cos α / r when it can turn (I = m r²/2),
// 0 when it cannot (1/I = 0). On the floor t = (−1, 0), so u_t = −v_x − r ω grows as −b t with
//   b = g (sin α − 3μ cos α)  (a disk),   b = g (sin α − μ cos α)  (no rotation: a block).
// The θ = 1/2 scheme is exact for constant accelerations: after step k, u_t = −b k h, so the slip
// Σ_k |u_t| h over n steps is the discrete sum b h² n(n+1)/2 = ½ b t (t + h), t = n h (the
// continuous ½ b t² plus the scheme's first-order term b t h / 2, 0.2 % after 500 steps).
// Tolerance 1e-12 relative: each velocity carries rounding from k additions (≲ 500 · 1e-16).
struct SlideCase {
  double mu, tan_alpha;
  bool rotates;
};

class SlidingDisk : public testing::TestWithParam<SlideCase> {};

TEST_P(SlidingDisk, SlipIsTheDiscreteDistanceSlid) {
  const SlideCase tc = GetParam();
  const double alpha = std::atan(tc.tan_alpha);
  World w = disk_on_floor(kR, 0.1, kL);
  if (!tc.rotates) w.disks.inv_i[0] = 0.0;
  w.tilt_deg = rad_to_deg(alpha);
  const StepSettings s = paper_settings(kR, tc.mu);
  MoreauJean mj;
  const int steps = 500;
  for (int k = 0; k < steps; ++k) {
    mj.step(w, s);
    ASSERT_EQ(w.contacts.size(), 1u);
    ASSERT_TRUE(is_critical(w.contacts[0])) << "step " << k;
  }
  const double g = w.gravity, mu_rot = tc.rotates ? 3 * tc.mu : tc.mu;
  const double b = g * (std::sin(alpha) - mu_rot * std::cos(alpha));
  const double expected = b * s.h * s.h * steps * (steps + 1) / 2.0;
  const Contact& c = w.contacts[0];
  EXPECT_NEAR(c.slip, expected, 1e-12 * expected);
  // Critical at every step: the two sums add the same terms in the same order.
  EXPECT_EQ(c.slip_total, c.slip);
  // For the block the slip is the centre's distance, s(t) = ½ g (sin α − μ cos α) t² up to the
  // scheme's b t h / 2 (positions are trapezoidal: x_n − x_0 = ½ b t²  exactly).
  if (!tc.rotates) {
    EXPECT_NEAR(c.slip - (w.disks.x[0] - 0.1), 0.5 * b * steps * s.h * s.h, 1e-9 * expected);
  }
}

// μ = 0.2: a disk slides beyond tan α = 0.6, a block beyond 0.2.
INSTANTIATE_TEST_SUITE_P(DiskAndBlock, SlidingDisk,
                         testing::Values(SlideCase{0.2, 0.7, true}, SlideCase{0.5, 2.0, true},
                                         SlideCase{0.2, 0.3, false}, SlideCase{0.5, 1.0, false}));

// Below the sliding threshold the contact sticks every step, so the slip stays 0 exactly: at
// rest on a flat floor (slip_total also 0 exactly: u_t = 0, nothing drives it), a block at rest
// on an incline with tan α < μ, and a disk rolling without slipping (tan α ≤ 3μ), whose
// slip_total is the solver's residual |u_t| only: below 1e-12 of the distance rolled.
using StickCase = SlideCase;  // the same parameters: μ, tan α, free to turn or not

class StickingDisk : public testing::TestWithParam<StickCase> {};

TEST_P(StickingDisk, SlipStaysZero) {
  const StickCase tc = GetParam();
  World w = disk_on_floor(kR, 0.1, kL);
  if (!tc.rotates) w.disks.inv_i[0] = 0.0;
  w.tilt_deg = rad_to_deg(std::atan(tc.tan_alpha));
  const StepSettings s = paper_settings(kR, tc.mu);
  MoreauJean mj;
  for (int k = 0; k < 500; ++k) {
    mj.step(w, s);
    ASSERT_EQ(w.contacts.size(), 1u);
    ASSERT_EQ(w.contacts[0].status, ContactStatus::stick) << "step " << k;
    ASSERT_EQ(w.contacts[0].slip, 0.0) << "step " << k;
  }
  const double rolled = std::abs(w.disks.x[0] - 0.1);
  if (tc.tan_alpha == 0) {
    EXPECT_EQ(w.contacts[0].slip_total, 0.0);
  }
  EXPECT_LE(w.contacts[0].slip_total, 1e-12 * std::max(rolled, kD));
}

INSTANTIATE_TEST_SUITE_P(RestAndRolling, StickingDisk,
                         testing::Values(StickCase{0.5, 0.0, true}, StickCase{0.5, 0.4, false},
                                         StickCase{0.2, 0.5, true}));

// A contact's life ends when its pair is no longer detected: the sliding disk is lifted 2 d off
// the floor (far beyond the alert distance), so the next step has no contact, then put back;
// the new contact starts from 0, so after its first step its slip is that step's |u_t| h alone,
// u_t = −v_x − r ω from the disk's velocities.
TEST(SlipHistory, AContactThatOpensAndReformsStartsFromZero) {
  World w = disk_on_floor(kR, 0.1, kL);
  w.tilt_deg = rad_to_deg(std::atan(0.7));
  const StepSettings s = paper_settings(kR, 0.2);
  MoreauJean mj;
  for (int k = 0; k < 200; ++k) mj.step(w, s);
  const double before = w.contacts.at(0).slip;
  ASSERT_GT(before, 0.0);
  w.disks.y[0] += 2 * kD;
  mj.step(w, s);
  ASSERT_TRUE(w.contacts.empty());
  w.disks.y[0] = kR;
  w.disks.vy[0] = 0.0;
  mj.step(w, s);
  ASSERT_EQ(w.contacts.size(), 1u);
  const Contact& c = w.contacts[0];
  ASSERT_TRUE(is_critical(c));
  const double ut = -w.disks.vx[0] - kR * w.disks.w[0];
  EXPECT_EQ(c.slip, std::abs(ut) * s.h);
  EXPECT_EQ(c.slip_total, c.slip);
  // One step at the speed of step 202 against the sum of 200: about 2/200 of it.
  EXPECT_LT(c.slip, 0.02 * before);
}

// reset_slip zeroes the sums and nothing else: the next step is the same bits (state_hash
// leaves the slips out) as without the reset.
TEST(SlipHistory, ResetLeavesTheDynamics) {
  World w = disk_on_floor(kR, 0.1, kL);
  w.tilt_deg = rad_to_deg(std::atan(0.7));
  const StepSettings s = paper_settings(kR, 0.2);
  MoreauJean mj;
  for (int k = 0; k < 50; ++k) mj.step(w, s);
  World reset = w;
  reset_slip(reset);
  EXPECT_EQ(reset.contacts.at(0).slip, 0.0);
  EXPECT_EQ(reset.contacts.at(0).slip_total, 0.0);
  EXPECT_EQ(state_hash(reset), state_hash(w));
  MoreauJean mj2 = mj;
  mj.step(w, s);
  mj2.step(reset, s);
  EXPECT_EQ(state_hash(reset), state_hash(w));
}

}  // namespace
}  // namespace unjam

#include "accumulated_slip.hpp"

#include <gtest/gtest.h>

#include "measure_scenes.hpp"

namespace unjam {
namespace {

using test::kH;
using test::kRho;
using test::pair_contact;
using test::wall_contact;

// Three disks of diameter 2 mm side by side on the floor (d̄ = 2e-3 m), hand-set slips: the
// mean and the largest are over the active grain–grain contacts only (the set of ν), so the
// inactive pair and the wall contact, with larger slips, are left out. Disk 2 moves at
// v_x = 0.1 m/s and turns at ω = 20 rad/s; its sliding contact with disk 1 (n = +x, t = +y,
// disk 1 at rest) has u_t = v_y,b − v_y,a − r_a ω_a − r_b ω_b = −r ω = −0.02 m/s, so
// slip_step = |u_t| h / d̄ = 0.02 × 2e-4 / 2e-3 = 2e-3 (to rounding: 1e-15 relative).
TEST(AccumulatedSlip, MeanAndMaxOverActiveGrainContactsAndTheStepsSlip) {
  World w;
  w.box.length = 0.1;
  for (int i = 0; i < 3; ++i) w.disks.add({0.01 + 0.002 * i, 0.001}, 0.001, kRho);
  w.disks.w[2] = 20.0;
  w.disks.vx[2] = 0.1;
  Contact sticking = pair_contact(w, 0, 1, 1e-6);
  sticking.slip = 1e-3;
  Contact sliding = pair_contact(w, 1, 2, 1e-6, -0.5e-6, ContactStatus::slide);
  sliding.slip = 3e-3;
  Contact open = pair_contact(w, 0, 2, 0.0);
  open.slip = 5e-3;
  Contact wall = wall_contact(w, Wall::bottom, 0, 1e-6, 0.5e-6, ContactStatus::slide);
  wall.slip = 9e-3;
  w.contacts = {sticking, open, sliding, wall};
  const SlipObservables o = accumulated_slip(w, kH);
  const double d = 2e-3;
  EXPECT_NEAR(o.mean, 2e-3 / d, 1e-15);
  EXPECT_NEAR(o.max, 3e-3 / d, 1e-15);
  EXPECT_NEAR(o.step, 0.02 * kH / d, 1e-15);
}

// No active contact: all three are 0 (not NaN).
TEST(AccumulatedSlip, ZeroWithoutActiveContacts) {
  World w;
  w.box.length = 0.1;
  w.disks.add({0.01, 0.001}, 0.001, kRho);
  w.disks.add({0.02, 0.001}, 0.001, kRho);
  const SlipObservables o = accumulated_slip(w, kH);
  EXPECT_EQ(o.mean, 0.0);
  EXPECT_EQ(o.max, 0.0);
  EXPECT_EQ(o.step, 0.0);
}

}  // namespace
}  // namespace unjam

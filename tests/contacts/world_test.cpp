#include "world.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace unjam {
namespace {

World small_world() {
  World w;
  w.box.length = 0.1;
  w.disks.add({0.01, 0.02}, 1e-3, 2600);
  w.disks.add({0.03, 0.02}, 1.2e-3, 2600);
  Contact c;
  c.a = 0;
  c.b = 1;
  c.rn = 1e-6;
  w.contacts.push_back(c);
  return w;
}

// g = |g| (sin θ, −cos θ): straight down at 0, along +x (downhill x = L) for θ > 0.
TEST(World, GravityVectorFollowsTheTilt) {
  World w;
  w.gravity = 10.0;
  EXPECT_EQ(w.gravity_vector().x, 0.0);
  EXPECT_EQ(w.gravity_vector().y, -10.0);
  w.tilt_deg = 30.0;
  EXPECT_NEAR(w.gravity_vector().x, 5.0, 1e-14);
  EXPECT_NEAR(w.gravity_vector().y, -10.0 * std::sqrt(3.0) / 2.0, 1e-14);
  w.tilt_deg = -90.0;
  EXPECT_NEAR(w.gravity_vector().x, -10.0, 1e-14);
  EXPECT_NEAR(w.gravity_vector().y, 0.0, 1e-14);
}

// The hash sees every part of the state a step depends on: a copy hashes equal, and changing
// one bit of a position, a velocity, the tilt, the step or a warm-start impulse changes it.
TEST(World, StateHashSeesEveryPartOfTheState) {
  const World w = small_world();
  const std::uint64_t h = state_hash(w);
  EXPECT_EQ(state_hash(World(w)), h);
  auto changed = [&](auto edit) {
    World v = w;
    edit(v);
    return state_hash(v) != h;
  };
  EXPECT_TRUE(changed([](World& v) { v.disks.x[1] = std::nextafter(v.disks.x[1], 1.0); }));
  EXPECT_TRUE(changed([](World& v) { v.disks.w[0] = 1e-300; }));
  EXPECT_TRUE(changed([](World& v) { v.tilt_deg = 1e-9; }));
  EXPECT_TRUE(changed([](World& v) { v.step = 1; }));
  EXPECT_TRUE(changed([](World& v) { v.contacts[0].rt = 1e-30; }));
  EXPECT_TRUE(changed([](World& v) { v.contacts[0].status = ContactStatus::stick; }));
  EXPECT_TRUE(changed([](World& v) { v.contacts.clear(); }));
}

}  // namespace
}  // namespace unjam

// check_world: every fault a damaged or hostile state file can hold, found with its dataset and
// first bad index; a valid world passes.
#include "world_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace unjam {
namespace {

// Four disks of radius 1 mm side by side on the floor, two contacts with impulses.
World valid_world() {
  World w;
  w.box.length = 0.01;
  for (int i = 0; i < 4; ++i) w.disks.add({0.0015 + 0.002 * i, 0.001}, 0.001, 2600.0);
  Contact pair;
  pair.a = 0, pair.b = 1, pair.nx = 1, pair.ny = 0, pair.ra = pair.rb = 0.001;
  pair.inv_w_nn = pair.inv_w_tt = 1e-3, pair.mu = 0.5, pair.rn = 1e-6;
  Contact wall = pair;
  wall.a = 4, wall.b = 2, wall.nx = 0, wall.ny = 1, wall.ra = 0;
  w.contacts = {pair, wall};
  return w;
}

void expect_fault(const World& w, const std::string& dataset, std::size_t index,
                  const std::string& reason) {
  const std::optional<WorldFault> f = check_world(w);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->dataset, dataset);
  EXPECT_EQ(f->index, index);
  EXPECT_NE(f->reason.find(reason), std::string::npos) << f->reason;
}

TEST(WorldCheck, ValidWorldPasses) {
  EXPECT_FALSE(check_world(valid_world()).has_value());
}

TEST(WorldCheck, DiskFaults) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  World w = valid_world();
  w.disks.x[2] = nan;
  expect_fault(w, "disks/x", 2, "not finite");
  w = valid_world();
  w.disks.r[1] = -0.001;
  expect_fault(w, "disks/r", 1, "not > 0");
  w = valid_world();
  w.disks.m[3] *= 2;
  expect_fault(w, "disks/inv_m", 3, "1/m");
  w = valid_world();
  w.disks.vy.pop_back();
  expect_fault(w, "disks/vy", 3, "3 values for 4 disks");
  w = valid_world();
  w.disks = Disks{};
  w.disks.add({0.002, 0.001}, 0.001, 2600.0);
  expect_fault(w, "disks/x", 0, "at least 2");
}

TEST(WorldCheck, GeometryFaults) {
  World w = valid_world();
  w.disks.x[1] = w.disks.x[0] + 0.0005;  // half a diameter into disk 0
  expect_fault(w, "disks/x", 0, "overlap");
  w = valid_world();
  w.disks.x[3] = 0.0095;  // beyond the right wall
  expect_fault(w, "disks/x", 3, "side wall");
  w = valid_world();
  w.disks.y[0] = 0.0;
  expect_fault(w, "disks/y", 0, "floor");
  w = valid_world();
  w.gravity = std::numeric_limits<double>::infinity();
  expect_fault(w, "gravity", 0, "finite");
  w = valid_world();
  w.box.length = 0.0015;
  expect_fault(w, "box_length", 0, "largest diameter");
}

TEST(WorldCheck, ContactFaults) {
  World w = valid_world();
  w.contacts[1].b = 1000000;
  expect_fault(w, "contacts/a", 1, "not a disk pair");
  w = valid_world();
  w.contacts[0].a = -1;
  expect_fault(w, "contacts/a", 0, "not a disk pair");
  w = valid_world();
  w.contacts[0].rn = std::nan("");
  expect_fault(w, "contacts/rn", 0, "not finite");
  w = valid_world();
  std::swap(w.contacts[0], w.contacts[1]);
  expect_fault(w, "contacts/a", 1, "sorted");
  w = valid_world();
  w.contacts[0].nx = 2;
  expect_fault(w, "contacts/nx", 0, "unit");
}

// A vertical column of 20000 non-overlapping disks: the cell list is O(N log N), not O(N²).
TEST(WorldCheck, TallColumnIsFast) {
  World w;
  w.box.length = 0.0025;
  for (int i = 0; i < 20000; ++i) w.disks.add({0.00125, 0.001 + 0.002 * i}, 0.001, 2600.0);
  EXPECT_FALSE(check_world(w).has_value());
}

}  // namespace
}  // namespace unjam

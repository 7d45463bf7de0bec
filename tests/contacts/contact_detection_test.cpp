#include "contact_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace unjam {
namespace {

constexpr double kRho = 2600;

// Relative tolerance for quantities computed with a handful of roundings (≈ 1e-16 each).
constexpr double kRel = 1e-14;

// Two disks a 3-4-5 triangle apart plus a third far away, in a box of length 0.1 m.
// Independent expectations: n = (3, 4)/5, gap = 5 s − r_a − r_b, and for uniform disks
// r²/I = 2/m, so W_nn = 1/m_a + 1/m_b and W_tt = W_nn + 2/m_a + 2/m_b = 3 W_nn.
TEST(ContactDetection, DiskDiskFrameGapAndW) {
  Disks d;
  const double s = 1e-3;
  d.add({0.05, 0.05}, 2.4e-3, kRho);
  d.add({0.05 + 3 * s, 0.05 + 4 * s}, 2.5e-3, kRho);
  d.add({0.08, 0.08}, 1e-3, kRho);
  Box box{0.1};
  BroadPhase bp;
  std::vector<Contact> contacts;
  detect_contacts(d, d.x, d.y, box, {1e-3}, {0.3, 0.7}, bp, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  const Contact& c = contacts[0];
  EXPECT_EQ(c.a, 0);
  EXPECT_EQ(c.b, 1);
  EXPECT_NEAR(c.nx, 0.6, kRel);
  EXPECT_NEAR(c.ny, 0.8, kRel);
  EXPECT_NEAR(c.gap, 5 * s - 4.9e-3, 1e-15);  // 0.1 mm, absolute rounding of 5e-3-sized terms
  EXPECT_EQ(c.mu, 0.3);
  const double w_nn = 1 / d.m[0] + 1 / d.m[1];
  EXPECT_NEAR(c.w_nn() / w_nn, 1.0, kRel);
  EXPECT_NEAR(c.w_tt() / (3 * w_nn), 1.0, kRel);
  EXPECT_EQ(c.ra, 2.4e-3);
  EXPECT_EQ(c.rb, 2.5e-3);
  EXPECT_NEAR(c.ca / (2 / (d.m[0] * 2.4e-3)), 1.0, kRel);  // r/I = 2/(m r)
  EXPECT_EQ(c.status, ContactStatus::open);
  EXPECT_EQ(c.rn, 0.0);
}

// One disk near each wall and one in a corner: wall contacts have a = N + w, b = the disk, the
// inward normal, gap = distance − r, W_nn = 1/m, W_tt = 3/m, no lever arm on the wall side;
// they come after the disk–disk contacts, bottom then left then right, by disk index.
TEST(ContactDetection, WallContactsInOrder) {
  Disks d;
  const double r = 1e-3, L = 0.05, alert = 1e-4;
  d.add({0.02, r + 0.5 * alert}, r, kRho);      // 0: bottom, gap alert/2
  d.add({r - 0.2 * alert, 0.02}, r, kRho);      // 1: left, overlap 0.2 alert
  d.add({L - r - 0.9 * alert, 0.03}, r, kRho);  // 2: right, gap 0.9 alert
  d.add({r, r}, r, kRho);                       // 3: corner, touches bottom and left
  d.add({0.03, r + 1.1 * alert}, r, kRho);      // 4: beyond the alert distance
  Box box{L};
  BroadPhase bp;
  std::vector<Contact> contacts;
  detect_contacts(d, d.x, d.y, box, {alert}, {0.5, 0.25}, bp, contacts);
  struct Expected {
    std::int32_t a, b;
    double nx, ny, gap;
  };
  const std::int32_t n = 5;
  const std::vector<Expected> expected = {{n + 0, 0, 0, 1, 0.5 * alert},
                                          {n + 0, 3, 0, 1, 0.0},
                                          {n + 1, 1, 1, 0, -0.2 * alert},
                                          {n + 1, 3, 1, 0, 0.0},
                                          {n + 2, 2, -1, 0, 0.9 * alert}};
  ASSERT_EQ(contacts.size(), expected.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Contact& c = contacts[k];
    SCOPED_TRACE(k);
    EXPECT_EQ(c.a, expected[k].a);
    EXPECT_EQ(c.b, expected[k].b);
    EXPECT_EQ(c.nx, expected[k].nx);
    EXPECT_EQ(c.ny, expected[k].ny);
    EXPECT_NEAR(c.gap, expected[k].gap, 1e-17);  // rounding of differences of 1e-3-sized terms
    EXPECT_EQ(c.mu, 0.25);
    EXPECT_EQ(c.ra, 0.0);
    EXPECT_EQ(c.ca, 0.0);
    EXPECT_NEAR(c.w_nn() * d.m[c.b], 1.0, kRel);
    EXPECT_NEAR(c.w_tt() * d.m[c.b], 3.0, kRel);
    EXPECT_EQ(wall_body(d.size(), static_cast<Wall>(k < 2 ? 0 : k < 4 ? 1 : 2)), c.a);
  }
}

// The configuration detected is the one passed in (x, y), not the disks' own positions: the
// step detects at the predicted configuration q_m.
TEST(ContactDetection, UsesTheGivenConfiguration) {
  Disks d;
  d.add({0.02, 0.02}, 1e-3, kRho);
  d.add({0.04, 0.02}, 1e-3, kRho);
  const std::vector<double> x = {0.02, 0.0221}, y = {0.02, 0.02};
  Box box{0.1};
  BroadPhase bp;
  std::vector<Contact> contacts;
  detect_contacts(d, x, y, box, {2e-4}, {0.5, 0.5}, bp, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].gap, 1e-4, 1e-17);
}

}  // namespace
}  // namespace unjam

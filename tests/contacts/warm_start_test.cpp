#include "warm_start.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace unjam {
namespace {

Contact make(std::int32_t a, std::int32_t b, double rn = 0, double rt = 0,
             ContactStatus s = ContactStatus::open) {
  Contact c;
  c.a = a;
  c.b = b;
  c.rn = rn;
  c.rt = rt;
  c.status = s;
  return c;
}

// Bodies 0..9 are disks, 10..12 walls. The expected copy is written out by hand: a contact gets
// the impulses and status of the previous contact with the same (a, b), or stays at zero.
TEST(WarmStart, CopiesImpulsesByPairOnly) {
  const std::vector<Contact> previous = {
      make(0, 1, 1.0, 0.1, ContactStatus::stick),  make(0, 3, 2.0, -0.2, ContactStatus::slide),
      make(2, 5, 3.0, 0.3, ContactStatus::stick),  make(4, 9, 4.0, 0.0, ContactStatus::stick),
      make(10, 4, 5.0, 0.5, ContactStatus::slide), make(12, 9, 6.0, 0.6, ContactStatus::stick)};
  std::vector<Contact> current = {make(0, 1),  make(0, 2),  make(2, 5),  make(3, 4),
                                  make(10, 4), make(11, 4), make(12, 8), make(12, 9)};
  EXPECT_EQ(warm_start(previous, current), 4u);
  struct Expected {
    double rn, rt;
    ContactStatus s;
  };
  const std::vector<Expected> expected = {
      {1.0, 0.1, ContactStatus::stick}, {0, 0, ContactStatus::open},
      {3.0, 0.3, ContactStatus::stick}, {0, 0, ContactStatus::open},
      {5.0, 0.5, ContactStatus::slide}, {0, 0, ContactStatus::open},
      {0, 0, ContactStatus::open},      {6.0, 0.6, ContactStatus::stick}};
  ASSERT_EQ(current.size(), expected.size());
  for (std::size_t k = 0; k < current.size(); ++k) {
    EXPECT_EQ(current[k].rn, expected[k].rn) << k;
    EXPECT_EQ(current[k].rt, expected[k].rt) << k;
    EXPECT_EQ(current[k].status, expected[k].s) << k;
  }
}

// The pair (a, b) is ordered: (1, 0) is not (0, 1); and empty lists on either side.
TEST(WarmStart, HandlesEmptyListsAndDistinguishesOrder) {
  std::vector<Contact> none;
  std::vector<Contact> current = {make(1, 2)};
  EXPECT_EQ(warm_start(none, current), 0u);
  EXPECT_EQ(current[0].rn, 0.0);
  const std::vector<Contact> previous = {make(0, 1, 1.0, 1.0, ContactStatus::stick)};
  EXPECT_EQ(warm_start(previous, none), 0u);
  std::vector<Contact> swapped = {make(0, 2), make(1, 1)};
  EXPECT_EQ(warm_start(previous, swapped), 0u);
}

// A new contact after every previous one, and previous contacts after every current one.
TEST(WarmStart, MatchesAtTheEndsOfTheLists) {
  const std::vector<Contact> previous = {make(0, 1, 1.0), make(5, 6, 2.0), make(7, 8, 3.0)};
  std::vector<Contact> current = {make(5, 6), make(9, 9)};
  EXPECT_EQ(warm_start(previous, current), 1u);
  EXPECT_EQ(current[0].rn, 2.0);
  EXPECT_EQ(current[1].rn, 0.0);
}

}  // namespace
}  // namespace unjam

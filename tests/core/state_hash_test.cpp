#include "state_hash.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

namespace unjam {
namespace {

std::uint64_t hash_text(std::string_view s) {
  StateHash h;
  h.add(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
  return h.value();
}

// Published FNV-1a 64-bit test vectors (Fowler–Noll–Vo reference test suite).
TEST(StateHash, MatchesFnv1aTestVectors) {
  EXPECT_EQ(hash_text(""), 0xCBF29CE484222325ULL);
  EXPECT_EQ(hash_text("a"), 0xAF63DC4C8601EC8CULL);
  EXPECT_EQ(hash_text("foobar"), 0x85944171F73967E8ULL);
}

// A double is hashed by its bytes: the same as hashing its memory image, and one ulp apart
// (or +0 versus −0) gives a different hash.
TEST(StateHash, HashesTheExactBitsOfDoubles) {
  const double x = 0.1;
  StateHash a, b, c;
  a.add(x);
  std::uint8_t bytes[sizeof x];
  std::memcpy(bytes, &x, sizeof x);
  b.add(std::span<const std::uint8_t>(bytes, sizeof x));
  EXPECT_EQ(a.value(), b.value());
  c.add(std::nextafter(x, 1.0));
  EXPECT_NE(a.value(), c.value());
  StateHash zero, minus_zero;
  zero.add(0.0);
  minus_zero.add(-0.0);
  EXPECT_NE(zero.value(), minus_zero.value());
}

TEST(StateHash, OrderMatters) {
  const std::vector<std::int32_t> ab = {1, 2}, ba = {2, 1};
  StateHash h1, h2;
  h1.add(std::span<const std::int32_t>(ab));
  h2.add(std::span<const std::int32_t>(ba));
  EXPECT_NE(h1.value(), h2.value());
}

}  // namespace
}  // namespace unjam

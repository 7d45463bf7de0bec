#include "rng.hpp"

#include <gtest/gtest.h>

#include <array>

namespace unjam {
namespace {

// SplitMix64 seeded with 0: the published first output of Vigna's reference splitmix64.c is
// 0xE220A8397B1DCDAF, and splitmix64(x) is one step of that generator from state x.
TEST(Rng, SplitMix64MatchesReference) {
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
}

// xoshiro256** from the state {1, 2, 3, 4}: the first outputs of the reference
// xoshiro256starstar.c, computed by hand for the first two: rotl(2·5, 7)·9 = 11520; then the
// state becomes {7, 0, 262146, 211106232532992} and rotl(0·5, 7)·9 = 0.
TEST(Rng, Xoshiro256StarStarMatchesReference) {
  Rng rng(0);
  rng.set_state({1, 2, 3, 4});
  EXPECT_EQ(rng.next_u64(), 11520u);
  EXPECT_EQ(rng.next_u64(), 0u);
  EXPECT_EQ(rng.next_u64(), 1509978240u);
  EXPECT_EQ(rng.next_u64(), 1215971899390074240u);
}

// Saving the four state words and restoring them replays the same stream (checkpoints rely on
// it).
TEST(Rng, StateRoundTripReplaysTheStream) {
  Rng a(42);
  for (int k = 0; k < 10; ++k) a.next_u64();
  Rng b(7);
  b.set_state(a.state());
  for (int k = 0; k < 100; ++k) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, UniformStaysInItsInterval) {
  Rng rng(3);
  for (int k = 0; k < 100000; ++k) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = rng.uniform(-2.0, 5.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 5.0);
  }
}

// below(7) over 70000 draws: Pearson's χ² with 6 degrees of freedom. The draws are fixed by the
// seed, so this cannot flake; the bound 22.46 is the 0.1 % quantile, which a biased reduction
// (e.g. a plain modulo of a narrow range) would exceed.
TEST(Rng, BelowIsUniform) {
  Rng rng(11);
  std::array<int, 7> counts{};
  const int draws = 70000;
  for (int k = 0; k < draws; ++k) ++counts[rng.below(7)];
  double chi2 = 0.0;
  const double expected = draws / 7.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 22.46);
}

// Different members of an ensemble get different seeds, and the mixer is a pure function.
TEST(Rng, MixSeedSeparatesMembers) {
  EXPECT_EQ(mix_seed(1, 5), mix_seed(1, 5));
  EXPECT_NE(mix_seed(1, 5), mix_seed(1, 6));
  EXPECT_NE(mix_seed(1, 5), mix_seed(2, 5));
}

}  // namespace
}  // namespace unjam

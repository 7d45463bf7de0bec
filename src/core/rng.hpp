// Counter-free, explicitly seeded random numbers. The whole generator state is four words, so it
// is saved in checkpoints and a resumed run draws the same numbers as an uninterrupted one.
#pragma once

#include <array>
#include <cstdint>

namespace unjam {

// SplitMix64 finaliser: a bijective 64-bit mixer (Steele, Lea, Flood 2014). Used to derive
// independent seeds: seed of pile k = mix_seed(master, k).
std::uint64_t splitmix64(std::uint64_t x);
std::uint64_t mix_seed(std::uint64_t master, std::uint64_t member);

// xoshiro256** (Blackman, Vigna 2018), seeded through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (unbiased, by rejection).
  std::uint64_t below(std::uint64_t n);

  std::array<std::uint64_t, 4> state() const { return s_; }
  void set_state(const std::array<std::uint64_t, 4>& s) { s_ = s; }

 private:
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace unjam

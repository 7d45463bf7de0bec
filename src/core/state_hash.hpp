// A 64-bit FNV-1a hash over the exact bytes of doubles and integers: two states hash equal only
// if they are equal bit for bit (up to hash collisions). Used by determinism tests and
// checkpoints.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace unjam {

class StateHash {
 public:
  void add(std::span<const double> values);
  void add(std::span<const std::int32_t> values);
  void add(std::span<const std::uint8_t> bytes);
  void add(double value) { add(std::span<const double>(&value, 1)); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

}  // namespace unjam

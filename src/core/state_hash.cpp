#include "state_hash.hpp"

#include <cstring>

namespace unjam {

void StateHash::add(std::span<const std::uint8_t> bytes) {
  for (std::uint8_t b : bytes) {
    h_ ^= b;
    h_ *= 0x100000001B3ULL;
  }
}

void StateHash::add(std::span<const double> values) {
  add(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(values.data()),
                                    values.size_bytes()));
}

void StateHash::add(std::span<const std::int32_t> values) {
  add(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(values.data()),
                                    values.size_bytes()));
}

}  // namespace unjam

// Little-endian binary serialisation of plain values: integers, enums and doubles (bit-exact,
// NaN payloads and −0 included), vectors and strings. The byte layout does not depend on the
// host's endianness, so a checkpoint written on one machine reads back on another.
//
// Layout: an integer of k bytes is written least significant byte first; a double is the
// little-endian image of its IEEE-754 bits; a vector or string is a uint64 element count
// followed by its elements.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace unjam {

// Thrown when a reader runs past the end of its bytes or meets an impossible length.
class ByteStreamError : public std::runtime_error {
 public:
  explicit ByteStreamError(const std::string& what) : std::runtime_error(what) {}
};

template <typename T>
concept ByteValue = std::is_arithmetic_v<T> || std::is_enum_v<T>;

class ByteWriter {
 public:
  template <ByteValue T>
  void put(T value) {
    append_le(to_bits(value), sizeof(T));
  }
  template <ByteValue T>
  void put_vector(std::span<const T> values) {
    put<std::uint64_t>(values.size());
    for (T v : values) put(v);
  }
  template <ByteValue T>
  void put_vector(const std::vector<T>& values) {
    put_vector(std::span<const T>(values));
  }
  void put_string(std::string_view text);
  // Raw bytes without a length prefix.
  void put_raw(std::span<const std::uint8_t> bytes);

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  template <ByteValue T>
  static std::uint64_t to_bits(T value) {
    if constexpr (std::is_enum_v<T>) {
      return static_cast<std::uint64_t>(static_cast<std::underlying_type_t<T>>(value));
    } else if constexpr (std::is_same_v<T, double>) {
      return std::bit_cast<std::uint64_t>(value);
    } else if constexpr (std::is_same_v<T, float>) {
      return std::bit_cast<std::uint32_t>(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      return value ? 1 : 0;
    } else {
      static_assert(std::is_integral_v<T>, "unsupported ByteValue");
      return static_cast<std::uint64_t>(value);  // two's complement, truncated to sizeof(T)
    }
  }
  void append_le(std::uint64_t bits, std::size_t size);

  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  template <ByteValue T>
  T get() {
    return from_bits<T>(read_le(sizeof(T)));
  }
  template <ByteValue T>
  std::vector<T> get_vector() {
    const std::size_t n = get_count(sizeof(T));
    std::vector<T> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) out.push_back(get<T>());
    return out;
  }
  std::string get_string();
  // The next n raw bytes.
  std::span<const std::uint8_t> get_raw(std::size_t n);

  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  template <ByteValue T>
  static T from_bits(std::uint64_t bits) {
    if constexpr (std::is_enum_v<T>) {
      return static_cast<T>(static_cast<std::underlying_type_t<T>>(bits));
    } else if constexpr (std::is_same_v<T, double>) {
      return std::bit_cast<double>(bits);
    } else if constexpr (std::is_same_v<T, float>) {
      return std::bit_cast<float>(static_cast<std::uint32_t>(bits));
    } else if constexpr (std::is_same_v<T, bool>) {
      return bits != 0;
    } else {
      return static_cast<T>(bits);
    }
  }
  std::uint64_t read_le(std::size_t size);
  // A uint64 element count, checked against the bytes left (each element has elem_size bytes).
  std::size_t get_count(std::size_t elem_size);

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace unjam

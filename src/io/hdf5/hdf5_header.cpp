#include "hdf5_header.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>

#include "atomic_file.hpp"

namespace unjam {
namespace {

constexpr std::array<std::uint8_t, 16> kMagic{'u', 'n', 'j', 'a', 'm', ' ', 'h', 'd',
                                              'f', '5', ' ', 'f', 'i', 'l', 'e', '\n'};
// The HDF5 format signature, at byte 0 of a file without a user block.
constexpr std::array<std::uint8_t, 8> kHdf5Signature{0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
constexpr std::size_t kVersionAt = 16, kSizeAt = 20, kLengthAt = 24, kCrcAt = 32, kZeroFrom = 36;

template <typename T>
T load_le(std::span<const std::uint8_t> bytes, std::size_t at) {
  T value = 0;
  for (std::size_t k = 0; k < sizeof(T); ++k) value |= static_cast<T>(bytes[at + k]) << (8 * k);
  return value;
}

template <typename T>
void store_le(std::vector<std::uint8_t>& bytes, std::size_t at, T value) {
  for (std::size_t k = 0; k < sizeof(T); ++k)
    bytes[at + k] = static_cast<std::uint8_t>(value >> (8 * k));
}

// zlib's crc32 takes at most 4 GiB at a time (uInt).
std::uint32_t crc32_of(std::span<const std::uint8_t> bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::size_t at = 0; at < bytes.size();) {
    const std::size_t n = std::min<std::size_t>(bytes.size() - at, 1U << 30);
    crc = crc32(crc, bytes.data() + at, static_cast<uInt>(n));
    at += n;
  }
  return static_cast<std::uint32_t>(crc);
}

bool starts_with(std::span<const std::uint8_t> bytes, std::span<const std::uint8_t> prefix,
                 std::size_t at = 0) {
  return bytes.size() >= at + prefix.size() &&
         std::equal(prefix.begin(), prefix.end(), bytes.begin() + static_cast<std::ptrdiff_t>(at));
}

Hdf5HeaderCheck invalid(const std::string& name, const std::string& reason) {
  return {Hdf5HeaderState::invalid, fmt::format("{}: {}", name, reason)};
}

}  // namespace

void seal_hdf5_image(std::vector<std::uint8_t>& image) {
  if (image.size() < kHdf5HeaderSize || !starts_with(image, kHdf5Signature, kHdf5HeaderSize))
    throw std::invalid_argument("seal_hdf5_image: not an HDF5 image with a 512-byte user block");
  std::fill(image.begin(), image.begin() + kHdf5HeaderSize, std::uint8_t{0});
  std::copy(kMagic.begin(), kMagic.end(), image.begin());
  store_le<std::uint32_t>(image, kVersionAt, kHdf5HeaderVersion);
  store_le<std::uint32_t>(image, kSizeAt, kHdf5HeaderSize);
  store_le<std::uint64_t>(image, kLengthAt, image.size());
  const std::span<const std::uint8_t> body(image.data() + kHdf5HeaderSize,
                                           image.size() - kHdf5HeaderSize);
  store_le<std::uint32_t>(image, kCrcAt, crc32_of(body));
}

Hdf5HeaderCheck inspect_hdf5_image(std::span<const std::uint8_t> bytes, const std::string& name) {
  if (starts_with(bytes, kHdf5Signature))
    return {Hdf5HeaderState::legacy,
            fmt::format("{}: an HDF5 file without unjam's checksum header (written by an older "
                        "unjam or another program): check it and add the header with `unjam "
                        "convert --rehash {}`",
                        name, name)};
  if (bytes.empty()) return invalid(name, "empty file, not an unjam HDF5 file");
  if (!starts_with(bytes, kMagic)) {
    if (bytes.size() < kMagic.size() && std::equal(bytes.begin(), bytes.end(), kMagic.begin()))
      return invalid(name,
                     fmt::format("truncated: {} bytes, not even unjam's header", bytes.size()));
    return invalid(name, "not an unjam HDF5 file (no \"unjam hdf5 file\" header)");
  }
  if (bytes.size() < kHdf5HeaderSize)
    return invalid(name, fmt::format("truncated: {} bytes, not even unjam's {}-byte header",
                                     bytes.size(), kHdf5HeaderSize));
  const auto version = load_le<std::uint32_t>(bytes, kVersionAt);
  if (version != kHdf5HeaderVersion)
    return invalid(name, fmt::format("header version {}, this unjam reads version {}", version,
                                     kHdf5HeaderVersion));
  const auto size = load_le<std::uint32_t>(bytes, kSizeAt);
  if (size != kHdf5HeaderSize)
    return invalid(name, fmt::format("header size {}, expected {}: the header is corrupted", size,
                                     kHdf5HeaderSize));
  const auto length = load_le<std::uint64_t>(bytes, kLengthAt);
  if (length != bytes.size())
    return invalid(
        name, fmt::format("{}: {} bytes, the header says {}",
                          bytes.size() < length ? "truncated" : "extended", bytes.size(), length));
  for (std::size_t k = kZeroFrom; k < kHdf5HeaderSize; ++k)
    if (bytes[k] != 0)
      return invalid(name, fmt::format("header byte {} is not zero: the header is corrupted", k));
  const std::uint32_t stored = load_le<std::uint32_t>(bytes, kCrcAt);
  const std::uint32_t actual = crc32_of(bytes.subspan(kHdf5HeaderSize));
  if (stored != actual)
    return invalid(name, fmt::format("checksum mismatch (header crc32 {:08x}, contents {:08x}): "
                                     "the file is corrupted",
                                     stored, actual));
  if (!starts_with(bytes, kHdf5Signature, kHdf5HeaderSize))
    return invalid(name, "no HDF5 superblock after unjam's header");
  return {Hdf5HeaderState::valid, {}};
}

void check_hdf5_image(std::span<const std::uint8_t> bytes, const std::string& name) {
  const Hdf5HeaderCheck check = inspect_hdf5_image(bytes, name);
  if (check.state != Hdf5HeaderState::valid) throw IoError(check.reason);
}

}  // namespace unjam

#include "byte_stream.hpp"

#include <fmt/format.h>

namespace unjam {

void ByteWriter::append_le(std::uint64_t bits, std::size_t size) {
  for (std::size_t k = 0; k < size; ++k)
    bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
}

void ByteWriter::put_string(std::string_view text) {
  put<std::uint64_t>(text.size());
  bytes_.insert(bytes_.end(), text.begin(), text.end());
}

void ByteWriter::put_raw(std::span<const std::uint8_t> bytes) {
  bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
}

std::uint64_t ByteReader::read_le(std::size_t size) {
  const std::span<const std::uint8_t> b = get_raw(size);
  std::uint64_t bits = 0;
  for (std::size_t k = 0; k < size; ++k) bits |= static_cast<std::uint64_t>(b[k]) << (8 * k);
  return bits;
}

std::span<const std::uint8_t> ByteReader::get_raw(std::size_t n) {
  if (n > remaining())
    throw ByteStreamError(fmt::format(
        "byte stream: read of {} bytes at offset {} past the end ({})", n, pos_, bytes_.size()));
  const std::span<const std::uint8_t> out = bytes_.subspan(pos_, n);
  pos_ += n;
  return out;
}

std::size_t ByteReader::get_count(std::size_t elem_size) {
  const std::uint64_t n = get<std::uint64_t>();
  // Checked before allocating: a corrupt length must not allocate gigabytes.
  if (n > remaining() / elem_size)
    throw ByteStreamError(fmt::format(
        "byte stream: length {} at offset {} exceeds the {} bytes left", n, pos_ - 8, remaining()));
  return static_cast<std::size_t>(n);
}

std::string ByteReader::get_string() {
  const std::span<const std::uint8_t> b = get_raw(get_count(1));
  return std::string(b.begin(), b.end());
}

}  // namespace unjam

// unjam's header in the HDF5 user block: every HDF5 file unjam writes starts with 512 bytes that
// libhdf5 skips (the file is created with H5Pset_userblock; libhdf5 finds its superblock at
// 0, 512, 1024, ...) and unjam fills after the file is complete:
//
//   offset  size  field
//        0    16  magic "unjam hdf5 file\n"
//       16     4  header version, uint32 little-endian (1)
//       20     4  header size, uint32 LE (512; the HDF5 superblock starts there)
//       24     8  file length in bytes, uint64 LE (the whole file, header included)
//       32     4  CRC-32 (zlib's, as gzip and PNG) of bytes [512, length), uint32 LE
//       36   476  zero
//
// Every reader checks it from the plain bytes before libhdf5 sees any of them
// (check_hdf5_image), then opens exactly the bytes it checked (an image in memory), so a file
// changed between the check and the open is not parsed. Why: libhdf5 has memory errors on
// corrupt metadata (a use-after-free in H5Aopen, allocations of gigabytes, found by fuzzing)
// that unjam cannot fix; a truncated file, a bit flip or a file that is not unjam's is now one
// line before the parser runs. What it is not: a signature. Anyone can recompute a CRC, so a
// file crafted to attack libhdf5 still reaches it; the header protects against accidents
// (disks, copies, transfers, editing tools), the per-dataset checksums and check_world against
// wrong contents.
//
// Why CRC-32 and not the 64-bit FNV-1a of the dataset checksums: the same function is in zlib
// (already linked by libhdf5 and libpng) and in Python's standard library, at memory speed in
// both, so python/unjam/io.py checks the header too; it detects every burst of up to 32 bits
// and any other corruption but one in 4·10⁹, and the length is checked on its own.
//
// Files without the header (unjam before it, or another program) are refused with one line
// saying how to convert them: `unjam convert --rehash FILE` reads such a file once, validates
// its contents (per-dataset checksums, check_world) and rewrites it with the header. Accepting
// them with a warning was rejected: every later read would again give unchecked bytes to the
// parser, and a warning scrolls away in an ensemble of thousands of runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace unjam {

inline constexpr std::size_t kHdf5HeaderSize = 512;
inline constexpr std::uint32_t kHdf5HeaderVersion = 1;

// Fills the header of a complete image: kHdf5HeaderSize bytes (overwritten) followed by the
// HDF5 file from its superblock. Throws std::invalid_argument if no superblock is at byte 512.
void seal_hdf5_image(std::vector<std::uint8_t>& image);

// What the first bytes of a file are.
enum class Hdf5HeaderState {
  valid,    // unjam's header, length and CRC match
  legacy,   // a plain HDF5 file (its signature at byte 0): unjam before the header, or others
  invalid,  // anything else: truncated, corrupted, not an HDF5 file
};

// Checks `bytes` (a whole file); `name` is for the message. Returns the state and, unless
// valid, the one-line reason ("NAME: ...").
struct Hdf5HeaderCheck {
  Hdf5HeaderState state = Hdf5HeaderState::invalid;
  std::string reason;
};
Hdf5HeaderCheck inspect_hdf5_image(std::span<const std::uint8_t> bytes, const std::string& name);

// Throws IoError with the reason unless the header is valid.
void check_hdf5_image(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace unjam

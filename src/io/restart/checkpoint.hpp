// Checkpoints of a run: the World (bit-exact, warm-start impulses and statuses included) and the
// run layer's own state as opaque bytes, in two generations <dir>/checkpoint.0 and
// <dir>/checkpoint.1. Each save replaces the older (or an unusable) generation, atomically, so
// a crash during a save leaves the newer one intact.
//
// File layout (little-endian):
//   bytes  0..7   magic "UNJAMCKP"
//          8..11  format version (uint32: 2; 1, without the contacts' slips, is still read),
//                 12..15 zero
//         16..23  sequence number (uint64): 1 for the first save in a directory, then +1
//         24..31  payload length in bytes (uint64)
//         32..39  FNV-1a 64 (StateHash) of bytes 0..31 followed by the payload
//         40..    payload: the World (world_bytes.hpp), then run_state as a byte vector
// A truncated or corrupted file fails the length or checksum test and is not used.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "world.hpp"

namespace unjam {

struct SavedCheckpoint {
  int generation = 0;          // the file written: checkpoint.<generation>
  std::uint64_t sequence = 0;  // its sequence number
};

struct LoadedCheckpoint {
  World world;
  std::vector<std::uint8_t> run_state;
  int generation = 0;          // the file read: checkpoint.<generation>
  std::uint64_t sequence = 0;  // its sequence number
  std::string warning;         // one line if a checkpoint file was unusable, else empty
};

// Writes a new generation into `dir` (created if missing). Throws IoError on failure, leaving
// the older generations as they were.
SavedCheckpoint save_checkpoint(const std::filesystem::path& dir, const World& world,
                                const std::vector<std::uint8_t>& run_state);
// The newest usable generation in `dir`. Falls back to the other generation, with a warning,
// when one is truncated or corrupt; throws IoError if neither is usable.
LoadedCheckpoint load_checkpoint(const std::filesystem::path& dir);
// True if `dir` holds a checkpoint file (usable or not).
bool has_checkpoint(const std::filesystem::path& dir);
// The path of generation 0 or 1 in `dir`.
std::filesystem::path checkpoint_path(const std::filesystem::path& dir, int generation);

}  // namespace unjam

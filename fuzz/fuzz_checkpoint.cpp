// Fuzz target: the checkpoint reader (load_checkpoint: header, length, checksum, World bytes,
// check_world). Any file must be loaded or refused with an IoError. The checksum makes a
// mutated file fail early, so half the inputs get a valid checksum recomputed over them: the
// decoder behind it is fuzzed too.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "checkpoint.hpp"
#include "state_hash.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                           ("unjam_fuzz_checkpoint_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::vector<std::uint8_t> bytes(data, data + size);
  if (size > 40 && (data[0] & 1)) {  // recompute the checksum (layout in checkpoint.hpp)
    const std::uint64_t length = size - 40;
    std::memcpy(bytes.data() + 24, &length, 8);
    unjam::StateHash h;
    h.add(std::span<const std::uint8_t>(bytes.data(), 32));
    h.add(std::span<const std::uint8_t>(bytes.data() + 40, size - 40));
    const std::uint64_t sum = h.value();
    std::memcpy(bytes.data() + 32, &sum, 8);
  }
  std::ofstream(unjam::checkpoint_path(dir, 0), std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  try {
    unjam::load_checkpoint(dir);
  } catch (const unjam::IoError&) {
  }
  return 0;
}

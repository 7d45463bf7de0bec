// Fuzz target: the HDF5 snapshot and pile reader (read_snapshot, with its checksums and
// check_world). Any file must give a Snapshot or an IoError. HDF5 reads files, not memory, so
// the input goes to a file of this process first (plainly written: no fsync per input).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "atomic_file.hpp"
#include "snapshot_hdf5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("unjam_fuzz_snapshot_" + std::to_string(getpid()));
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), size);
  try {
    unjam::read_snapshot(file);
  } catch (const unjam::IoError&) {
  }
  return 0;
}

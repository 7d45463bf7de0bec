// Fuzz target: the HDF5 snapshot and pile reader (read_snapshot: attributes, array lengths and
// types, dataset checksums, check_world). The input is a script of HDF5 objects (hdf5_script.hpp)
// written as a valid, sealed file, so libFuzzer explores unjam's validation of the contents;
// any such file must give a Snapshot or an IoError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "hdf5_script.hpp"
#include "snapshot_hdf5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("unjam_fuzz_snapshot_" + std::to_string(getpid()) + ".h5");
  return unjam::fuzz::fuzz_reader({data, size}, file,
                                  [](const std::filesystem::path& f) { unjam::read_snapshot(f); });
}

// Fuzz target: the HDF5 snapshot and pile reader (read_snapshot: attributes, array lengths and
// types, dataset checksums, check_world). The input is a script of HDF5 objects (hdf5_script.hpp)
// written as a valid, sealed file, so libFuzzer explores unjam's validation of the contents;
// any such file must give a Snapshot or an IoError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "atomic_file.hpp"
#include "hdf5_script.hpp"
#include "snapshot_hdf5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("unjam_fuzz_snapshot_" + std::to_string(getpid()) + ".h5");
  std::vector<std::uint8_t> image;
  try {
    image = unjam::fuzz::build_hdf5({data, size});
  } catch (const unjam::IoError&) {
    return 0;  // a script unjam's writer refuses (a name used twice): nothing to read
  }
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(image.data()),
             static_cast<std::streamsize>(image.size()));
  try {
    unjam::read_snapshot(file);
  } catch (const unjam::IoError&) {
  }
  return 0;
}

// Fuzz target: the HDF5 contact-problem dump reader (read_contact_problem: attributes, array
// lengths and types, dataset checksums, check_problem). The input is a script of HDF5 objects
// (hdf5_script.hpp) written as a valid, sealed file, so libFuzzer explores unjam's validation of
// the contents; any such file must give a ContactProblem or an IoError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "atomic_file.hpp"
#include "hdf5_script.hpp"
#include "problem_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("unjam_fuzz_problem_dump_" + std::to_string(getpid()) + ".h5");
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
    unjam::read_contact_problem(file);
  } catch (const unjam::IoError&) {
  }
  return 0;
}

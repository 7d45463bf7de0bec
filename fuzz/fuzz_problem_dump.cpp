// Fuzz target: the HDF5 contact-problem dump reader (read_contact_problem: attributes, array
// lengths and types, dataset checksums, check_problem). The input is a script of HDF5 objects
// (hdf5_script.hpp) written as a valid, sealed file, so libFuzzer explores unjam's validation of
// the contents; any such file must give a ContactProblem or an IoError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "hdf5_script.hpp"
#include "problem_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("unjam_fuzz_problem_dump_" + std::to_string(getpid()) + ".h5");
  return unjam::fuzz::fuzz_reader(
      {data, size}, file, [](const std::filesystem::path& f) { unjam::read_contact_problem(f); });
}

// Fuzz target: the checksum header every HDF5 file starts with (hdf5_header.hpp), the gate before
// libhdf5. Arbitrary bytes must be judged without a crash; unless they carry a valid header
// (which libFuzzer may forge: a CRC is no secret), they are refused with one line naming the
// file, and both HDF5 readers refuse them with that same line, before libhdf5 parses a byte.
// Bytes with a valid header are not given to the readers: that would fuzz libhdf5's parser,
// which the snapshot and problem_dump targets avoid by writing their files themselves.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "atomic_file.hpp"
#include "hdf5_header.hpp"
#include "problem_dump.hpp"
#include "snapshot_hdf5.hpp"

namespace {

template <typename Read>
void expect_refusal(Read read, const std::string& reason) {
  try {
    read();
  } catch (const unjam::IoError& e) {
    if (e.what() == reason) return;
  }
  std::abort();  // read, or refused otherwise than by the gate
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("unjam_fuzz_hdf5_header_" + std::to_string(getpid()) + ".h5");
  const std::string name = file.string();
  const unjam::Hdf5HeaderCheck check = unjam::inspect_hdf5_image({data, size}, name);
  if (check.state == unjam::Hdf5HeaderState::valid) return 0;
  if (check.reason.rfind(name + ": ", 0) != 0 || check.reason.find('\n') != std::string::npos)
    std::abort();  // not one line naming the file
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  expect_refusal([&] { unjam::read_snapshot(file); }, check.reason);
  expect_refusal([&] { unjam::read_contact_problem(file); }, check.reason);
  return 0;
}

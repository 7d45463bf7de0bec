// A main for the fuzz targets when they are built without libFuzzer (the default build): runs
// every file given, or every file of every directory given, through LLVMFuzzerTestOneInput once.
// The ctests fuzz_replay_* run the seed corpus this way, so the targets build and pass in CI.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "atomic_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    if (std::filesystem::is_directory(argv[i])) {
      for (const auto& e : std::filesystem::directory_iterator(argv[i]))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.emplace_back(argv[i]);
    }
  }
  for (const auto& f : files) {
    const std::vector<std::uint8_t> bytes = unjam::read_file_bytes(f);
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::printf("replayed %zu inputs\n", files.size());
  return 0;
}

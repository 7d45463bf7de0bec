// Crash-safe file replacement: the bytes go to a temporary file in the same directory, which is
// fsynced and renamed over the final name, then the directory is fsynced. rename(2) within one
// file system is atomic, so a reader (or a run resumed after a crash) sees either the old file
// or the complete new one, never a half-written file under the final name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace unjam {

// Thrown by every io write or read that fails; the message is one line naming the path.
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& what) : std::runtime_error(what) {}
};

// Replaces `path` by a file holding `bytes`. On failure removes the temporary and throws IoError.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// Replaces `path` by the file that `write` creates at the temporary path it is given (for
// libraries that open files themselves, like HDF5). If `write` throws, or the commit fails, the
// temporary is removed and IoError is thrown (the message of `write`'s exception included).
void write_file_atomically_with(
    const std::filesystem::path& path,
    const std::function<void(const std::filesystem::path& temp)>& write);

// Removes the temporaries ".<name>.tmp.<pid>.<k>" that writers killed mid-write (kill -9) left
// under `dir`, recursively. Returns how many were removed. Call it before resuming work there.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);
// Whether `filename` has the form of write_file_atomically's temporaries (".<name>.tmp.<pid>.<k>").
bool is_temporary_name(const std::string& filename);

// Throws IoError unless `path` is a regular file (after symbolic links): called before opening
// any input, since opening a FIFO blocks until a writer comes and a device never ends.
void require_regular_file(const std::filesystem::path& path);

// The whole content of `path`; throws IoError if it cannot be read or is not a regular file.
std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path);

}  // namespace unjam

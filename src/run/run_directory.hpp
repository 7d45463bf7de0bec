// What makes a directory unjam's own: a marker file DIR/.unjam-dir written when unjam creates
// a run or ensemble directory. `--force` replaces only such a directory (or an empty one),
// never a plain file, the current directory (or one above it) or a directory of other files.
// The marker of a run directory also holds the hash of its resolved configuration, so `resume`
// can refuse a config.toml edited since the run began.
//
// Marker text (one "key = value" per line):
//   unjam = run | ensemble
//   config_hash = <16 hex digits>      (run directories: FNV-1a 64 of the resolved config.toml)
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace unjam {

constexpr const char* kMarkerFileName = ".unjam-dir";

// Writes DIR/.unjam-dir for a directory of `kind` ("run" or "ensemble").
void write_directory_marker(const std::filesystem::path& dir, const std::string& kind,
                            std::optional<std::uint64_t> config_hash = {});
// True if DIR holds unjam's marker.
bool has_directory_marker(const std::filesystem::path& dir);
// The configuration hash in DIR's marker, if there is one.
std::optional<std::uint64_t> marker_config_hash(const std::filesystem::path& dir);

// Throws IoError (one line, the reason) unless `path` may be removed by --force: a directory
// unjam created (its marker), or an empty directory; never a file, a symbolic link, "/", the
// current directory or one of its ancestors.
void check_replaceable(const std::filesystem::path& path);

// FNV-1a 64 of a text (the resolved configuration).
std::uint64_t text_hash(const std::string& text);

}  // namespace unjam

#include "run_directory.hpp"

#include <fmt/format.h>

#include <sstream>

#include "atomic_file.hpp"

namespace unjam {
namespace fs = std::filesystem;
namespace {

std::optional<std::string> marker_value(const fs::path& dir, const std::string& key) {
  const fs::path marker = dir / kMarkerFileName;
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return std::nullopt;
  const std::vector<std::uint8_t> bytes = read_file_bytes(marker);
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  for (std::string line; std::getline(in, line);) {
    const std::string prefix = key + " = ";
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return std::nullopt;
}

// True if `inner` is `outer` or lies below it (both made absolute and normal).
bool is_within(const fs::path& inner, const fs::path& outer) {
  const fs::path a = fs::weakly_canonical(inner), b = fs::weakly_canonical(outer);
  auto ai = a.begin();
  for (auto bi = b.begin(); bi != b.end(); ++bi, ++ai) {
    if (bi->empty()) continue;  // a trailing separator
    if (ai == a.end() || *ai != *bi) return false;
  }
  return true;
}

// Nothing in `dir` but write_file_atomically's temporaries (none of them a directory): what a
// directory unjam was creating holds when the process was killed before its marker was renamed
// into place.
bool holds_only_temporaries(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (!entry.is_regular_file() || !is_temporary_name(entry.path().filename().string()))
      return false;
  return true;
}

}  // namespace

std::uint64_t text_hash(const std::string& text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001B3ULL;
  return h;
}

void write_directory_marker(const fs::path& dir, const std::string& kind,
                            std::optional<std::uint64_t> config_hash) {
  std::string text = "unjam = " + kind + "\n";
  if (config_hash) text += fmt::format("config_hash = {:016x}\n", *config_hash);
  write_file_atomically(dir / kMarkerFileName, text);
}

bool has_directory_marker(const fs::path& dir) {
  return marker_value(dir, "unjam").has_value();
}

std::optional<std::uint64_t> marker_config_hash(const fs::path& dir) {
  const std::optional<std::string> v = marker_value(dir, "config_hash");
  if (!v || v->size() != 16 || v->find_first_not_of("0123456789abcdef") != std::string::npos)
    return std::nullopt;
  return std::stoull(*v, nullptr, 16);
}

void check_replaceable(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  const std::string p = path.string();
  if (fs::is_symlink(st))
    throw IoError("--force refuses " + p + ": a symbolic link, not a directory unjam created");
  if (!fs::is_directory(st))
    throw IoError("--force refuses " + p + ": not a directory (unjam replaces only its own)");
  if (is_within(fs::current_path(), path))
    throw IoError("--force refuses " + p + ": it is the current directory or contains it");
  if (has_directory_marker(path) || holds_only_temporaries(path)) return;
  throw IoError("--force refuses " + p + ": not a directory unjam created (no " + kMarkerFileName +
                " in it); remove it yourself or choose another directory");
}

}  // namespace unjam

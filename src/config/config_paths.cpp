#include "config_paths.hpp"

#include <fstream>
#include <sstream>

#include "config_text.hpp"

namespace unjam {
namespace {

// The line of `key` in table [table] of a TOML text (1-based; 0 when not found): enough for the
// message of a key whose value parsed but names a missing file.
int key_line(const std::string& text, const std::string& table, const std::string& key) {
  std::istringstream in(text);
  std::string current;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    if (line[first] == '[') {
      current = line.substr(first + 1, line.find(']') - first - 1);
      continue;
    }
    if (current == table && line.compare(first, key.size(), key) == 0 &&
        line.find_first_not_of(" \t", first + key.size()) == line.find('=', first))
      return n;
  }
  return 0;
}

}  // namespace

std::string path_from_config(const std::filesystem::path& config_file, const std::string& path) {
  if (path.empty()) return path;
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return std::filesystem::absolute(config_file.parent_path() / p).lexically_normal().string();
}

void resolve_config_paths(RunConfig& config, const std::filesystem::path& config_file) {
  config.pile_file = path_from_config(config_file, config.pile_file);
}

void check_referenced_files(const RunConfig& config, const std::filesystem::path& config_file) {
  if (config.pile_file.empty()) return;
  std::string reason;
  if (!std::filesystem::exists(config.pile_file))
    reason = "no such file: " + config.pile_file;
  else if (std::filesystem::is_directory(config.pile_file))
    reason = "is a directory, not a pile file: " + config.pile_file;
  else if (!std::ifstream(config.pile_file, std::ios::binary))
    reason = "cannot be read (permissions?): " + config.pile_file;
  if (reason.empty()) return;
  const int line = key_line(config_file_text(config_file), "pile", "file");
  throw ConfigError(config_file.string(), line, "pile.file",
                    reason + " (paths are relative to the configuration's directory)");
}

}  // namespace unjam

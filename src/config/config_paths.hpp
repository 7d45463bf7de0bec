// Paths in a configuration file are relative to the file's own directory, not to the directory
// the program was started in: a configuration and the pile beside it can be moved together.
// (A run directory's config.toml follows the same rule: an ensemble's runs name their pile
// relative to the run directory.)
#pragma once

#include <filesystem>
#include <string>

#include "run_config.hpp"

namespace unjam {

// `path` as written in `config_file`: absolute as it is, else joined to the file's directory
// and made absolute. "" stays "".
std::string path_from_config(const std::filesystem::path& config_file, const std::string& path);
// RunConfig::pile_file of a configuration read from `config_file`, made absolute.
void resolve_config_paths(RunConfig& config, const std::filesystem::path& config_file);
// Throws ConfigError (FILE:LINE: pile.file: reason) when a file the configuration names does not
// exist or cannot be read; `config` has its paths resolved.
void check_referenced_files(const RunConfig& config, const std::filesystem::path& config_file);

}  // namespace unjam

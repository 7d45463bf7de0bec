// unjam inspect on an ensemble (or reproduce) directory: the specification, then every run with
// its state (complete, running, interrupted, failed, pending) and its numbers so far.
#pragma once

#include <filesystem>

namespace unjam::cli {

// True when `dir` holds an ensemble (ensemble.toml and ensemble.json).
bool is_ensemble_dir(const std::filesystem::path& dir);
void inspect_ensemble(const std::filesystem::path& dir);

}  // namespace unjam::cli

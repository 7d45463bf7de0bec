// The files of a run directory (SPEC §8).
#pragma once

#include <filesystem>

namespace unjam {

struct RunPaths {
  explicit RunPaths(std::filesystem::path run_dir) : dir(std::move(run_dir)) {}
  std::filesystem::path dir;
  std::filesystem::path config() const { return dir / "config.toml"; }
  std::filesystem::path provenance() const { return dir / "provenance.json"; }
  std::filesystem::path log() const { return dir / "log.txt"; }
  std::filesystem::path series() const { return dir / "series.csv"; }
  // Wall-clock time per sample: the one output that differs between identical runs.
  std::filesystem::path timing() const { return dir / "timing.csv"; }
  std::filesystem::path summary() const { return dir / "summary.json"; }
  std::filesystem::path pile() const { return dir / "pile.h5"; }
  std::filesystem::path snapshots() const { return dir / "snapshots"; }
  std::filesystem::path collection() const { return dir / "snapshots.pvd"; }  // time: t [s]
  // The same snapshots with θ_g [°] as ParaView's time value.
  std::filesystem::path theta_collection() const { return dir / "snapshots_theta.pvd"; }
  std::filesystem::path pictures() const { return dir / "pictures"; }
  std::filesystem::path checkpoints() const { return dir / "checkpoint"; }
  // Contact problems of unconverged steps (output.unconverged_problems).
  std::filesystem::path problems() const { return dir / "problems"; }
};

}  // namespace unjam

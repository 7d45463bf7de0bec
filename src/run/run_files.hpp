// The files of a run directory other than the series: snapshots (HDF5, VTK, PNG) and their
// collection, the pile file, the summary and the provenance.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "protocol_runner.hpp"
#include "run_config.hpp"
#include "run_paths.hpp"
#include "run_state.hpp"
#include "vtk_writer.hpp"

namespace unjam {

// snapshots/STEM.h5 and STEM.vtm (with its blocks in STEM/), and pictures/STEM.png when
// `picture` (its strong/weak split by `measure`, as series.csv's). `run_state` goes into the
// HDF5 file (/run/state) for pile.start = "continue".
void write_snapshot_files(const RunPaths& paths, const std::string& stem, const World& world,
                          double h, bool picture, std::span<const std::uint8_t> run_state = {},
                          const VtkOptions& vtk = {}, const MeasureSettings& measure = {});
// snapshots.pvd listing every snapshot written so far with its time t [s], and
// snapshots_theta.pvd listing the same files with θ_g [°] as their time value.
void write_collection(const RunPaths& paths, const std::vector<SnapshotEntry>& entries);
// pile.h5: the final state, the starting point of protocol runs (`pile_file`).
void write_pile(const RunPaths& paths, const World& world, double h);
// summary.json: what the run is and its key numbers; no wall-clock values (deterministic).
void write_summary(const RunPaths& paths, const RunConfig& config, const World& world,
                   const ProtocolState& protocol, const RunState& state, const std::string& status);
// provenance.json: version, git revision, compiler and flags, seed.
void write_provenance(const RunPaths& paths, const RunConfig& config);

// Pile figures of SPEC §3: solid fraction of the pile region, coordination, thickness in d̄.
struct PileFigures {
  double solid_fraction, coordination, thickness;
};
PileFigures pile_figures(const World& world, const RunConfig& config);

}  // namespace unjam

#include "run_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "atomic_file.hpp"
#include "git_revision.hpp"
#include "json_writer.hpp"
#include "pile_picture.hpp"
#include "sample.hpp"
#include "series_columns.hpp"
#include "snapshot_hdf5.hpp"
#include "surface.hpp"
#include "vtk_writer.hpp"

#ifndef UNJAM_CXX_FLAGS
#define UNJAM_CXX_FLAGS "unknown"
#endif

namespace unjam {
namespace {

double sample_value(const World& world, const RunConfig& config, const std::string& column) {
  const std::vector<std::string> names = column_names(ColumnKind::observable);
  const std::vector<double> values = measure_sample(world, config.h, config.measure, {});
  const auto it = std::find(names.begin(), names.end(), column);
  return it == names.end() ? std::nan("") : values[it - names.begin()];
}

}  // namespace

void write_snapshot_files(const RunPaths& paths, const std::string& stem, const World& world,
                          double h, bool picture, std::span<const std::uint8_t> run_state,
                          const VtkOptions& vtk, const MeasureSettings& measure) {
  write_snapshot(paths.snapshots() / (stem + ".h5"), world, h, run_state);
  write_vtk_snapshot(paths.snapshots() / (stem + ".vtm"), world, h, vtk);
  PictureSettings settings;
  settings.measure = measure;
  if (picture) write_pile_picture(paths.pictures() / (stem + ".png"), world, settings);
}

void write_collection(const RunPaths& paths, const std::vector<SnapshotEntry>& entries) {
  std::vector<PvdEntry> by_time, by_angle;
  for (const SnapshotEntry& e : entries) {
    by_time.push_back({e.time, "snapshots/" + e.stem + ".vtm"});
    by_angle.push_back({e.tilt_deg, "snapshots/" + e.stem + ".vtm"});
  }
  write_pvd(paths.collection(), by_time);
  write_pvd(paths.theta_collection(), by_angle);
}

void write_pile(const RunPaths& paths, const World& world, double h) {
  write_snapshot(paths.pile(), world, h);
}

PileFigures pile_figures(const World& world, const RunConfig& config) {
  const FreeSurface surface = free_surface(world.disks, world.box, config.measure);
  double area = 0;
  for (double r : world.disks.r) area += kPi * r * r;
  const double volume = world.box.length * surface.mean_height;
  return {area / volume, sample_value(world, config, "z"),
          surface.mean_height / world.disks.mean_diameter()};
}

void write_summary(const RunPaths& paths, const RunConfig& config, const World& world,
                   const ProtocolState& protocol, const RunState& state,
                   const std::string& status) {
  const PileFigures pile = pile_figures(world, config);
  JsonObject j;
  j.add("name", json_string(config.name))
      .add("protocol", json_string(preset_name(config.protocol.preset)))
      .add("seed", std::to_string(config.pile.seed))
      .add("pile_file", json_string(config.pile_file))
      .add("status", json_string(status))
      .add("steps", std::to_string(world.step))
      .add("disks", std::to_string(world.disks.size()))
      .add("theta_a", json_number(protocol.theta_a))
      .add("theta_r", json_number(protocol.theta_r))
      .add("onset_rule", json_string(onset_rule_name(protocol.onset_rule)))
      .add("onset_ek", json_number(protocol.onset_ek))
      .add("rearrangements", std::to_string(protocol.rearrangements))
      .add("solid_fraction", json_number(pile.solid_fraction))
      .add("coordination", json_number(pile.coordination))
      .add("thickness", json_number(pile.thickness))
      .add("unconverged_steps", std::to_string(state.unconverged_steps))
      .add("max_overlap", json_number(state.max_overlap / world.disks.mean_diameter()))
      .add("hash", fmt::format("\"{:016x}\"", state_hash(world)));
  write_file_atomically(paths.summary(), j.block() + "\n");
}

void write_provenance(const RunPaths& paths, const RunConfig& config) {
  JsonObject j;
  j.add("program", json_string("unjam"))
      .add("version", json_string(UNJAM_VERSION))
      .add("git_revision", json_string(UNJAM_GIT_REVISION))
      .add("compiler", json_string(__VERSION__))
      .add("flags", json_string(UNJAM_CXX_FLAGS))
      .add("threads", "1")
      .add("seed", std::to_string(config.pile.seed));
  write_file_atomically(paths.provenance(), j.block() + "\n");
}

}  // namespace unjam

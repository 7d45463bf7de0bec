#include "run_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "atomic_file.hpp"
#include "pile_picture.hpp"
#include "round_trip_text.hpp"
#include "sample.hpp"
#include "snapshot_hdf5.hpp"
#include "surface.hpp"
#include "vtk_writer.hpp"

#ifndef UNJAM_GIT_REVISION
#define UNJAM_GIT_REVISION "unknown"
#endif
#ifndef UNJAM_CXX_FLAGS
#define UNJAM_CXX_FLAGS "unknown"
#endif

namespace unjam {
namespace {

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::string s;
  append_round_trip(s, v);
  return s;
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

double sample_value(const World& world, const RunConfig& config, const std::string& column) {
  const std::vector<std::string> names = sample_column_names();
  const std::vector<double> values = measure_sample(world, config.step.h, config.measure, {});
  const auto it = std::find(names.begin(), names.end(), column);
  return it == names.end() ? std::nan("") : values[it - names.begin()];
}

}  // namespace

void write_snapshot_files(const RunPaths& paths, const std::string& stem, const World& world,
                          double h, bool picture, std::span<const std::uint8_t> run_state) {
  write_snapshot(paths.snapshots() / (stem + ".h5"), world, h, run_state);
  write_vtp(paths.snapshots() / (stem + ".vtp"), world, h);
  if (picture) write_pile_picture(paths.pictures() / (stem + ".png"), world);
}

void write_collection(const RunPaths& paths, const std::vector<SnapshotEntry>& entries) {
  std::vector<PvdEntry> pvd;
  for (const SnapshotEntry& e : entries) pvd.push_back({e.time, "snapshots/" + e.stem + ".vtp"});
  write_pvd(paths.collection(), pvd);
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
  std::string j = "{\n";
  j += fmt::format("  \"name\": {},\n", json_string(config.name));
  j += fmt::format("  \"protocol\": {},\n", json_string(config.protocol.preset));
  j += fmt::format("  \"seed\": {},\n", config.pile.seed);
  j += fmt::format("  \"pile_file\": {},\n", json_string(config.pile_file));
  j += fmt::format("  \"status\": {},\n", json_string(status));
  j += fmt::format("  \"steps\": {},\n", world.step);
  j += fmt::format("  \"disks\": {},\n", world.disks.size());
  j += fmt::format("  \"theta_a\": {},\n", json_number(protocol.theta_a));
  j += fmt::format("  \"theta_r\": {},\n", json_number(protocol.theta_r));
  j += fmt::format("  \"rearrangements\": {},\n", protocol.rearrangements);
  j += fmt::format("  \"solid_fraction\": {},\n", json_number(pile.solid_fraction));
  j += fmt::format("  \"coordination\": {},\n", json_number(pile.coordination));
  j += fmt::format("  \"thickness\": {},\n", json_number(pile.thickness));
  j += fmt::format("  \"unconverged_steps\": {},\n", state.unconverged_steps);
  j += fmt::format("  \"max_overlap\": {},\n",
                   json_number(state.max_overlap / world.disks.mean_diameter()));
  j += fmt::format("  \"hash\": \"{:016x}\"\n", state_hash(world));
  j += "}\n";
  write_file_atomically(paths.summary(), j);
}

void write_provenance(const RunPaths& paths, const RunConfig& config) {
  std::string j = "{\n";
  j += fmt::format("  \"program\": \"unjam\",\n  \"version\": \"{}\",\n", UNJAM_VERSION);
  j += fmt::format("  \"git_revision\": {},\n", json_string(UNJAM_GIT_REVISION));
  j += fmt::format("  \"compiler\": {},\n", json_string(__VERSION__));
  j += fmt::format("  \"flags\": {},\n", json_string(UNJAM_CXX_FLAGS));
  j += "  \"threads\": 1,\n";
  j += fmt::format("  \"seed\": {}\n", config.pile.seed);
  j += "}\n";
  write_file_atomically(paths.provenance(), j);
}

}  // namespace unjam

#include "pile_start.hpp"

#include <fmt/format.h>

#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

std::string resolve_mode(const RunConfig& config, const Snapshot& snap,
                         const std::filesystem::path& pile) {
  if (config.pile_start != "auto") return config.pile_start;
  if (snap.run_state.empty() && snap.world.tilt_deg == 0.0) return "new";
  throw ConfigError("", 0, "pile.start",
                    fmt::format("{} is a snapshot (step {}, theta_g = {} deg): set "
                                "pile.start = \"continue\" to go on from it, or \"new\" to start "
                                "the protocol there at step 0 and theta_g = 0",
                                pile.string(), snap.world.step, snap.world.tilt_deg));
}

RunState restored_state(const RunConfig& config, const std::vector<std::uint8_t>& bytes,
                        std::size_t segment_count) {
  RunState state = decode_run_state(std::vector<std::uint8_t>(bytes.begin() + 1, bytes.end()));
  // A run that deposited its pile had its settle segments first; this run, from a file, has not.
  if (!config.pile_file.empty()) state.protocol.segment -= bytes[0];
  if (state.protocol.segment < 0)
    throw ConfigError("", 0, "pile.start",
                      "the snapshot was taken while its pile settled: continue from pile.h5");
  if (static_cast<std::size_t>(state.protocol.segment) >= segment_count && !state.protocol.done)
    throw ConfigError("", 0, "pile.start",
                      fmt::format("the snapshot is in protocol segment {}, this protocol has {}",
                                  state.protocol.segment, segment_count));
  state.series_bytes = state.timing_bytes = 0;  // a new run directory
  state.snapshots.clear();
  return state;
}

}  // namespace

std::vector<std::uint8_t> snapshot_run_state(const RunState& state, int deposition_segments) {
  // Only what is a function of the simulation: the output lengths (timing.csv holds wall-clock
  // times) and the snapshot list differ between an interrupted and an uninterrupted run.
  RunState kept = state;
  kept.series_bytes = kept.timing_bytes = 0;
  kept.snapshots.clear();
  std::vector<std::uint8_t> bytes{static_cast<std::uint8_t>(deposition_segments)};
  const std::vector<std::uint8_t> encoded = encode_run_state(kept);
  bytes.insert(bytes.end(), encoded.begin(), encoded.end());
  return bytes;
}

PileStart load_pile_start(const RunConfig& config, const std::filesystem::path& pile,
                          std::size_t segment_count) {
  Snapshot snap = read_snapshot(pile);
  const std::string mode = resolve_mode(config, snap, pile);
  PileStart start{std::move(snap.world), std::nullopt};
  if (mode == "new") {
    // Every protocol starts its clock at the pile: equal sample indices align across piles.
    start.world.step = 0;
    start.world.time = 0.0;
    start.world.tilt_deg = 0.0;
  } else if (!snap.run_state.empty()) {
    start.state = restored_state(config, snap.run_state, segment_count);
  }
  start.world.gravity = config.gravity;
  return start;
}

void check_pile_start(const RunConfig& config) {
  const std::filesystem::path pile = config.pile_file;
  if (pile.empty() || !pile.is_absolute() || !std::filesystem::exists(pile)) return;
  if (config.pile_start != "auto") return;
  resolve_mode(config, read_snapshot(pile), pile);
}

}  // namespace unjam

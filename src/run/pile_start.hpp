// How a run starts from a saved pile (`pile.file`), by `pile.start`:
//   new       the protocol starts at the pile: step 0, time 0, θ_g = 0 (velocities and contacts
//             as saved), the way every protocol of an ensemble starts from its deposited pile;
//   continue  the saved state goes on as it is: θ_g, step, time, velocities and the contacts
//             with their impulses (the warm start); a snapshot written by a run also holds the
//             run's position in its protocol (segment, detectors, the V0 and C references), so
//             the same configuration continues the run bit for bit; a file without it starts
//             the protocol from the saved state;
//   auto      new for a pile (θ_g = 0 and no protocol position), else a ConfigError: starting a
//             new protocol from a snapshot is an explicit choice, never a silent one.
// Rejected: guessing from step > 0 (a deposited pile.h5 has the steps of its deposition).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "run_config.hpp"
#include "run_state.hpp"
#include "world.hpp"

namespace unjam {

struct PileStart {
  World world;
  std::optional<RunState> state;  // the protocol position to restore, if continuing one
};

// The bytes a run stores in its snapshots (/run/state): the number of settle segments its own
// deposition put before the protocol (0 for a pile file; 1, or 2 with a fall friction), then
// encode_run_state.
std::vector<std::uint8_t> snapshot_run_state(const RunState& state, int deposition_segments);

// Reads `pile` and applies config.pile_start; `segment_count` is the number of segments of the
// starting run (to check a restored position). Throws ConfigError (key pile.start) or IoError.
PileStart load_pile_start(const RunConfig& config, const std::filesystem::path& pile,
                          std::size_t segment_count);

// Throws the ConfigError of load_pile_start early (create_run), for an existing absolute file.
void check_pile_start(const RunConfig& config);

}  // namespace unjam

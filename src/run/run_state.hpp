// What a run carries besides the World from one step to the next: the protocol's position and
// detectors, the byte lengths of the append-only outputs, the protocol's reference volume and
// the snapshots written so far. Saved in every checkpoint next to the World.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "protocol_runner.hpp"
#include "sample.hpp"

namespace unjam {

struct SnapshotEntry {
  std::int64_t step = 0;
  double time = 0, tilt_deg = 0;
  std::string stem;  // file name without extension, in snapshots/
};

struct RunState {
  ProtocolState protocol;
  std::uint64_t series_bytes = 0;  // series.csv length at the checkpoint
  std::uint64_t timing_bytes = 0;  // timing.csv length at the checkpoint
  bool reference_taken = false;    // taken at the protocol's start, after any settling
  SampleReference reference;       // V0 of ε_V and the window of C
  std::vector<SnapshotEntry> snapshots;
  std::int64_t unconverged_steps = 0;
  double max_overlap = 0;  // largest overlap seen [m]
};

std::vector<std::uint8_t> encode_run_state(const RunState& state);
RunState decode_run_state(const std::vector<std::uint8_t>& bytes);

}  // namespace unjam

// The events of a run, written to its log (log.txt) as they happen: a segment begins, the
// deposition has settled (with C, Z and the thickness), an avalanche starts (with the rule that
// fired and E_k), the pile comes to rest (with θ_r), a rearrangement (an event too small to be
// the avalanche). The watcher compares the protocol's state before and after each step; it keeps
// no state of its own that a resumed run would need.
#pragma once

#include <spdlog/logger.h>

#include <memory>

#include "protocol_runner.hpp"
#include "run_config.hpp"
#include "world.hpp"

namespace unjam {

// The few fields of ProtocolState the events are read from.
struct ProtocolMarks {
  int segment = 0;
  bool begun = false, avalanching = false, at_rest = false, done = false;
  int rearrangements = 0;
};
ProtocolMarks protocol_marks(const ProtocolState& s);

class RunEvents {
 public:
  RunEvents(const RunConfig& config, std::shared_ptr<spdlog::logger> log)
      : config_(config), log_(std::move(log)) {}
  // After ProtocolRunner::prepare_step, before the step: a segment ended, another began.
  // `before`: the marks taken before prepare_step.
  void before_step(const ProtocolMarks& before, const ProtocolRunner& runner, const World& world);
  // After ProtocolRunner::after_step: onset, rest, rearrangement. `before`: the marks taken
  // after prepare_step.
  void after_step(const ProtocolMarks& before, const ProtocolRunner& runner, const World& world);

 private:
  void segment_began(const ProtocolRunner& runner, const World& world);
  void segment_ended(const ProtocolMarks& before, const ProtocolRunner& runner, const World& world);
  void onset(const ProtocolRunner& runner, const World& world);

  const RunConfig& config_;
  std::shared_ptr<spdlog::logger> log_;
};

}  // namespace unjam

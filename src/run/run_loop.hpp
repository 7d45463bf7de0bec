// The loop of one run: protocol → step → detectors → sample → snapshot → checkpoint → progress,
// until the protocol ends or an interrupt arrives.
#pragma once

#include <spdlog/logger.h>

#include <memory>
#include <optional>

#include "moreau_jean.hpp"
#include "protocol_runner.hpp"
#include "run.hpp"
#include "run_paths.hpp"
#include "run_state.hpp"
#include "sample.hpp"
#include "series_writer.hpp"

namespace unjam {

class RunLoop {
 public:
  RunLoop(RunConfig config, RunPaths paths, RunOptions options,
          std::shared_ptr<spdlog::logger> log);
  // Starts from the pile (a placement to settle, or a pile file), or from the newest valid
  // checkpoint if there is one.
  void start();
  RunOutcome run();

 private:
  void start_fresh();
  void resume_from_checkpoint();
  void take_reference_if_due();
  std::vector<double> index_columns() const;
  std::vector<double> solver_columns(const StepStats* stats) const;
  // The deposition of this run is left out of series.csv (output.include_deposition = false)
  // and the run is depositing now.
  bool leaves_out_row() const;
  void write_sample(const StepStats* stats);
  void write_timing(const StepStats* stats);
  void snapshot_if_due();
  void write_snapshot(const std::string& stem);
  void write_checkpoint();
  void finish(RunOutcome& outcome);
  void log_unconverged(const StepStats& st, bool captured);

  RunConfig config_;
  RunPaths paths_;
  RunOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  World world_;
  StepSettings step_;  // derived from config_ once the pile is known (start)
  ContactLaw law_;     // the contact law of step_ as configured; a segment may change its μ
  MoreauJean stepper_;
  ProtocolRunner protocol_;
  RunState state_;
  std::optional<SeriesWriter> series_, timing_;
  double wall_start_ = 0;            // steady clock [s] at start, for timing.csv
  double cpu_start_ = 0;             // the thread's CPU time [s] at start, for timing.csv
  std::int64_t last_row_step_ = -1;  // the step of the last row of series.csv written here
  int deposition_segments_;          // the settle segments of the run's own deposition: 0, 1, 2
};

// The protocol of a run: the settle segments of its deposition first (deposition_segments) when
// it deposits its own pile, then the segments of its protocol preset.
std::vector<Segment> run_segments(const RunConfig& config);

// An estimate of a run's length in steps, for ETAs: rotations by angle and rate, holds as set,
// a settling 20 000 steps (it has no set length), an avalanche segment as a rotation to 25°.
std::int64_t expected_steps(const std::vector<Segment>& segments);

}  // namespace unjam

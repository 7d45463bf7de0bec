// Ensembles (SPEC §6): the runs of a plan (ensemble_plan.hpp), each an independent run in one
// ensemble directory. A run's result depends only on its own configuration: never on how many
// run at once, on which MPI rank, or in what order.
//
// Layout: DIR/ensemble.toml (the resolved specification), DIR/ensemble.json (the index of runs),
// DIR/piles/pileKKK/ (deposition runs), DIR/runs/PROTOCOL/pileKKK/ (protocol runs).
#pragma once

#include <filesystem>

#include "ensemble_config.hpp"

namespace unjam {

struct EnsembleOptions {
  int jobs = 1;   // runs at once in this process (child processes when > 1)
  int rank = 0;   // this MPI rank ...
  int ranks = 1;  // ... of this many: rank r runs the chains of piles k ≡ r (mod ranks)
  bool force = false;
  bool quiet = true;              // the runs print nothing on stderr
  std::filesystem::path program;  // the unjam executable, for child processes
  bool progress = true;  // the ensemble's progress on stderr (DIR/log.txt has it regardless)
};

struct EnsembleOutcome {
  int completed = 0, skipped = 0, failed = 0;
  bool interrupted = false;
};

// Writes ensemble.toml and ensemble.json (rank 0), refusing an existing ensemble directory made
// from another specification unless options.force.
void prepare_ensemble(const EnsembleSpec& spec, const std::filesystem::path& dir,
                      const EnsembleOptions& options);
// Runs this rank's share; completed runs are skipped and interrupted ones resumed.
EnsembleOutcome run_ensemble(const EnsembleSpec& spec, const std::filesystem::path& dir,
                             const EnsembleOptions& options);

}  // namespace unjam

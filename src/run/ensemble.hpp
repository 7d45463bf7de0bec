// Ensembles (SPEC §6): K piles × a set of protocols, each an independent run in one ensemble
// directory. Pile k is deposited from seed mix_seed(master_seed, k) >> 1 (SplitMix64, rng.hpp),
// then every protocol starts from that pile's pile.h5. A run's result depends only on its own
// configuration: never on how many run at once, on which MPI rank, or in what order.
//
// Layout: DIR/ensemble.toml (the resolved specification), DIR/ensemble.json (the index of runs),
// DIR/piles/pileKKK/ (deposition runs), DIR/runs/PROTOCOL/pileKKK/ (protocol runs).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "run.hpp"
#include "run_config.hpp"

namespace unjam {

struct EnsembleSpec {
  std::string base = "quick";  // run preset or run configuration file
  int piles = 8;               // K
  std::uint64_t master_seed = 0;
  std::vector<std::string> protocols;  // names from standard_protocol_names()
};

// The paper's protocols: tilt; cycle10 and cycle18 (two cycles, θ_rev = 10°, 18°); large_cycle
// (0 → 18° → −18° → avalanche, Fig. 3b); relax03, relax11, relax16, relax18, relax20 (Fig. 4).
std::vector<std::string> standard_protocol_names();
// The settings of protocol `name`, keeping rate, hold length and limits of `base`.
ProtocolSettings standard_protocol(const std::string& name, const ProtocolSettings& base);

// Reads an ensemble file: keys base, piles, master_seed, protocols; errors as ConfigError.
EnsembleSpec load_ensemble_spec(const std::filesystem::path& file);
std::string ensemble_spec_toml(const EnsembleSpec& spec);
// The run configuration named by spec.base: a preset name or a file.
RunConfig ensemble_base_config(const EnsembleSpec& spec);

struct EnsembleRun {
  std::string name;  // e.g. cycle18_pile003
  int pile = 0;
  std::string protocol;       // "deposit" for the pile's own deposition
  std::filesystem::path dir;  // relative to the ensemble directory
  RunConfig config;
};

// Pile k's chain: its deposition, then each protocol, in the order of spec.protocols.
std::vector<std::vector<EnsembleRun>> plan_ensemble(const EnsembleSpec& spec);

struct EnsembleOptions {
  int jobs = 1;   // runs at once in this process (child processes when > 1)
  int rank = 0;   // this MPI rank ...
  int ranks = 1;  // ... of this many: rank r runs the chains of piles k ≡ r (mod ranks)
  bool force = false;
  bool quiet = true;
  std::filesystem::path program;  // the unjam executable, for child processes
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

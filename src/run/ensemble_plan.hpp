// The plan of an ensemble (SPEC §6): which runs, in which directories, with which
// configurations. Pure functions of the specification and its base configuration: no file is
// read or written, so the plan is the same on every rank and is unit-tested as it is.
//
// Pile k is deposited from seed mix_seed(master_seed, k) >> 1 (SplitMix64, rng.hpp), then every
// protocol starts from that pile's pile.h5. Layout: DIR/piles/pileKKK/ (depositions),
// DIR/runs/PROTOCOL/pileKKK/ (protocol runs).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "ensemble_config.hpp"
#include "run_config.hpp"

namespace unjam {

struct EnsembleRun {
  std::string name;  // e.g. cycle18_pile003
  int pile = 0;
  std::string protocol;       // "deposit" for the pile's own deposition
  std::filesystem::path dir;  // relative to the ensemble directory
  RunConfig config;
};

// Pile k's chain: its deposition, then each protocol, in the order of spec.protocols; `base` is
// the run configuration spec.base names (ensemble_base_config).
std::vector<std::vector<EnsembleRun>> plan_ensemble(const EnsembleSpec& spec,
                                                    const RunConfig& base);
// The chains rank r of `ranks` runs: piles k ≡ r (mod ranks), in increasing k.
std::vector<std::size_t> chains_of_rank(std::size_t chains, int rank, int ranks);
// ensemble.json: the index of every run (name, pile, protocol, directory).
std::string ensemble_index_json(const std::vector<std::vector<EnsembleRun>>& chains);

}  // namespace unjam

// The benchmark's pile: a deposited pile of the paper's kind (SPEC §3), made once and cached.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "moreau_jean.hpp"
#include "world.hpp"

namespace unjam::bench {

// The paper's step settings: h = 2e-4 s, θ = 1/2, alert 0.1 r_min, μ = 0.5, QM/16 at 1.666e-4.
StepSettings paper_step_settings(double d_min);

// The pile of `disks` disks (d in [2, 3] mm, box 120 d̄) from place_disks(seed), fallen and
// settled until E_k per grain < 1e-8 m̄ g d̄ for 1000 consecutive steps. Read from `cache` if it
// exists, else deposited (minutes for 4000 disks, with progress on stdout) and written there.
World cached_pile(const std::filesystem::path& cache, int disks, std::uint64_t seed);

// This machine's name: the default results file is bench/results/<host name>.csv.
std::string host_name();

}  // namespace unjam::bench

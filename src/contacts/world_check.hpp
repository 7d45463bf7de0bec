// Is a World read from a file one the step can take? Every reader of a state (snapshots and
// piles, checkpoints, pile imports) runs check_world before use, so a damaged or hostile file
// is refused with one line instead of crashing the solver or giving silent nonsense.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "world.hpp"

namespace unjam {

// The first fault found: the dataset ("disks/r", "contacts/a", "box_length"), the index of
// the first bad entry (0 for a scalar) and the reason.
struct WorldFault {
  std::string dataset;
  std::size_t index = 0;
  std::string reason;
};

// Largest overlap (and distance across a wall) a readable state may have, in mean diameters.
// SPEC bounds the overlap of a converged step by 1e-3 d̄; a state read back may come from the
// middle of an avalanche (tests see up to 2e-4 d̄ in cycles), so the check allows ten times the
// bound: it is there to refuse piles with overlapping disks (overlaps of order d̄), not to
// re-judge the solver.
constexpr double kOverlapTolerance = 1e-2;

// Checks, in this order: at least 2 disks, equal array lengths, finite values, r > 0, m > 0,
// 1/m and 1/I = 2/(m r²) consistent with m, one density m/(πr²) for all disks, the box
// (L finite, > 2 r_max), |g| finite and >= 0, θ_g, time finite, step >= 0, every disk inside
// the box, no overlap beyond kOverlapTolerance d̄; contacts sorted by (a, b) with valid bodies
// (0 <= a < b < N, or a wall N..N+2 and a disk b), finite fields, unit normals, rn >= 0,
// 1/W > 0, μ >= 0, 0 <= slip <= slip_total.
std::optional<WorldFault> check_world(const World& world);

}  // namespace unjam

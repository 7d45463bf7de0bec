// Broad phase: a cell list over the disks. Candidate pairs come out sorted by (i, j), i < j, so
// their order depends only on the positions, never on memory or thread layout.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace unjam {

struct CandidatePair {
  std::int32_t i, j;  // i < j
  bool operator==(const CandidatePair&) const = default;
};

class BroadPhase {
 public:
  // Every pair (i, j) with |x_i − x_j| < r_i + r_j + alert, sorted by (i, j).
  const std::vector<CandidatePair>& find_pairs(std::span<const double> x, std::span<const double> y,
                                               std::span<const double> r, double alert);

 private:
  void bin(std::span<const double> x, std::span<const double> y);

  double cell_ = 0, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> cell_start_, cell_items_, cell_of_;
  std::vector<std::int32_t> scratch_;
  std::vector<CandidatePair> pairs_;
};

// The same pairs by testing all N(N−1)/2 of them: the reference the cell list is tested against.
std::vector<CandidatePair> brute_force_pairs(std::span<const double> x, std::span<const double> y,
                                             std::span<const double> r, double alert);

}  // namespace unjam

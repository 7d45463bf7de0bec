// Broad phase: a cell list over the disks, kept as a neighbour list while the disks move little.
// Candidate pairs come out sorted by (i, j), i < j, so their order depends only on the positions,
// never on memory or thread layout.
//
// Neighbour list (Verlet list): the cell list is built with a margin M = alert + skin beyond
// contact, and kept while every disk stays within (M − alert)/2 of where it was at the build
// (with a safety factor 0.9 for rounding): a pair closer than r_i + r_j + alert now was closer
// than r_i + r_j + M then. Each call filters the list with the exact predicate, so the result is
// the same as a fresh cell list, pair for pair, whatever the history.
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
  // skin = skin_factor × r_max [m]: larger means fewer rebuilds but a longer list to filter.
  explicit BroadPhase(double skin_factor = 0.2) : skin_factor_(skin_factor) {}

  // Every pair (i, j) with |x_i − x_j| < r_i + r_j + alert, sorted by (i, j).
  const std::vector<CandidatePair>& find_pairs(std::span<const double> x, std::span<const double> y,
                                               std::span<const double> r, double alert);
  // Cell-list builds so far (the other calls reused the neighbour list).
  std::int64_t rebuilds() const { return rebuilds_; }

 private:
  bool list_valid(std::span<const double> x, std::span<const double> y, std::span<const double> r,
                  double alert) const;
  void rebuild(std::span<const double> x, std::span<const double> y, std::span<const double> r,
               double alert);
  void bin(std::span<const double> x, std::span<const double> y);

  double skin_factor_;
  double cell_ = 0, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> cell_start_, cell_items_, cell_of_;
  std::vector<std::int32_t> scratch_;
  std::vector<CandidatePair> list_;  // pairs within r_i + r_j + margin_ at the build
  std::vector<double> built_x_, built_y_, built_r_;  // the disks at the build
  double margin_ = -1.0;                             // M = alert + skin of the build [m]; < 0: none
  std::int64_t rebuilds_ = 0;
  std::vector<CandidatePair> pairs_;
};

// The same pairs by testing all N(N−1)/2 of them: the reference the cell list is tested against.
std::vector<CandidatePair> brute_force_pairs(std::span<const double> x, std::span<const double> y,
                                             std::span<const double> r, double alert);

}  // namespace unjam

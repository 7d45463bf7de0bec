#include "broad_phase.hpp"

#include <algorithm>
#include <cmath>

namespace unjam {
namespace {
bool within(std::span<const double> x, std::span<const double> y, std::span<const double> r,
            double alert, std::int32_t i, std::int32_t j) {
  const double dx = x[j] - x[i], dy = y[j] - y[i], reach = r[i] + r[j] + alert;
  return dx * dx + dy * dy < reach * reach;
}
}  // namespace

// Counting sort of the disks into square cells of side 2 r_max + alert, so that any candidate
// pair lies in the same or in adjacent cells.
void BroadPhase::bin(std::span<const double> x, std::span<const double> y) {
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
  x0_ = *xmin;
  y0_ = *ymin;
  nx_ = static_cast<int>((*xmax - x0_) / cell_) + 1;
  ny_ = static_cast<int>((*ymax - y0_) / cell_) + 1;
  const std::size_t n = x.size();
  cell_of_.resize(n);
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const int cx = static_cast<int>((x[k] - x0_) / cell_);
    const int cy = static_cast<int>((y[k] - y0_) / cell_);
    cell_of_[k] = cy * nx_ + cx;
    ++cell_start_[cell_of_[k] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(n);
  scratch_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) cell_items_[scratch_[cell_of_[k]]++] = static_cast<int>(k);
}

// The list is valid for this call if the disks are the same (count and radii), and every disk
// moved by δ with 2δ ≤ 0.9 (M − alert) since the build.
bool BroadPhase::list_valid(std::span<const double> x, std::span<const double> y,
                            std::span<const double> r, double alert) const {
  if (margin_ < alert || x.size() != built_x_.size() ||
      !std::equal(r.begin(), r.end(), built_r_.begin(), built_r_.end()))
    return false;
  const double allowed = 0.45 * (margin_ - alert);
  double moved2 = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double dx = x[k] - built_x_[k], dy = y[k] - built_y_[k];
    moved2 = std::max(moved2, dx * dx + dy * dy);
  }
  return moved2 <= allowed * allowed;
}

void BroadPhase::rebuild(std::span<const double> x, std::span<const double> y,
                         std::span<const double> r, double alert) {
  const double r_max = *std::max_element(r.begin(), r.end());
  margin_ = alert + skin_factor_ * r_max;
  cell_ = 2.0 * r_max + margin_;
  bin(x, y);
  list_.clear();
  std::vector<std::int32_t>& partners = scratch_;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(x.size()); ++i) {
    partners.clear();
    const int cx = cell_of_[i] % nx_, cy = cell_of_[i] / nx_;
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, ny_ - 1); ++gy) {
      for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, nx_ - 1); ++gx) {
        const int c = gy * nx_ + gx;
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::int32_t j = cell_items_[k];
          if (j > i && within(x, y, r, margin_, i, j)) partners.push_back(j);
        }
      }
    }
    std::sort(partners.begin(), partners.end());
    for (std::int32_t j : partners) list_.push_back({i, j});
  }
  built_x_.assign(x.begin(), x.end());
  built_y_.assign(y.begin(), y.end());
  built_r_.assign(r.begin(), r.end());
  ++rebuilds_;
}

const std::vector<CandidatePair>& BroadPhase::find_pairs(std::span<const double> x,
                                                         std::span<const double> y,
                                                         std::span<const double> r, double alert) {
  pairs_.clear();
  if (x.empty()) return pairs_;
  if (!list_valid(x, y, r, alert)) rebuild(x, y, r, alert);
  for (const CandidatePair& p : list_)
    if (within(x, y, r, alert, p.i, p.j)) pairs_.push_back(p);
  return pairs_;
}

std::vector<CandidatePair> brute_force_pairs(std::span<const double> x, std::span<const double> y,
                                             std::span<const double> r, double alert) {
  std::vector<CandidatePair> pairs;
  const auto n = static_cast<std::int32_t>(x.size());
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j)
      if (within(x, y, r, alert, i, j)) pairs.push_back({i, j});
  return pairs;
}

}  // namespace unjam

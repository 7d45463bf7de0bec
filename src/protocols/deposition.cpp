#include "deposition.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "rng.hpp"

namespace unjam {
namespace {

// Uniform grid of cells of side ≥ d_max over the column, holding the disks placed so far, so
// that an overlap test looks at the 3×3 neighbouring cells only.
class PlacementGrid {
 public:
  PlacementGrid(double width, double height, double cell)
      : cell_(cell),
        nx_(static_cast<int>(width / cell) + 1),
        ny_(static_cast<int>(height / cell) + 1),
        cells_(static_cast<std::size_t>(nx_) * ny_) {}

  bool overlaps(const Disks& d, Vec2 p, double r) const {
    const int cx = cell_x(p.x), cy = cell_y(p.y);
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, ny_ - 1); ++gy)
      for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, nx_ - 1); ++gx)
        for (std::size_t j : cells_[gy * nx_ + gx])
          if (norm(p - d.centre(j)) < r + d.r[j]) return true;
    return false;
  }
  void insert(std::size_t i, Vec2 p) { cells_[cell_y(p.y) * nx_ + cell_x(p.x)].push_back(i); }

 private:
  int cell_x(double x) const { return std::clamp(static_cast<int>(x / cell_), 0, nx_ - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>(y / cell_), 0, ny_ - 1); }
  double cell_;
  int nx_, ny_;
  std::vector<std::vector<std::size_t>> cells_;
};

// Column height so that the disks fill `fraction` of it: H = Σπr² / (fraction L).
double column_height(const std::vector<double>& radii, double width, double fraction) {
  double area = 0.0;
  for (double r : radii) area += kPi * r * r;
  return area / (fraction * width);
}

}  // namespace

World place_disks(const DepositionSettings& s) {
  if (s.disks <= 0 || s.d_min <= 0 || s.d_max < s.d_min || s.column_fraction <= 0)
    throw std::invalid_argument("place_disks: invalid deposition settings");
  Rng rng(s.seed);
  std::vector<double> radii(s.disks);
  for (double& r : radii) r = 0.5 * rng.uniform(s.d_min, s.d_max);
  World world;
  world.box.length = s.box_length * 0.5 * (s.d_min + s.d_max);
  const double width = world.box.length;
  // Random sequential addition: each disk tries uniform positions until it overlaps nothing.
  // The column is made taller if a disk fails too often, which keeps the placement finite
  // for any fraction while staying a function of the seed alone.
  double height = column_height(radii, width, s.column_fraction);
  PlacementGrid grid(width, 4.0 * height, s.d_max);
  for (double r : radii) {
    for (int attempt = 0;; ++attempt) {
      if (attempt > 0 && attempt % 2000 == 0) height *= 1.1;
      const Vec2 p{rng.uniform(r, width - r), rng.uniform(r, height - r)};
      if (grid.overlaps(world.disks, p, r)) continue;
      grid.insert(world.disks.size(), p);
      world.disks.add(p, r, s.density);
      break;
    }
  }
  // Number the disks from the bottom up: the sweep then meets the contacts roughly in the order
  // the weight is carried, and neighbours sit near each other in memory.
  std::vector<std::size_t> order(world.disks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return world.disks.y[a] < world.disks.y[b];
  });
  world.disks.permute(order);
  return world;
}

std::vector<Segment> deposition_segments(const DepositionSettings& s, const ContactLaw& law) {
  const Segment settle{SegmentKind::settle, 0.0, 0.0, s.max_steps};
  const bool own_friction =
      s.fall_friction >= 0 && (s.fall_friction != law.mu_grain || s.fall_friction != law.mu_wall);
  if (!own_friction) return {settle};
  Segment fall = settle;
  fall.friction = s.fall_friction;
  return {fall, settle};
}

ContactLaw segment_law(const Segment& segment, const ContactLaw& law) {
  ContactLaw during = law;
  if (segment.friction >= 0) during.mu_grain = during.mu_wall = segment.friction;
  return during;
}

}  // namespace unjam

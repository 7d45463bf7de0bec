#include "correlation_length.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "contact_geometry.hpp"

namespace unjam {
namespace {

// The active grain–grain contacts: their points and whether they are critical.
struct ContactPoints {
  std::vector<Vec2> point;
  std::vector<std::uint8_t> critical;
  std::vector<std::size_t> contact;  // index in world.contacts
};

ContactPoints active_contact_points(const World& w) {
  ContactPoints out;
  out.point.reserve(w.contacts.size());
  out.critical.reserve(w.contacts.size());
  out.contact.reserve(w.contacts.size());
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts[k];
    if (!is_active(c) || is_wall_contact(w, c)) continue;
    out.point.push_back(contact_point(w, c));
    out.critical.push_back(is_critical(c));
    out.contact.push_back(k);
  }
  return out;
}

// ν(r) went from ν_prev > ν_crit at r_prev to ν ≤ ν_crit at r: the linear crossing.
double crossing(double r_prev, double nu_prev, double r, double nu, double nu_crit) {
  return r_prev + (r - r_prev) * (nu_prev - nu_crit) / (nu_prev - nu);
}

// The points sorted by the cells of a square grid of side `cell` aligned on multiples of it
// (counting sort, index order within a cell), stored as arrays: the cells of a row are then
// one contiguous range of points, and start[] doubles as a prefix count along each row.
struct CellSortedPoints {
  double cell = 0, x0 = 0, y0 = 0;
  int nx = 0, ny = 0;
  std::vector<int> start;  // first point of each cell (row-major), nx·ny + 1 entries
  std::vector<double> x, y;
  std::vector<std::uint8_t> critical;

  CellSortedPoints(const ContactPoints& pts, double cell_size) : cell(cell_size) {
    const std::vector<Vec2>& p = pts.point;
    double x1 = p[0].x, y1 = p[0].y;
    x0 = x1;
    y0 = y1;
    for (Vec2 q : p) {
      x0 = std::min(x0, q.x);
      y0 = std::min(y0, q.y);
      x1 = std::max(x1, q.x);
      y1 = std::max(y1, q.y);
    }
    x0 = std::floor(x0 / cell) * cell;
    y0 = std::floor(y0 / cell) * cell;
    nx = static_cast<int>((x1 - x0) / cell) + 1;
    ny = static_cast<int>((y1 - y0) / cell) + 1;
    start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
    for (Vec2 q : p) ++start[index(q) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<int> fill(start.begin(), start.end() - 1);
    x.resize(p.size());
    y.resize(p.size());
    critical.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int k = fill[index(p[i])]++;
      x[k] = p[i].x;
      y[k] = p[i].y;
      critical[k] = pts.critical[i];
    }
  }
  int column(double px) const {
    return std::clamp(static_cast<int>(std::floor((px - x0) / cell)), 0, nx - 1);
  }
  int row(double py) const {
    return std::clamp(static_cast<int>(std::floor((py - y0) / cell)), 0, ny - 1);
  }
  std::size_t index(Vec2 q) const { return static_cast<std::size_t>(row(q.y)) * nx + column(q.x); }
  // The points of the cells i_lo..i_hi of row j: [first, last).
  std::pair<int, int> span(int j, int i_lo, int i_hi) const {
    const std::size_t k = static_cast<std::size_t>(j) * nx;
    return {start[k + i_lo], start[k + i_hi + 1]};
  }

  // Calls f(first, last) for the point ranges of the cells at Chebyshev distance K from
  // (ci, cj): the two rows whole, then the two columns without their corners.
  template <class F>
  void visit_ring(int ci, int cj, int K, F&& f) const {
    const int i_lo = std::max(0, ci - K), i_hi = std::min(nx - 1, ci + K);
    for (int j : {cj - K, cj + K}) {
      if (j >= 0 && j < ny && i_lo <= i_hi) f(span(j, i_lo, i_hi));
      if (K == 0) return;
    }
    const int j_lo = std::max(0, cj - K + 1), j_hi = std::min(ny - 1, cj + K - 1);
    for (int i : {ci - K, ci + K}) {
      if (i < 0 || i >= nx) continue;
      for (int j = j_lo; j <= j_hi; ++j) f(span(j, i, i));
    }
  }

  // An upper bound on the points within r of p: the points of every cell that meets the disk.
  int count_meeting_disk(Vec2 p, double r) const {
    int n = 0;
    for (int j = row(p.y - r); j <= row(p.y + r); ++j) {
      const double lo = y0 + j * cell, hi = lo + cell;
      const double dy = p.y < lo ? lo - p.y : (p.y > hi ? p.y - hi : 0.0);
      if (dy > r) continue;
      const double half = std::sqrt(r * r - dy * dy);
      const auto [first, last] = span(j, column(p.x - half), column(p.x + half));
      n += last - first;
    }
    return n;
  }
};

// Per-search scratch of the disks definition: floor(√m) for m < kmax², and the distance
// histogram. A bin packs both counts as active + critical·2¹⁶ (at most 2¹⁶ − 1 contacts each),
// one add per point; two copies, for even and odd points, keep successive adds to the same bin
// from waiting on each other.
struct DiskSearch {
  static constexpr int kShift = 16;
  double step = 0, inv_step2 = 0, nu_crit = 0;
  int kmax = 0;
  std::vector<int> isqrt;
  std::vector<std::uint32_t> hist;  // 2 × kmax

  DiskSearch(double step_, int kmax_, double nu_crit_)
      : step(step_), inv_step2(1.0 / (step_ * step_)), nu_crit(nu_crit_), kmax(kmax_) {
    isqrt.resize(static_cast<std::size_t>(kmax) * kmax);
    for (int k = 0; k < kmax; ++k)
      std::fill(isqrt.begin() + k * k, isqrt.begin() + (k + 1) * (k + 1), k);
  }
};

// r_c(c) of the disks definition for the critical point at (px, py) [m], or −1 if ν_c stays
// above ν_crit up to r = kmax·step. Points are binned by distance in steps of `step`: the bin
// is ⌊d/step⌋ = isqrt[⌊d²/step²⌋]. After the ring K of cells is visited, every point closer
// than K·cell is counted, so ν_c(r_k) is final for r_k ≤ K·cell; the search stops at the
// first crossing, or as soon as the critical contacts already counted exceed ν_crit times an
// upper bound on all the active ones within kmax·step (then ν_c cannot come down to ν_crit;
// checked from r = kmax·step/4 on).
double disk_radius(const CellSortedPoints& g, Vec2 p, DiskSearch& s) {
  s.hist.assign(2 * static_cast<std::size_t>(s.kmax), 0);
  std::uint32_t* even = s.hist.data();
  std::uint32_t* odd = even + s.kmax;
  const int ci = g.column(p.x), cj = g.row(p.y);
  const int per_cell = static_cast<int>(std::floor(g.cell / s.step + 1e-9));
  // The bound costs a row scan; searches that cross before kmax/4 never need it.
  double bound = -1.0;
  const int m_end = s.kmax * s.kmax;
  auto add = [&](std::uint32_t* h, int n) {
    const double dx = g.x[n] - p.x, dy = g.y[n] - p.y;
    const int m = static_cast<int>((dx * dx + dy * dy) * s.inv_step2);
    if (m < m_end) h[s.isqrt[m]] += 1u + (static_cast<std::uint32_t>(g.critical[n]) << s.kShift);
  };
  int done = 0, sum_active = 0, sum_critical = 0;
  double nu_prev = 1.0;
  for (int K = 0; done < s.kmax; ++K) {
    g.visit_ring(ci, cj, K, [&](std::pair<int, int> range) {
      int n = range.first;
      for (; n + 1 < range.second; n += 2) {
        add(even, n);
        add(odd, n + 1);
      }
      if (n < range.second) add(even, n);
    });
    const int complete = std::min(s.kmax, K * per_cell);
    for (int k = done + 1; k <= complete; ++k) {
      const std::uint32_t bin = even[k - 1] + odd[k - 1];
      sum_active += static_cast<int>(bin & ((1u << s.kShift) - 1));
      sum_critical += static_cast<int>(bin >> s.kShift);
      const double nu = static_cast<double>(sum_critical) / sum_active;
      if (nu <= s.nu_crit) return crossing((k - 1) * s.step, nu_prev, k * s.step, nu, s.nu_crit);
      if (4 * k >= s.kmax && bound < 0)
        bound = s.nu_crit * g.count_meeting_disk(p, s.kmax * s.step);
      if (bound >= 0 && sum_critical > bound) return -1.0;
      nu_prev = nu;
    }
    done = std::max(done, complete);
  }
  return -1.0;
}

double disk_correlation_length(const ContactPoints& pts, double step, double thickness,
                               double nu_crit) {
  const int kmax = static_cast<int>(thickness / step);
  if (pts.point.size() >= (1u << DiskSearch::kShift)) throw std::length_error("too many contacts");
  const CellSortedPoints grid(pts, 2.0 * step);
  DiskSearch search(step, kmax, nu_crit);
  double sum = 0;
  int n = 0;
  for (std::size_t c = 0; c < pts.point.size(); ++c) {
    if (!pts.critical[c]) continue;
    const double r = kmax > 0 ? disk_radius(grid, pts.point[c], search) : -1.0;
    sum += r < 0 ? thickness : r;
    ++n;
  }
  return n == 0 ? 0.0 : sum / n;
}

// Cells of equal-area radius r_k = k·step, i.e. side √π·r_k, tiling from the box corner.
double cell_correlation_length(const ContactPoints& pts, double step, double thickness,
                               double nu_crit) {
  std::vector<int> pending;  // critical points not yet crossed
  for (std::size_t c = 0; c < pts.point.size(); ++c)
    if (pts.critical[c]) pending.push_back(static_cast<int>(c));
  if (pending.empty()) return 0.0;
  const double n_critical = static_cast<double>(pending.size());
  std::vector<double> nu_prev(pts.point.size(), 1.0);
  std::vector<int> active, critical;
  double sum = 0;
  const int kmax = static_cast<int>(thickness / step);
  std::vector<std::size_t> cell_of(pts.point.size());
  for (int k = 1; k <= kmax && !pending.empty(); ++k) {
    // Tiling from the origin of the box frame; the points are inside the box (x, y ≥ 0).
    const double inv_side = 1.0 / (std::sqrt(kPi) * k * step);
    std::size_t columns = 1;
    for (Vec2 q : pts.point)
      columns = std::max(columns, 1 + static_cast<std::size_t>(q.x * inv_side));
    active.assign(1, 0);
    for (std::size_t q = 0; q < pts.point.size(); ++q) {
      const auto col = static_cast<std::size_t>(std::max(0.0, pts.point[q].x * inv_side));
      const auto row = static_cast<std::size_t>(std::max(0.0, pts.point[q].y * inv_side));
      cell_of[q] = row * columns + col;
      if (cell_of[q] >= active.size()) active.resize(cell_of[q] + 1, 0);
    }
    critical.assign(active.size(), 0);
    std::fill(active.begin(), active.end(), 0);
    for (std::size_t q = 0; q < pts.point.size(); ++q) {
      ++active[cell_of[q]];
      critical[cell_of[q]] += pts.critical[q];
    }
    std::size_t kept = 0;
    for (int c : pending) {
      const std::size_t cell = cell_of[c];
      const double nu = static_cast<double>(critical[cell]) / active[cell];
      if (nu <= nu_crit) {
        sum += crossing((k - 1) * step, nu_prev[c], k * step, nu, nu_crit);
      } else {
        nu_prev[c] = nu;
        pending[kept++] = c;
      }
    }
    pending.resize(kept);
  }
  sum += static_cast<double>(pending.size()) * thickness;
  return sum / n_critical;
}

// Union–find over the grains, joined by the critical contacts.
std::int32_t find_root(std::vector<std::int32_t>& parent, std::int32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

double cluster_correlation_length(const World& w, const ContactPoints& pts) {
  std::vector<std::int32_t> parent(w.disks.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t c = 0; c < pts.point.size(); ++c) {
    if (!pts.critical[c]) continue;
    const Contact& k = w.contacts[pts.contact[c]];
    parent[find_root(parent, k.a)] = find_root(parent, k.b);
  }
  // Per cluster (keyed by root): size, centroid, then Σ |x − centroid|².
  std::vector<double> count(w.disks.size(), 0.0), spread(w.disks.size(), 0.0);
  std::vector<Vec2> centre(w.disks.size());
  std::vector<std::int32_t> root(pts.point.size(), -1);
  for (std::size_t c = 0; c < pts.point.size(); ++c) {
    if (!pts.critical[c]) continue;
    root[c] = find_root(parent, w.contacts[pts.contact[c]].a);
    count[root[c]] += 1;
    centre[root[c]] = centre[root[c]] + pts.point[c];
  }
  double n = 0;
  for (std::size_t c = 0; c < pts.point.size(); ++c) {
    if (root[c] < 0) continue;
    const Vec2 d = pts.point[c] - (1.0 / count[root[c]]) * centre[root[c]];
    spread[root[c]] += dot(d, d);
    n += 1;
  }
  // Σ_c R_g(cluster of c) / n = Σ_clusters size · R_g / n.
  double sum = 0;
  for (std::size_t r = 0; r < count.size(); ++r)
    if (count[r] > 0) sum += count[r] * std::sqrt(spread[r] / count[r]);
  return n == 0 ? 0.0 : sum / n;
}

}  // namespace

double correlation_length(const World& w, const FreeSurface& surface, const MeasureSettings& s) {
  const ContactPoints pts = active_contact_points(w);
  const double dbar = w.disks.mean_diameter();
  if (pts.point.empty() || dbar <= 0) return 0.0;
  const double step = 0.5 * dbar;                // radius steps of d̄/2 [m]
  const double thickness = surface.mean_height;  // H = V/L [m]
  double r = 0;
  switch (s.correlation) {
    case CorrelationMethod::disks:
      r = disk_correlation_length(pts, step, thickness, s.nu_crit);
      break;
    case CorrelationMethod::cells:
      r = cell_correlation_length(pts, step, thickness, s.nu_crit);
      break;
    case CorrelationMethod::clusters:
      r = cluster_correlation_length(w, pts);
      break;
  }
  return r / dbar;
}

}  // namespace unjam

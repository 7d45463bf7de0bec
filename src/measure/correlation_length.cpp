#include "correlation_length.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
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

// A cell list of points (counting sort, points in index order within a cell).
struct PointGrid {
  double cell = 0, x0 = 0, y0 = 0;
  int nx = 0, ny = 0;
  std::vector<int> start, items;

  // Cells are aligned on multiples of cell_size from the origin of the box frame.
  PointGrid(const std::vector<Vec2>& p, double cell_size) : cell(cell_size) {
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
    items.resize(p.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < p.size(); ++i) items[fill[index(p[i])]++] = static_cast<int>(i);
  }
  int column(Vec2 q) const { return std::min(nx - 1, static_cast<int>((q.x - x0) / cell)); }
  int row(Vec2 q) const { return std::min(ny - 1, static_cast<int>((q.y - y0) / cell)); }
  std::size_t index(Vec2 q) const { return static_cast<std::size_t>(row(q)) * nx + column(q); }

  // Calls f(point index) for every point of the cells at Chebyshev distance K from (ci, cj).
  template <class F>
  void visit_ring(int ci, int cj, int K, F&& f) const {
    auto visit_cell = [&](int i, int j) {
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      for (int n = start[k]; n < start[k + 1]; ++n) f(items[n]);
    };
    const int i_lo = std::max(0, ci - K), i_hi = std::min(nx - 1, ci + K);
    for (int j : {cj - K, cj + K}) {
      if (j < 0 || j >= ny) continue;
      for (int i = i_lo; i <= i_hi; ++i) visit_cell(i, j);
      if (K == 0) return;
    }
    const int j_lo = std::max(0, cj - K + 1), j_hi = std::min(ny - 1, cj + K - 1);
    for (int i : {ci - K, ci + K}) {
      if (i < 0 || i >= nx) continue;
      for (int j = j_lo; j <= j_hi; ++j) visit_cell(i, j);
    }
  }
};

// r_c(c) of the disks definition for the critical point c [m]. Points are binned by distance
// in steps of `step`; after the ring K of cells is visited every point closer than K·cell is
// counted, so ν_c(r_k) is final for r_k ≤ K·cell and the search stops at the first crossing.
double disk_radius(const PointGrid& grid, const ContactPoints& pts, int c, double step, int kmax,
                   double nu_crit, std::vector<int>& active, std::vector<int>& critical) {
  active.assign(kmax, 0);
  critical.assign(kmax, 0);
  const Vec2 p = pts.point[c];
  const int ci = grid.column(p), cj = grid.row(p);
  const int per_cell = static_cast<int>(std::floor(grid.cell / step + 1e-9));
  int done = 0, sum_active = 0, sum_critical = 0;
  double nu_prev = 1.0;
  for (int K = 0; done < kmax; ++K) {
    grid.visit_ring(ci, cj, K, [&](int q) {
      const double d = norm(pts.point[q] - p);
      const int b = static_cast<int>(d / step);
      if (b >= kmax) return;
      ++active[b];
      critical[b] += pts.critical[q];
    });
    const int complete = std::min(kmax, K * per_cell);
    for (int k = done + 1; k <= complete; ++k) {
      sum_active += active[k - 1];
      sum_critical += critical[k - 1];
      const double nu = static_cast<double>(sum_critical) / sum_active;
      if (nu <= nu_crit) return crossing((k - 1) * step, nu_prev, k * step, nu, nu_crit);
      nu_prev = nu;
    }
    done = std::max(done, complete);
  }
  return -1.0;  // never crossed
}

double disk_correlation_length(const ContactPoints& pts, double step, double thickness,
                               double nu_crit) {
  const int kmax = static_cast<int>(thickness / step);
  const PointGrid grid(pts.point, 2.0 * step);
  std::vector<int> active, critical;
  double sum = 0;
  int n = 0;
  for (std::size_t c = 0; c < pts.point.size(); ++c) {
    if (!pts.critical[c]) continue;
    const double r =
        disk_radius(grid, pts, static_cast<int>(c), step, kmax, nu_crit, active, critical);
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
  for (int k = 1; k <= kmax && !pending.empty(); ++k) {
    const double side = std::sqrt(kPi) * k * step;
    const PointGrid grid(pts.point, side);
    active.assign(grid.start.size(), 0);
    critical.assign(grid.start.size(), 0);
    for (std::size_t q = 0; q < pts.point.size(); ++q) {
      const std::size_t cell = grid.index(pts.point[q]);
      ++active[cell];
      critical[cell] += pts.critical[q];
    }
    std::size_t kept = 0;
    for (int c : pending) {
      const std::size_t cell = grid.index(pts.point[c]);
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

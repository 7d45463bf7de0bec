#include "surface.hpp"

#include <algorithm>
#include <cmath>

namespace unjam {
namespace {

// Least-squares line through the non-empty bins at least `margin` from the walls [m].
void fit_surface_line(FreeSurface& f, double length, double margin) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < f.height.size(); ++k) {
    const double xc = (static_cast<double>(k) + 0.5) * f.bin_width;
    if (f.top_disk[k] < 0 || xc < margin || xc > length - margin) continue;
    sx += xc;
    sy += f.height[k];
    sxx += xc * xc;
    sxy += xc * f.height[k];
    ++n;
  }
  const double den = n * sxx - sx * sx;
  f.slope = (n >= 2 && den > 0) ? (n * sxy - sx * sy) / den : 0.0;
  f.slope_deg = rad_to_deg(std::atan(f.slope));
  f.intercept = n > 0 ? (sy - f.slope * sx) / n : f.mean_height;
}

// Signed area of the disk of radius r centred at the origin within the rectangle spanned by the
// origin and (x, y): ∫₀ˣ∫₀ʸ 1_disk. For 0 ≤ x, y ≤ r, with s(u) = √(r² − u²):
//   xy                                   if the corner (x, y) is inside the disk,
//   y·x* + ∫_{x*}^{x} s(u) du, x* = s(y)  otherwise,
// and ∫₀ᵘ s = ½ (u s(u) + r² atan2(u, s(u))). s is evaluated as √((r − u)(r + u)) and the angle
// by atan2 rather than asin(u/r), which keeps full precision for disks nearly tangent to an edge.
double corner_area(double x, double y, double r) {
  const double sign = (x < 0) == (y < 0) ? 1.0 : -1.0;
  x = std::min(std::abs(x), r);
  y = std::min(std::abs(y), r);
  if (x * x + y * y <= r * r) return sign * x * y;
  auto chord = [r](double u) { return std::sqrt((r - u) * (r + u)); };
  auto primitive = [r, &chord](double u) {
    const double s = chord(u);
    return 0.5 * (u * s + r * r * std::atan2(u, s));
  };
  const double xs = chord(y);
  return sign * (y * xs + primitive(x) - primitive(xs));
}

}  // namespace

FreeSurface free_surface(const Disks& d, const Box& box, const MeasureSettings& s) {
  FreeSurface f;
  const double dbar = d.mean_diameter();
  const int bins = std::max(1, static_cast<int>(std::lround(box.length / (s.surface_bin * dbar))));
  f.bin_width = box.length / bins;
  f.height.assign(bins, 0.0);
  f.top_disk.assign(bins, -1);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const int k = profile_bin(f, d.x[i]);
    const double top = d.y[i] + d.r[i];
    if (f.top_disk[k] < 0 || top > f.height[k]) {
      f.height[k] = top;
      f.top_disk[k] = static_cast<std::int32_t>(i);
    }
  }
  double sum = 0;
  for (double h : f.height) sum += h;
  f.mean_height = sum / bins;
  fit_surface_line(f, box.length, s.surface_wall_margin * dbar);
  return f;
}

int profile_bin(const FreeSurface& f, double x) {
  return std::clamp(static_cast<int>(x / f.bin_width), 0, static_cast<int>(f.height.size()) - 1);
}

Vec2 surface_normal(const FreeSurface& f) {
  const double inv = 1.0 / std::sqrt(1.0 + f.slope * f.slope);
  return {-f.slope * inv, inv};
}

double surface_depth(const FreeSurface& f, Vec2 p) {
  return (f.intercept + f.slope * p.x - p.y) / std::sqrt(1.0 + f.slope * f.slope);
}

double pile_volume(const FreeSurface& f, const Box& box) {
  return box.length * f.mean_height;
}

double volumetric_strain(double volume, double volume0) {
  return volume0 > 0 ? (volume - volume0) / volume0 : 0.0;
}

Rect interior_window(const FreeSurface& f, const Box& box, double dbar, const MeasureSettings& s) {
  const double m = s.window_margin * dbar;
  Rect w{m, m, box.length - m, 0.0};
  // The fitted line is straight: its lowest point over [x0, x1] is at one end.
  const double lowest = std::min(f.intercept + f.slope * w.x0, f.intercept + f.slope * w.x1);
  w.y1 = lowest - m;
  return w;
}

StressWindow stress_window(const Disks& d, const Box& box, const FreeSurface& f, double m) {
  StressWindow w;
  w.inside.assign(d.size(), 0);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const bool in = d.x[i] >= m && d.x[i] <= box.length - m && d.y[i] >= m &&
                    d.y[i] <= f.height[profile_bin(f, d.x[i])] - m;
    w.inside[i] = in ? 1 : 0;
    w.grains += in ? 1 : 0;
  }
  for (std::size_t k = 0; k < f.height.size(); ++k) {
    const double x0 = std::max(static_cast<double>(k) * f.bin_width, m);
    const double x1 = std::min(static_cast<double>(k + 1) * f.bin_width, box.length - m);
    if (x1 > x0 && f.height[k] > 2 * m) w.area += (x1 - x0) * (f.height[k] - 2 * m);
  }
  return w;
}

double disk_rectangle_area(Vec2 c, double r, const Rect& q) {
  if (q.empty() || c.x + r <= q.x0 || c.x - r >= q.x1 || c.y + r <= q.y0 || c.y - r >= q.y1)
    return 0.0;
  if (c.x - r >= q.x0 && c.x + r <= q.x1 && c.y - r >= q.y0 && c.y + r <= q.y1) return kPi * r * r;
  // Inclusion–exclusion of the signed corner areas, relative to the centre.
  const double x0 = q.x0 - c.x, x1 = q.x1 - c.x, y0 = q.y0 - c.y, y1 = q.y1 - c.y;
  return corner_area(x1, y1, r) - corner_area(x0, y1, r) - corner_area(x1, y0, r) +
         corner_area(x0, y0, r);
}

double solid_fraction(const Disks& d, const Rect& window) {
  if (window.empty()) return 0.0;
  double covered = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    covered += disk_rectangle_area(d.centre(i), d.r[i], window);
  return covered / window.area();
}

}  // namespace unjam

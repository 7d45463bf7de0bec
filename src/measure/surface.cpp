#include "surface.hpp"

#include <algorithm>
#include <cmath>

namespace unjam {

FreeSurface free_surface(const Disks& d, const Box& box, const MeasureSettings& s) {
  FreeSurface f;
  const double dbar = d.mean_diameter();
  const int bins = std::max(1, static_cast<int>(std::lround(box.length / (s.surface_bin * dbar))));
  f.bin_width = box.length / bins;
  f.height.assign(bins, 0.0);
  f.top_disk.assign(bins, -1);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const int k = std::clamp(static_cast<int>(d.x[i] / f.bin_width), 0, bins - 1);
    const double top = d.y[i] + d.r[i];
    if (f.top_disk[k] < 0 || top > f.height[k]) {
      f.height[k] = top;
      f.top_disk[k] = static_cast<std::int32_t>(i);
    }
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0, sum = 0;
  int n = 0;
  for (int k = 0; k < bins; ++k) {
    sum += f.height[k];
    const double xc = (k + 0.5) * f.bin_width;
    const double margin = s.surface_wall_margin * dbar;
    if (f.top_disk[k] < 0 || xc < margin || xc > box.length - margin) continue;
    sx += xc;
    sy += f.height[k];
    sxx += xc * xc;
    sxy += xc * f.height[k];
    ++n;
  }
  f.mean_height = sum / bins;
  const double den = n * sxx - sx * sx;
  f.slope = (n >= 2 && den > 0) ? (n * sxy - sx * sy) / den : 0.0;
  f.slope_deg = rad_to_deg(std::atan(f.slope));
  return f;
}

}  // namespace unjam

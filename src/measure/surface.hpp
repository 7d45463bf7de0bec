// The free surface (SPEC §5.6): height profile on bins of width surface_bin·d̄, each bin's height
// being the top of the highest disk whose centre lies in it; a least-squares line through the
// bins at least surface_wall_margin·d̄ from the walls gives the slope.
#pragma once

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "disks.hpp"
#include "measure_settings.hpp"

namespace unjam {

struct FreeSurface {
  double bin_width = 0;               // [m]
  std::vector<double> height;         // h(x) per bin [m]; 0 for an empty bin
  std::vector<std::int32_t> top_disk; // highest disk of each bin, −1 if empty
  double slope = 0;                   // fitted dh/dx in the box frame [-]
  double slope_deg = 0;               // atan(slope) [°]
  double mean_height = 0;             // mean of h over all bins [m]
};

FreeSurface free_surface(const Disks& disks, const Box& box, const MeasureSettings& settings);

}  // namespace unjam

// The free surface and the volume of the pile (SPEC §5.6): height profile on bins of width
// surface_bin·d̄, each bin's height being the top of the highest disk whose centre lies in it; a
// least-squares line h = intercept + slope·x through the bins at least surface_wall_margin·d̄
// from the walls gives the slope and the normal n_S. The pile area V = L × mean h, the solid
// fraction C in an interior window with exact disk/rectangle intersection areas, and the
// interior window of the stress (the grains away from the walls, the floor and the surface).
#pragma once

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "disks.hpp"
#include "measure_settings.hpp"
#include "vec2.hpp"

namespace unjam {

struct FreeSurface {
  double bin_width = 0;                // [m]
  std::vector<double> height;          // h(x) per bin [m]; 0 for an empty bin
  std::vector<std::int32_t> top_disk;  // highest disk of each bin, −1 if empty
  double slope = 0;                    // fitted dh/dx in the box frame [-]
  double slope_deg = 0;                // atan(slope) [°]
  double mean_height = 0;              // mean of h over all bins [m]
  double intercept = 0;                // fitted h at x = 0 [m]
};

FreeSurface free_surface(const Disks& disks, const Box& box, const MeasureSettings& settings);

// The bin of the profile whose span holds x [m] (the first or last bin beyond the walls).
int profile_bin(const FreeSurface& surface, double x);

// n_S = (−slope, 1) / √(1 + slope²), the unit normal of the fitted line, pointing up.
Vec2 surface_normal(const FreeSurface& surface);

// Distance of p below the fitted line, along n_S [m]; negative above it.
double surface_depth(const FreeSurface& surface, Vec2 p);

// V = L × mean h, the pile area [m²] (per unit thickness).
double pile_volume(const FreeSurface& surface, const Box& box);

// ε_V = (V − V0) / V0 [-]; 0 when V0 ≤ 0 (no reference).
double volumetric_strain(double volume, double volume0);

// An axis-aligned rectangle of the box frame [m]; empty when x1 ≤ x0 or y1 ≤ y0.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  double area() const { return empty() ? 0.0 : (x1 - x0) * (y1 - y0); }
};

// The window of C: window_margin·d̄ from both side walls, from the floor and below the lowest
// point of the fitted surface line between the side margins (d̄ = mean_diameter).
Rect interior_window(const FreeSurface& surface, const Box& box, double mean_diameter,
                     const MeasureSettings& settings);

// The interior window of the stress, margin m [m] from everything the pile touches: the grains
// whose centres lie at m ≤ x ≤ L − m, y ≥ m and y ≤ h(x) − m, h(x) the profile height of the
// centre's bin (the top of that bin's highest disk), and the area of that region,
//   V_Ω = Σ_bins |bin ∩ [m, L − m]| × max(0, h_bin − 2m).
// Every centre lies below its bin's top (y_p + r_p ≤ h), so m = 0 holds every grain and V_Ω is
// then the pile area V. The profile, not the fitted line: a cut along the line would drop the
// grains above it even at m = 0, and the profile follows the surface over the bumps of a rough
// or curved pile; its noise, a fraction of d̄ per bin, averages out over the window.
struct StressWindow {
  std::vector<std::uint8_t> inside;  // per disk: 1 if its centre lies in the window
  std::size_t grains = 0;            // disks inside
  double area = 0;                   // V_Ω [m²]
};

StressWindow stress_window(const Disks& disks, const Box& box, const FreeSurface& surface,
                           double margin);

// Exact area of the intersection of the disk (centre, radius) with the rectangle [m²].
double disk_rectangle_area(Vec2 centre, double radius, const Rect& rect);

// C = Σ_disks |disk ∩ window| / |window| [-]; 0 for an empty window.
double solid_fraction(const Disks& disks, const Rect& window);

}  // namespace unjam

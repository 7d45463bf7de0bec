// A PNG picture of the pile in the box frame (bottom wall horizontal, whatever the tilt), with a
// legend band under it (picture_legend.hpp: θ_g, step and time, the direction of gravity, the
// colour key and a scale bar in mean diameters d̄). Two colourings:
//
//   forces  disks light grey; force chains as segments between the centres of contacting disks
//           (or from a centre to the wall) of width ∝ N/⟨N⟩: strong contacts (N above the mean
//           of their depth bin, the split of series.csv, networks.hpp) dark, weak ones blue,
//           critical (sliding) ones red on top.
//   speeds  disks filled by their speed |v| on a light-to-dark colour map from 0 to
//           `speed_max` (the fastest disk unless set, as a movie sets it for all its frames).
//
// ⟨N⟩ is the mean normal force over the contacts that carry one (N > 0); N/⟨N⟩ = rn/⟨rn⟩, so
// the picture does not depend on h. The walls are dark.
#pragma once

#include <filesystem>

#include "measure_settings.hpp"
#include "raster_image.hpp"
#include "world.hpp"

namespace unjam {

enum class PictureColours { forces, speeds };

struct PictureSettings {
  int width_px = 1600;           // image width [px]; the height follows the pile's height
  double margin = 0.02;          // blank border on every side [fraction of the box length L]
  bool fill_disks = true;        // light fill and outline, or the outline only (forces)
  double chain_width = 0.15;     // chain width at N = ⟨N⟩ [mean diameters]
  double max_chain_width = 0.5;  // chain width cap [mean diameters]
  PictureColours colours = PictureColours::forces;
  bool legend = true;       // the legend band under the pile
  double top = 0;           // top of the pile area [m]; 0 = the highest disk top
  double speed_max = 0;     // speeds: the colour bar's top [m/s]; 0 = the fastest disk's speed
  MeasureSettings measure;  // the free surface and depth bins of the strong/weak split
};

// The colours of the picture and its legend.
inline constexpr Rgb kPictureBackground{255, 255, 255};
inline constexpr Rgb kDiskFill{222, 222, 222};
inline constexpr Rgb kDiskEdge{150, 150, 150};
inline constexpr Rgb kWallColour{60, 60, 60};
inline constexpr Rgb kStrongChain{20, 20, 20};
inline constexpr Rgb kWeakChain{70, 120, 200};
inline constexpr Rgb kSlidingChain{210, 30, 30};
inline constexpr Rgb kLegendText{0, 0, 0};

// The speed colour map at `fraction` of speed_max, clamped to [0, 1]: light yellow at 0,
// orange, red, dark red at 1 (ColorBrewer's YlOrRd, linear between five stops).
Rgb speed_colour(double fraction);

// The height of the pile area [px]: the frame spans x ∈ [−m, L + m] and y ∈ [−m, y_top + m]
// with m = margin × L and y_top = `top` or the highest disk top (L/4 for an empty box), at
// scale = width_px / (L + 2m) [px/m]; pile height = ceil((y_top + 2m) × scale).
int pile_area_height(const World& world, const PictureSettings& settings);

// The picture: the pile area (rows [0, pile_area_height)), then, with `legend`, the legend band
// (legend_height(width_px) rows) under it.
RasterImage draw_pile(const World& world, const PictureSettings& settings);
// draw_pile encoded as PNG and written atomically to `path` (IoError on failure).
void write_pile_picture(const std::filesystem::path& path, const World& world,
                        const PictureSettings& settings = {});

}  // namespace unjam

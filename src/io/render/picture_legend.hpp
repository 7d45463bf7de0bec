// The legend band under a picture of the pile (pile_picture.hpp), two lines of text in the
// bitmap font (text.hpp) at scale max(1, width / 600):
//
//   line 1  θg = 12.34°  g (an arrow: gravity's direction in the picture)  step 1200
//           t = 0.12 s                                          ...  5 d̄ (a bar 5 d̄ long)
//   line 2  forces: a swatch and a label for strong, weak and sliding contacts, and the largest
//           N/⟨N⟩ (the chains' width grows with it); speeds: "|v| [m/s]", the lower value 0,
//           the colour bar from speed_colour(0) to speed_colour(1), the upper value.
//
// The layout is computed by the same function that draws it, so the positions it returns are
// where the parts are (the tests read the pixels there).
#pragma once

#include <cstdint>

#include "pile_picture.hpp"
#include "raster_image.hpp"

namespace unjam {

struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the pixels [x0, x1) × [y0, y1)
};

struct LegendContent {
  double theta_g_deg = 0;  // θ_g [°]
  double time = 0;         // t [s]
  std::int64_t step = 0;
  PictureColours colours = PictureColours::forces;
  double speed_max = 0;        // speeds: the colour bar's top [m/s]
  double max_force_ratio = 0;  // forces: the largest N/⟨N⟩ (0 when no contact carries force)
  double diameter_px = 0;      // d̄ in the picture [px]
};

struct LegendLayout {
  int top = 0, height = 0;  // the band: rows [top, top + height)
  int scale = 1;            // font pixel [px]
  int line_y[2] = {0, 0};   // top of each line's text box [px]
  PixelBox colour_bar;      // speeds: x0 has speed_colour(0), x1 − 1 speed_colour(1)
  PixelBox swatches[3];     // forces: strong, weak, sliding
  PixelBox scale_bar;       // `scale_bar_diameters` d̄ long
  int scale_bar_diameters = 0;
  int text_right = 0;  // the right end of the text of line 1 [px]
};

int legend_scale(int width_px);
int legend_height(int width_px);  // [px]

// Lays the legend out in a band starting at row `top` of an image `width_px` wide, and draws it
// on `image` if given.
LegendLayout lay_out_legend(const LegendContent& content, int width_px, int top,
                            RasterImage* image = nullptr);

// Where draw_pile(world, settings) puts the parts of its legend.
LegendLayout picture_legend_layout(const World& world, const PictureSettings& settings);

}  // namespace unjam

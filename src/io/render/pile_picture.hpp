// A PNG picture of the pile in the box frame (bottom wall horizontal, whatever the tilt): disks
// as light circles, force chains as segments between the centres of contacting disks (or from
// a centre to the wall) of width ∝ N/⟨N⟩, critical (sliding) contacts in red, the walls dark.
// ⟨N⟩ is the mean normal force over the contacts that carry one (N > 0); N/⟨N⟩ = rn/⟨rn⟩,
// so the picture does not depend on h.
#pragma once

#include <filesystem>

#include "raster_image.hpp"
#include "world.hpp"

namespace unjam {

struct PictureSettings {
  int width_px = 1600;           // image width [px]; the height follows the pile's height
  double margin = 0.02;          // blank border on every side [fraction of the box length L]
  bool fill_disks = true;        // light fill and outline, or the outline only
  double chain_width = 0.15;     // chain width at N = ⟨N⟩ [mean diameters]
  double max_chain_width = 0.5;  // chain width cap [mean diameters]
};

// The picture as an image. The frame spans x ∈ [−m, L + m] and y ∈ [−m, y_top + m] with
// m = margin × L and y_top the highest disk top (L/4 for an empty box), at
// scale = width_px / (L + 2m) [px/m]; height_px = ceil((y_top + 2m) × scale).
RasterImage draw_pile(const World& world, const PictureSettings& settings);
// draw_pile encoded as PNG and written atomically to `path` (IoError on failure).
void write_pile_picture(const std::filesystem::path& path, const World& world,
                        const PictureSettings& settings = {});

}  // namespace unjam

#include "pile_picture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "atomic_file.hpp"

namespace unjam {
namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kDiskFill{222, 222, 222};
constexpr Rgb kDiskEdge{150, 150, 150};
constexpr Rgb kWall{60, 60, 60};
constexpr Rgb kChain{20, 20, 20};
constexpr Rgb kCritical{210, 30, 30};

// Box frame [m] → pixels: x right, y down from the top of the picture.
struct Frame {
  double margin = 0, top = 0, scale = 0;  // [m], [m], [px/m]
  double px(double x) const { return (x + margin) * scale; }
  double py(double y) const { return (top + margin - y) * scale; }
};

Frame frame_of(const World& world, const PictureSettings& s) {
  const Disks& d = world.disks;
  Frame f;
  f.margin = s.margin * world.box.length;
  f.top = 0.25 * world.box.length;
  if (d.size() > 0) {
    f.top = d.y[0] + d.r[0];
    for (std::size_t i = 1; i < d.size(); ++i) f.top = std::max(f.top, d.y[i] + d.r[i]);
  }
  f.scale = s.width_px / (world.box.length + 2 * f.margin);
  return f;
}

void draw_disks(RasterImage& image, const Disks& d, const Frame& f, bool fill) {
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double cx = f.px(d.x[i]), cy = f.py(d.y[i]), r = d.r[i] * f.scale;
    if (fill) image.fill_disk(cx, cy, r, kDiskFill);
    image.stroke_circle(cx, cy, r - 0.5, 1.0, kDiskEdge);
  }
}

// Chains of the non-critical contacts first, so the critical ones are drawn on top.
void draw_chains(RasterImage& image, const World& world, const Frame& f, const PictureSettings& s) {
  double sum = 0;
  int carrying = 0;
  for (const Contact& c : world.contacts)
    if (c.rn > 0) sum += c.rn, ++carrying;
  if (carrying == 0) return;
  const double mean_rn = sum / carrying, d_px = world.disks.mean_diameter() * f.scale;
  const auto n = static_cast<std::int32_t>(world.disks.size());
  for (bool critical : {false, true}) {
    for (const Contact& c : world.contacts) {
      if (c.rn <= 0 || (c.status == ContactStatus::slide) != critical) continue;
      const Vec2 b = world.disks.centre(c.b);
      const bool wall = c.a >= n;  // a butt cap ends the chain on the wall, not beyond it
      const Vec2 a =
          wall ? world.box.project(static_cast<Wall>(c.a - n), b) : world.disks.centre(c.a);
      const double width = std::min(s.chain_width * c.rn / mean_rn, s.max_chain_width) * d_px;
      image.draw_line(f.px(a.x), f.py(a.y), f.px(b.x), f.py(b.y), width,
                      critical ? kCritical : kChain,
                      wall ? RasterImage::Cap::butt : RasterImage::Cap::round);
    }
  }
}

void draw_walls(RasterImage& image, const World& world, const Frame& f) {
  const double L = world.box.length, top = f.top + f.margin;
  const double width = std::max(2.0, 0.1 * world.disks.mean_diameter() * f.scale);
  image.draw_line(f.px(0), f.py(0), f.px(L), f.py(0), width, kWall);
  image.draw_line(f.px(0), f.py(0), f.px(0), f.py(top), width, kWall);
  image.draw_line(f.px(L), f.py(0), f.px(L), f.py(top), width, kWall);
}

}  // namespace

RasterImage draw_pile(const World& world, const PictureSettings& s) {
  if (s.width_px <= 0 || !(world.box.length > 0))
    throw std::invalid_argument("draw_pile: the width and the box length must be positive");
  const Frame f = frame_of(world, s);
  const int height = static_cast<int>(std::ceil((f.top + 2 * f.margin) * f.scale));
  RasterImage image(s.width_px, std::max(height, 1), kBackground);
  draw_disks(image, world.disks, f, s.fill_disks);
  draw_chains(image, world, f, s);
  draw_walls(image, world, f);
  return image;
}

void write_pile_picture(const std::filesystem::path& path, const World& world,
                        const PictureSettings& settings) {
  write_file_atomically(path, draw_pile(world, settings).encode_png());
}

}  // namespace unjam

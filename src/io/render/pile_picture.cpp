#include "pile_picture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "atomic_file.hpp"
#include "networks.hpp"
#include "picture_legend.hpp"
#include "surface.hpp"

namespace unjam {
namespace {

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
  if (s.top > 0) f.top = s.top;
  f.scale = s.width_px / (world.box.length + 2 * f.margin);
  return f;
}

double max_speed(const Disks& d) {
  double v = 0;
  for (std::size_t i = 0; i < d.size(); ++i) v = std::max(v, std::hypot(d.vx[i], d.vy[i]));
  return v;
}

double speed_max_of(const World& world, const PictureSettings& s) {
  return s.speed_max > 0 ? s.speed_max : max_speed(world.disks);
}

void draw_disks(RasterImage& image, const World& world, const Frame& f, const PictureSettings& s) {
  const Disks& d = world.disks;
  const double v_max = speed_max_of(world, s);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double cx = f.px(d.x[i]), cy = f.py(d.y[i]), r = d.r[i] * f.scale;
    if (s.colours == PictureColours::speeds) {
      const double v = std::hypot(d.vx[i], d.vy[i]);
      image.fill_disk(cx, cy, r, speed_colour(v_max > 0 ? v / v_max : 0.0));
    } else if (s.fill_disks) {
      image.fill_disk(cx, cy, r, kDiskFill);
    }
    image.stroke_circle(cx, cy, r - 0.5, 1.0, kDiskEdge);
  }
}

// ⟨rn⟩ over the contacts that carry a force (0 when none does).
double mean_rn(const World& world) {
  double sum = 0;
  int carrying = 0;
  for (const Contact& c : world.contacts)
    if (c.rn > 0) sum += c.rn, ++carrying;
  return carrying == 0 ? 0.0 : sum / carrying;
}

double max_force_ratio(const World& world) {
  const double mean = mean_rn(world);
  double ratio = 0;
  for (const Contact& c : world.contacts)
    if (mean > 0) ratio = std::max(ratio, c.rn / mean);
  return ratio;
}

// Weak chains first, then strong, then the critical ones on top.
void draw_chains(RasterImage& image, const World& world, const Frame& f, const PictureSettings& s) {
  const double mean = mean_rn(world);
  if (mean == 0) return;
  const NetworkSplit split =
      split_networks(world, free_surface(world.disks, world.box, s.measure), s.measure);
  const double d_px = world.disks.mean_diameter() * f.scale;
  const auto n = static_cast<std::int32_t>(world.disks.size());
  for (int layer = 0; layer < 3; ++layer) {
    for (std::size_t k = 0; k < world.contacts.size(); ++k) {
      const Contact& c = world.contacts[k];
      const int kind = c.status == ContactStatus::slide ? 2 : split.strong[k] ? 1 : 0;
      if (c.rn <= 0 || kind != layer) continue;
      const Vec2 b = world.disks.centre(c.b);
      const bool wall = c.a >= n;  // a butt cap ends the chain on the wall, not beyond it
      const Vec2 a =
          wall ? world.box.project(static_cast<Wall>(c.a - n), b) : world.disks.centre(c.a);
      const double width = std::min(s.chain_width * c.rn / mean, s.max_chain_width) * d_px;
      const Rgb colour[3] = {kWeakChain, kStrongChain, kSlidingChain};
      image.draw_line(f.px(a.x), f.py(a.y), f.px(b.x), f.py(b.y), width, colour[layer],
                      wall ? RasterImage::Cap::butt : RasterImage::Cap::round);
    }
  }
}

void draw_walls(RasterImage& image, const World& world, const Frame& f) {
  const double L = world.box.length, top = f.top + f.margin;
  const double width = std::max(2.0, 0.1 * world.disks.mean_diameter() * f.scale);
  image.draw_line(f.px(0), f.py(0), f.px(L), f.py(0), width, kWallColour);
  image.draw_line(f.px(0), f.py(0), f.px(0), f.py(top), width, kWallColour);
  image.draw_line(f.px(L), f.py(0), f.px(L), f.py(top), width, kWallColour);
}

LegendContent legend_content(const World& world, const PictureSettings& s, const Frame& f) {
  LegendContent c;
  c.theta_g_deg = world.tilt_deg;
  c.time = world.time;
  c.step = world.step;
  c.colours = s.colours;
  c.speed_max = speed_max_of(world, s);
  c.max_force_ratio = max_force_ratio(world);
  c.diameter_px = world.disks.size() > 0 ? world.disks.mean_diameter() * f.scale : 0.0;
  return c;
}

}  // namespace

Rgb speed_colour(double fraction) {
  static constexpr Rgb stops[] = {
      {255, 255, 204}, {254, 217, 118}, {253, 141, 60}, {227, 26, 28}, {128, 0, 38}};
  const double t = std::clamp(std::isnan(fraction) ? 0.0 : fraction, 0.0, 1.0) * 4;
  const int k = std::min(static_cast<int>(t), 3);
  const double u = t - k;
  auto mix = [u](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + u * (b - a)));
  };
  const Rgb a = stops[k], b = stops[k + 1];
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

int pile_area_height(const World& world, const PictureSettings& s) {
  if (s.width_px <= 0 || !(world.box.length > 0))
    throw std::invalid_argument("draw_pile: the width and the box length must be positive");
  const Frame f = frame_of(world, s);
  return std::max(1, static_cast<int>(std::ceil((f.top + 2 * f.margin) * f.scale)));
}

RasterImage draw_pile(const World& world, const PictureSettings& s) {
  const int pile_height = pile_area_height(world, s);
  const Frame f = frame_of(world, s);
  const int height = pile_height + (s.legend ? legend_height(s.width_px) : 0);
  RasterImage image(s.width_px, height, kPictureBackground);
  draw_disks(image, world, f, s);
  if (s.colours == PictureColours::forces) draw_chains(image, world, f, s);
  draw_walls(image, world, f);
  // The pile area is cleared below its last row: a chain or wall there belongs to the pile
  // area's margin, and the legend must not be drawn over anything.
  if (s.legend) {
    image.fill_rect(0, pile_height, s.width_px, height, kPictureBackground);
    lay_out_legend(legend_content(world, s, f), s.width_px, pile_height, &image);
  }
  return image;
}

LegendLayout picture_legend_layout(const World& world, const PictureSettings& s) {
  return lay_out_legend(legend_content(world, s, frame_of(world, s)), s.width_px,
                        pile_area_height(world, s));
}

void write_pile_picture(const std::filesystem::path& path, const World& world,
                        const PictureSettings& settings) {
  write_file_atomically(path, draw_pile(world, settings).encode_png());
}

}  // namespace unjam

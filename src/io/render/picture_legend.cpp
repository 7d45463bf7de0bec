#include "picture_legend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "text.hpp"

namespace unjam {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Positions within one line of text, from the top of its text box, in font pixels.
constexpr int kCapTop = kTextTopRows;  // the top of capitals and digits
constexpr int kCapRows = 7;

// Draws on the image if there is one; the layout is computed either way.
struct Pen {
  RasterImage* image;
  int scale;
  int text(int x, int y, const std::string& s) const {
    return image ? draw_text(*image, x, y, s, scale, kLegendText) : x + text_width(s, scale);
  }
  void box(const PixelBox& b, Rgb colour) const {
    if (image) image->fill_rect(b.x0, b.y0, b.x1, b.y1, colour);
  }
};

// A box of the capitals' height starting at x on the line whose text box starts at y.
PixelBox cap_box(int x, int y, int width, int scale) {
  return {x, y + kCapTop * scale, x + width, y + (kCapTop + kCapRows) * scale};
}

// An arrow along gravity g = |g|(sin θ_g, −cos θ_g) of the box frame: on the picture (y down)
// the direction (sin θ_g, cos θ_g), centred in a square of the capitals' height at x.
int gravity_arrow(const Pen& pen, int x, int y, double theta_deg) {
  const int side = kCapRows * pen.scale;
  if (!pen.image) return x + side;
  const double a = theta_deg * kPi / 180, r = 0.45 * side, w = std::max(1.0, 0.8 * pen.scale);
  const double cx = x + 0.5 * side, cy = y + (kCapTop + 0.5 * kCapRows) * pen.scale;
  const double dx = std::sin(a), dy = std::cos(a);
  const double tip_x = cx + r * dx, tip_y = cy + r * dy;
  pen.image->draw_line(cx - r * dx, cy - r * dy, tip_x, tip_y, w, kLegendText);
  for (double side_sign : {-1.0, 1.0}) {  // the head: two strokes 30° off the shaft
    const double b = std::atan2(dy, dx) + kPi + side_sign * kPi / 6;
    pen.image->draw_line(tip_x, tip_y, tip_x + 0.5 * r * std::cos(b), tip_y + 0.5 * r * std::sin(b),
                         w, kLegendText);
  }
  return x + side;
}

// The longest bar of 1, 2, 5, 10, 20, 50 ... mean diameters within a fifth of the width.
int scale_bar_diameters(double diameter_px, int width_px) {
  if (!(diameter_px > 0)) return 0;
  int best = 1;
  for (int decade = 1; decade <= 100000; decade *= 10)
    for (int k : {1, 2, 5})
      if (k * decade * diameter_px <= 0.2 * width_px) best = k * decade;
  return best;
}

void first_line(LegendLayout& l, const LegendContent& c, int width_px, const Pen& pen) {
  const int s = l.scale, y = l.line_y[0], space = 6 * s;
  int x = pen.text(4 * s, y, fmt::format("θg = {:.2f}°", c.theta_g_deg));
  x = pen.text(x + 3 * space, y, "g");
  x = gravity_arrow(pen, x + s, y, c.theta_g_deg);
  x = pen.text(x + 3 * space, y, fmt::format("step {}", c.step));
  l.text_right = pen.text(x + 3 * space, y, fmt::format("t = {:.6g} s", c.time));
  l.scale_bar_diameters = scale_bar_diameters(c.diameter_px, width_px);
  if (l.scale_bar_diameters == 0) return;
  const int length = static_cast<int>(std::lround(l.scale_bar_diameters * c.diameter_px));
  const int x1 = width_px - 4 * s;
  l.scale_bar = {x1 - length, y + (kCapTop + 3) * s, x1, y + (kCapTop + 5) * s};
  pen.box(l.scale_bar, kLegendText);
  const std::string label = fmt::format("{} d\u0304", l.scale_bar_diameters);
  pen.text(l.scale_bar.x0 - 2 * space - text_width(label, s), y, label);
}

void force_key(LegendLayout& l, const LegendContent& c, const Pen& pen) {
  const int s = l.scale, y = l.line_y[1], space = 6 * s;
  const Rgb colours[3] = {kStrongChain, kWeakChain, kSlidingChain};
  const char* labels[3] = {"strong (N > ⟨N⟩ of its depth)", "weak", "sliding"};
  int x = 4 * s;
  for (int k = 0; k < 3; ++k) {
    l.swatches[k] = cap_box(x, y, kCapRows * s, s);
    pen.box(l.swatches[k], colours[k]);
    x = pen.text(l.swatches[k].x1 + 2 * s, y, labels[k]) + 3 * space;
  }
  pen.text(x, y,
           c.max_force_ratio > 0
               ? fmt::format("width ~ N/⟨N⟩, largest N/⟨N⟩ = {:.3g}", c.max_force_ratio)
               : std::string("no contact carries a force"));
}

void speed_key(LegendLayout& l, const LegendContent& c, int width_px, const Pen& pen) {
  const int s = l.scale, y = l.line_y[1], space = 6 * s;
  int x = pen.text(4 * s, y, "|v| [m/s]");
  x = pen.text(x + 2 * space, y, "0") + 2 * space;
  l.colour_bar = cap_box(x, y, std::max(60 * s, width_px / 3), s);
  const PixelBox& b = l.colour_bar;
  pen.box({b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1}, kWallColour);  // a frame around the bar
  for (int i = b.x0; i < b.x1; ++i)
    pen.box({i, b.y0, i + 1, b.y1},
            speed_colour(static_cast<double>(i - b.x0) / (b.x1 - 1 - b.x0)));
  pen.text(b.x1 + 2 * space, y, fmt::format("{:.3g}", c.speed_max));
}

}  // namespace

int legend_scale(int width_px) {
  return std::max(1, width_px / 600);
}

int legend_height(int width_px) {
  const int s = legend_scale(width_px);
  return 4 * s + 2 * line_height(s) + 3 * s + 4 * s;
}

LegendLayout lay_out_legend(const LegendContent& content, int width_px, int top,
                            RasterImage* image) {
  LegendLayout l;
  l.scale = legend_scale(width_px);
  l.top = top;
  l.height = legend_height(width_px);
  l.line_y[0] = top + 4 * l.scale;
  l.line_y[1] = l.line_y[0] + line_height(l.scale) + 3 * l.scale;
  const Pen pen{image, l.scale};
  first_line(l, content, width_px, pen);
  if (content.colours == PictureColours::forces)
    force_key(l, content, pen);
  else
    speed_key(l, content, width_px, pen);
  return l;
}

}  // namespace unjam

// A small RGB rasteriser for pictures of the pile: anti-aliased filled disks, circle outlines
// and thick segments, encoded to PNG with libpng. Pixel coordinates: x to the right, y down,
// pixel (i, j) covers [i, i+1) × [j, j+1).
//
// Anti-aliasing by distance: a pixel whose centre is at distance d from the shape's boundary
// (d < 0 inside) gets coverage clamp(0.5 − d, 0, 1), the exact area fraction for a straight
// edge crossing the pixel parallel to a side, close enough for curves larger than a pixel.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace unjam {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

class RasterImage {
 public:
  // width, height > 0 [px], filled with `background` (std::invalid_argument otherwise).
  RasterImage(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb pixel(int x, int y) const;

  void fill_disk(double cx, double cy, double radius, Rgb colour);
  // Sets the pixels [x0, x1) × [y0, y1) (clipped to the image) to `colour`, unblended.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb colour);
  void stroke_circle(double cx, double cy, double radius, double line_width, Rgb colour);
  enum class Cap { round, butt };
  // A segment of the given width; butt caps end it square at its end points.
  void draw_line(double x0, double y0, double x1, double y1, double width, Rgb colour,
                 Cap cap = Cap::round);

  // The image as a PNG file's bytes (8-bit RGB); IoError if libpng fails.
  std::vector<std::uint8_t> encode_png() const;

 private:
  // Paints pixels of the box [x0, x1) × [y0, y1) (clipped) with coverage(px centre x, y).
  template <typename Coverage>
  void paint(double x0, double y0, double x1, double y1, Rgb colour, Coverage coverage);
  void blend(int x, int y, double coverage, Rgb colour);

  int width_, height_;
  std::vector<std::uint8_t> rgb_;  // row-major, 3 bytes per pixel
};

}  // namespace unjam

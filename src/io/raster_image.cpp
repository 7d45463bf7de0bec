#include "raster_image.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "atomic_file.hpp"

namespace unjam {
namespace {

double coverage_of(double signed_distance) {
  return std::clamp(0.5 - signed_distance, 0.0, 1.0);
}

// Distance from p to the segment [a, b] [px].
double segment_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const double s = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (ax + s * dx), py - (ay + s * dy));
}

}  // namespace

RasterImage::RasterImage(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(
        fmt::format("raster image size {}x{} is not positive", width, height));
  rgb_.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (std::size_t k = 0; k < rgb_.size(); k += 3) {
    rgb_[k] = background.r;
    rgb_[k + 1] = background.g;
    rgb_[k + 2] = background.b;
  }
}

Rgb RasterImage::pixel(int x, int y) const {
  const std::size_t k = 3 * (static_cast<std::size_t>(y) * width_ + x);
  return {rgb_.at(k), rgb_.at(k + 1), rgb_.at(k + 2)};
}

void RasterImage::blend(int x, int y, double coverage, Rgb c) {
  if (coverage <= 0) return;
  std::uint8_t* p = &rgb_[3 * (static_cast<std::size_t>(y) * width_ + x)];
  for (int k = 0; k < 3; ++k) {
    const double target = k == 0 ? c.r : k == 1 ? c.g : c.b;
    p[k] = static_cast<std::uint8_t>(std::lround(p[k] + coverage * (target - p[k])));
  }
}

template <typename Coverage>
void RasterImage::paint(double x0, double y0, double x1, double y1, Rgb colour, Coverage cov) {
  const int i0 = std::max(0, static_cast<int>(std::floor(x0)));
  const int j0 = std::max(0, static_cast<int>(std::floor(y0)));
  const int i1 = std::min(width_, static_cast<int>(std::ceil(x1)));
  const int j1 = std::min(height_, static_cast<int>(std::ceil(y1)));
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) blend(i, j, cov(i + 0.5, j + 0.5), colour);
}

void RasterImage::fill_disk(double cx, double cy, double radius, Rgb colour) {
  const double e = radius + 1;
  paint(cx - e, cy - e, cx + e, cy + e, colour,
        [&](double x, double y) { return coverage_of(std::hypot(x - cx, y - cy) - radius); });
}

void RasterImage::stroke_circle(double cx, double cy, double radius, double line_width,
                                Rgb colour) {
  const double e = radius + 0.5 * line_width + 1;
  paint(cx - e, cy - e, cx + e, cy + e, colour, [&](double x, double y) {
    return coverage_of(std::abs(std::hypot(x - cx, y - cy) - radius) - 0.5 * line_width);
  });
}

void RasterImage::draw_line(double x0, double y0, double x1, double y1, double width, Rgb colour) {
  const double e = 0.5 * width + 1;
  paint(std::min(x0, x1) - e, std::min(y0, y1) - e, std::max(x0, x1) + e, std::max(y0, y1) + e,
        colour, [&](double x, double y) {
          return coverage_of(segment_distance(x, y, x0, y0, x1, y1) - 0.5 * width);
        });
}

std::vector<std::uint8_t> RasterImage::encode_png() const {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width_);
  image.height = static_cast<png_uint_32>(height_);
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  // First call measures, second writes (libpng's simplified API).
  if (png_image_write_to_memory(&image, nullptr, &size, 0, rgb_.data(), 0, nullptr) == 0)
    throw IoError(fmt::format("png encoding failed: {}", image.message));
  std::vector<std::uint8_t> out(size);
  if (png_image_write_to_memory(&image, out.data(), &size, 0, rgb_.data(), 0, nullptr) == 0)
    throw IoError(fmt::format("png encoding failed: {}", image.message));
  out.resize(size);
  return out;
}

}  // namespace unjam

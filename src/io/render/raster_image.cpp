#include "raster_image.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "atomic_file.hpp"

namespace unjam {
namespace {

// |(x, y)| [px]; std::hypot is several times slower and its overflow care is not needed here.
double distance(double x, double y) {
  return std::sqrt(x * x + y * y);
}

double coverage_of(double signed_distance) {
  return std::clamp(0.5 - signed_distance, 0.0, 1.0);
}

// Position of p relative to the segment [a, b]: `along` the axis from a [px] (0 at a, `length`
// at b) and `across` it (distance to the axis line) [px].
struct SegmentCoordinates {
  double along, across, length;
};

SegmentCoordinates segment_coordinates(double px, double py, double ax, double ay, double bx,
                                       double by) {
  const double dx = bx - ax, dy = by - ay, length = distance(dx, dy);
  if (length == 0) return {0.0, distance(px - ax, py - ay), 0.0};
  const double along = ((px - ax) * dx + (py - ay) * dy) / length;
  const double across = std::abs((px - ax) * dy - (py - ay) * dx) / length;
  return {along, across, length};
}

// Signed distance to a segment of half-width `half` with round caps (a stadium) [px].
double round_cap_distance(const SegmentCoordinates& s, double half) {
  const double beyond = s.along < 0 ? -s.along : s.along > s.length ? s.along - s.length : 0.0;
  return distance(beyond, s.across) - half;
}

// Signed distance to the rectangle of half-width `half` with butt caps [px].
double butt_cap_distance(const SegmentCoordinates& s, double half) {
  return std::max({s.across - half, -s.along, s.along - s.length});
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
        [&](double x, double y) { return coverage_of(distance(x - cx, y - cy) - radius); });
}

void RasterImage::fill_rect(int x0, int y0, int x1, int y1, Rgb colour) {
  for (int j = std::max(0, y0); j < std::min(height_, y1); ++j)
    for (int i = std::max(0, x0); i < std::min(width_, x1); ++i) {
      std::uint8_t* p = &rgb_[3 * (static_cast<std::size_t>(j) * width_ + i)];
      p[0] = colour.r;
      p[1] = colour.g;
      p[2] = colour.b;
    }
}

void RasterImage::stroke_circle(double cx, double cy, double radius, double line_width,
                                Rgb colour) {
  const double e = radius + 0.5 * line_width + 1;
  paint(cx - e, cy - e, cx + e, cy + e, colour, [&](double x, double y) {
    return coverage_of(std::abs(distance(x - cx, y - cy) - radius) - 0.5 * line_width);
  });
}

void RasterImage::draw_line(double x0, double y0, double x1, double y1, double width, Rgb colour,
                            Cap cap) {
  const double half = 0.5 * width, e = half + 1;
  paint(std::min(x0, x1) - e, std::min(y0, y1) - e, std::max(x0, x1) + e, std::max(y0, y1) + e,
        colour, [&](double x, double y) {
          const SegmentCoordinates s = segment_coordinates(x, y, x0, y0, x1, y1);
          return coverage_of(cap == Cap::round ? round_cap_distance(s, half)
                                               : butt_cap_distance(s, half));
        });
}

std::vector<std::uint8_t> RasterImage::encode_png() const {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width_);
  image.height = static_cast<png_uint_32>(height_);
  image.format = PNG_FORMAT_RGB;
  image.flags = PNG_IMAGE_FLAG_FAST;  // faster zlib settings; the file is somewhat larger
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

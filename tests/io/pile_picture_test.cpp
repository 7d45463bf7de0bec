#include "pile_picture.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>

#include "atomic_file.hpp"
#include "io_test_support.hpp"
#include "picture_legend.hpp"
#include "text.hpp"

namespace unjam {
namespace {

// The PNG read back with libpng into 8-bit RGB.
struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Rgb at(int x, int y) const {
    const std::size_t k = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

Decoded decode(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_file(&image, path.c_str()), 0) << image.message;
  image.format = PNG_FORMAT_RGB;
  Decoded d{static_cast<int>(image.width), static_cast<int>(image.height), {}};
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  EXPECT_NE(png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr), 0) << image.message;
  return d;
}

Contact contact(std::int32_t a, std::int32_t b, double rn, ContactStatus status) {
  Contact c;
  c.a = a;
  c.b = b;
  c.rn = rn;
  c.status = status;
  return c;
}

// Four disks of radius 1 mm in a row on the floor of a 12 mm box; A–B stick (N = 1.5 ⟨N⟩:
// strong), C–D slide, B–C open, and D on the bottom wall (N = 0.75 ⟨N⟩: weak). All the contacts
// are in one depth bin, so strong means above ⟨N⟩ = 4/3 × 10⁻⁶ / h.
World row_of_four() {
  World w;
  w.box.length = 12e-3;
  for (double x : {3e-3, 5e-3, 7e-3, 9e-3}) w.disks.add({x, 1e-3}, 1e-3, 2600.0);
  w.contacts = {contact(0, 1, 2e-6, ContactStatus::stick), contact(1, 2, 0.0, ContactStatus::open),
                contact(2, 3, 1e-6, ContactStatus::slide),
                contact(4, 3, 1e-6, ContactStatus::stick)};  // body 4 = N + bottom wall
  return w;
}

TEST(PilePicture, PngHasSignatureAndTheDocumentedSize) {
  const test::ScratchDir dir("picture_size");
  const World w = row_of_four();
  PictureSettings s;
  s.width_px = 600;
  write_pile_picture(dir / "p.png", w, s);
  const std::vector<std::uint8_t> bytes = read_file_bytes(dir / "p.png");
  const std::vector<std::uint8_t> signature = {137, 80, 78, 71, 13, 10, 26, 10};
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), bytes.begin()));
  // Frame of pile_picture.hpp: m = 0.02 L, top = 2 mm (the disk tops), scale = 600 / (L + 2m).
  const double m = 0.02 * 12e-3, scale = 600 / (12e-3 + 2 * m);
  const int height = static_cast<int>(std::ceil((2e-3 + 2 * m) * scale));
  const Decoded d = decode(dir / "p.png");
  EXPECT_EQ(d.width, 600);
  EXPECT_EQ(pile_area_height(w, s), height);
  // The legend band: 4 + 11 + 3 + 11 + 4 font pixels at scale 600 / 600 = 1.
  EXPECT_EQ(legend_height(600), 33);
  EXPECT_EQ(d.height, height + 33);
  s.legend = false;
  EXPECT_EQ(draw_pile(w, s).height(), height);
}

TEST(PilePicture, DefaultWidthIs1600) {
  EXPECT_EQ(draw_pile(row_of_four(), {}).width(), 1600);
}

// Pixels at known places of the box frame have the colours of what is drawn there.
TEST(PilePicture, ChainsDisksWallsAndBackgroundWhereExpected) {
  const test::ScratchDir dir("picture_pixels");
  PictureSettings s;
  s.width_px = 600;
  write_pile_picture(dir / "p.png", row_of_four(), s);
  const Decoded d = decode(dir / "p.png");
  const double m = 0.02 * 12e-3, scale = 600 / (12e-3 + 2 * m), top = 2e-3;
  auto at = [&](double x, double y) {
    return d.at(static_cast<int>((x + m) * scale), static_cast<int>((top + m - y) * scale));
  };
  // Chains are 0.15 d̄ = 0.3 mm ≈ 14 px wide at N = ⟨N⟩ (10 px at 0.75 ⟨N⟩): full coverage on
  // their axis.
  EXPECT_EQ(at(4e-3, 1e-3), (Rgb{20, 20, 20}));       // A–B, stick, strong
  EXPECT_EQ(at(8e-3, 1e-3), (Rgb{210, 30, 30}));      // C–D, sliding: critical colour
  EXPECT_EQ(at(9e-3, 0.5e-3), (Rgb{70, 120, 200}));   // D to its foot on the bottom wall: weak
  EXPECT_EQ(at(5e-3, 1.6e-3), (Rgb{222, 222, 222}));  // inside B, 0.6 mm off any chain
  EXPECT_EQ(at(11e-3, 0.0), (Rgb{60, 60, 60}));       // bottom wall
  EXPECT_EQ(at(1e-3, 2.2e-3), (Rgb{255, 255, 255}));  // above the pile, away from the walls
  // The chain of D ends square on the wall axis: the pixel whose centre is 5.5–6.5 px below
  // that axis is past the wall's half-width (0.1 d̄ / 2 ≈ 4.8 px) and would be inside a round
  // cap (7.2 px); it must be background.
  const double wall_axis = (top + m) * scale;
  const int below = static_cast<int>(std::ceil(wall_axis + 5.0));
  EXPECT_EQ(d.at(static_cast<int>((9e-3 + m) * scale), below), (Rgb{255, 255, 255}));
}

// The legend is drawn under the pile area, never over it: the rows of the pile area are the same
// with and without it, and the band under them holds ink (the text).
TEST(PilePicture, LegendLeavesThePileAreaAlone) {
  World w = row_of_four();
  w.tilt_deg = 23.5;
  w.disks.vx[2] = 0.3;
  for (PictureColours colours : {PictureColours::forces, PictureColours::speeds}) {
    PictureSettings s;
    s.width_px = 900;
    s.colours = colours;
    const RasterImage with = draw_pile(w, s);
    s.legend = false;
    const RasterImage without = draw_pile(w, s);
    ASSERT_EQ(with.height(), without.height() + legend_height(900));
    for (int y = 0; y < without.height(); ++y)
      for (int x = 0; x < 900; ++x)
        ASSERT_EQ(with.pixel(x, y), without.pixel(x, y)) << x << "," << y;
    int ink = 0;
    for (int y = without.height(); y < with.height(); ++y)
      for (int x = 0; x < 900; ++x) ink += with.pixel(x, y) == kLegendText;
    EXPECT_GT(ink, 200);
  }
}

// The first line says θg with two decimals: its text is drawn where the layout puts it.
TEST(PilePicture, LegendStartsWithTheAngle) {
  World w = row_of_four();
  w.tilt_deg = 7.25;
  PictureSettings s;
  s.width_px = 1200;  // font scale 2
  const RasterImage image = draw_pile(w, s);
  const LegendLayout l = picture_legend_layout(w, s);
  ASSERT_EQ(l.scale, 2);
  RasterImage expected(1200, line_height(2), kPictureBackground);
  draw_text(expected, 4 * 2, 0, "θg = 7.25°", 2, kLegendText);
  for (int y = 0; y < line_height(2); ++y)
    for (int x = 0; x < text_width("θg = 7.25°", 2) + 8; ++x)
      ASSERT_EQ(image.pixel(x, l.line_y[0] + y), expected.pixel(x, y)) << x << "," << y;
}

// Speeds: the colour bar runs from the colour of 0 to the colour of speed_max, and a disk moving
// at speed_max is filled with the top colour, a disk at rest with the bottom one.
TEST(PilePicture, SpeedColourBarEndsAndDiskFills) {
  World w = row_of_four();
  w.disks.vx[3] = 0.02;  // D, the fastest: speed_max
  w.disks.vy[1] = 0.01;  // B: half of it
  PictureSettings s;
  s.width_px = 600;
  s.colours = PictureColours::speeds;
  const RasterImage image = draw_pile(w, s);
  const LegendLayout l = picture_legend_layout(w, s);
  const PixelBox& bar = l.colour_bar;
  ASSERT_GT(bar.x1 - bar.x0, 50);
  ASSERT_GE(bar.y0, l.top);
  const int mid = (bar.y0 + bar.y1) / 2;
  EXPECT_EQ(image.pixel(bar.x0, mid), speed_colour(0));
  EXPECT_EQ(image.pixel(bar.x1 - 1, mid), speed_colour(1));
  EXPECT_EQ(image.pixel((bar.x0 + bar.x1 - 1) / 2, mid),
            speed_colour(0.5 * ((bar.x0 + bar.x1 - 1) / 2 - bar.x0) * 2 / (bar.x1 - 1 - bar.x0)));
  EXPECT_EQ(speed_colour(0), (Rgb{255, 255, 204}));
  EXPECT_EQ(speed_colour(1), (Rgb{128, 0, 38}));
  EXPECT_EQ(speed_colour(2), speed_colour(1));  // clamped
  const double m = 0.02 * 12e-3, scale = 600 / (12e-3 + 2 * m), top = 2e-3;
  auto at = [&](double x, double y) {
    return image.pixel(static_cast<int>((x + m) * scale), static_cast<int>((top + m - y) * scale));
  };
  EXPECT_EQ(at(9e-3, 1e-3), speed_colour(1));    // D
  EXPECT_EQ(at(3e-3, 1e-3), speed_colour(0));    // A, at rest
  EXPECT_EQ(at(5e-3, 1e-3), speed_colour(0.5));  // B
}

// Forces: the swatches have the chains' colours; the scale bar is k d̄ long (d̄ = 2 mm: 96 px at
// 600 px for 12.48 mm, so k = 1 within a fifth of the width).
TEST(PilePicture, ForceKeyAndScaleBar) {
  PictureSettings s;
  s.width_px = 600;
  const World w = row_of_four();
  const RasterImage image = draw_pile(w, s);
  const LegendLayout l = picture_legend_layout(w, s);
  const Rgb colours[3] = {kStrongChain, kWeakChain, kSlidingChain};
  for (int k = 0; k < 3; ++k) {
    const PixelBox& b = l.swatches[k];
    ASSERT_GT(b.x1, b.x0);
    EXPECT_EQ(image.pixel((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2), colours[k]) << k;
  }
  const double d_px = 2e-3 * 600 / (12e-3 + 2 * 0.02 * 12e-3);
  EXPECT_EQ(l.scale_bar_diameters, 1);
  EXPECT_NEAR(l.scale_bar.x1 - l.scale_bar.x0, d_px, 0.5);
  EXPECT_EQ(image.pixel(l.scale_bar.x0, l.scale_bar.y0), kLegendText);
  EXPECT_EQ(image.pixel(l.scale_bar.x1 - 1, l.scale_bar.y1 - 1), kLegendText);
  EXPECT_EQ(image.pixel(l.scale_bar.x1, l.scale_bar.y0), kPictureBackground);
  EXPECT_LT(l.text_right, l.scale_bar.x0 - text_width("1 d̄", 1));  // no overlap
}

TEST(PilePicture, RejectsNonPositiveWidth) {
  PictureSettings s;
  s.width_px = 0;
  EXPECT_THROW(draw_pile(row_of_four(), s), std::invalid_argument);
}

}  // namespace
}  // namespace unjam

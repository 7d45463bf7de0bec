#include "pile_picture.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>

#include "atomic_file.hpp"
#include "io_test_support.hpp"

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

// Four disks of radius 1 mm in a row on the floor of a 12 mm box; A–B stick, C–D slide (both
// carrying N = ⟨N⟩), B–C open, and D on the bottom wall.
World row_of_four() {
  World w;
  w.box.length = 12e-3;
  for (double x : {3e-3, 5e-3, 7e-3, 9e-3}) w.disks.add({x, 1e-3}, 1e-3, 2600.0);
  w.contacts = {contact(0, 1, 1e-6, ContactStatus::stick), contact(1, 2, 0.0, ContactStatus::open),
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
  EXPECT_EQ(d.height, height);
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
  // Chains are 0.15 d̄ = 0.3 mm ≈ 14 px wide at N = ⟨N⟩: full coverage on their axis.
  EXPECT_EQ(at(4e-3, 1e-3), (Rgb{20, 20, 20}));       // A–B, stick
  EXPECT_EQ(at(8e-3, 1e-3), (Rgb{210, 30, 30}));      // C–D, sliding: critical colour
  EXPECT_EQ(at(9e-3, 0.5e-3), (Rgb{20, 20, 20}));     // D to its foot on the bottom wall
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

TEST(PilePicture, RejectsNonPositiveWidth) {
  PictureSettings s;
  s.width_px = 0;
  EXPECT_THROW(draw_pile(row_of_four(), s), std::invalid_argument);
}

}  // namespace
}  // namespace unjam

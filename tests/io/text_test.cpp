#include "text.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bitmap_font.hpp"

namespace unjam {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{0, 0, 0};

// The rows of a glyph as written in kFont, read here independently of the font's own parser:
// rows[r][c] is '#' where there is ink; missing rows are blank.
std::vector<std::string> rows_of(char32_t code) {
  for (const GlyphRows& g : kFont) {
    if (g.code != code) continue;
    std::vector<std::string> rows;
    std::string text(g.rows);
    for (std::size_t at = 0; at <= text.size(); at += 6) rows.push_back(text.substr(at, 5));
    rows.resize(kGlyphRows, ".....");
    return rows;
  }
  ADD_FAILURE() << "no glyph for U+" << std::hex << static_cast<std::uint32_t>(code);
  return {};
}

// Every font pixel of every glyph of a string, at scale 2, is a 2 × 2 block of ink or of
// background as the glyph's rows say, glyphs 6 font pixels apart, cells 2 rows under the top.
TEST(Text, GlyphsOfAStringMatchTheirBitmaps) {
  RasterImage image(200, 40, kWhite);
  const int x = 3, y = 5, s = 2;
  const std::u32string codes = U"θg=1.5°Ay";
  const int right = draw_text(image, x, y, "θg=1.5°Ay", s, kInk);
  EXPECT_EQ(right, x + text_width("θg=1.5°Ay", s));
  for (std::size_t k = 0; k < codes.size(); ++k) {
    const std::vector<std::string> rows = rows_of(codes[k]);
    for (int r = 0; r < kGlyphRows; ++r)
      for (int c = 0; c < 6; ++c)  // the 6th column is the spacing: always background
        for (int dy = 0; dy < s; ++dy)
          for (int dx = 0; dx < s; ++dx) {
            const bool ink = c < 5 && rows[r][c] == '#';
            const int px = x + (static_cast<int>(k) * 6 + c) * s + dx;
            const int py = y + (kTextTopRows + r) * s + dy;
            if (px >= right) continue;
            EXPECT_EQ(image.pixel(px, py), ink ? kInk : kWhite)
                << "glyph " << k << " row " << r << " column " << c;
          }
  }
  // Nothing above the cells (no macron) or past the end.
  for (int px = 0; px < 200; ++px)
    for (int py = 0; py < y + kTextTopRows * s; ++py) ASSERT_EQ(image.pixel(px, py), kWhite);
  for (int px = right; px < 200; ++px)
    for (int py = 0; py < 40; ++py) ASSERT_EQ(image.pixel(px, py), kWhite);
}

TEST(Text, WidthAndHeightFollowTheCell) {
  EXPECT_EQ(text_width("", 3), 0);
  EXPECT_EQ(text_width("abc", 2), (3 * 6 - 1) * 2);
  EXPECT_EQ(text_width("d\u0304", 1), 5);  // the macron takes no room
  EXPECT_EQ(line_height(3), 33);
}

// d̄: the bar is the 5 font pixels of the row just above the macron's gap, over the d.
TEST(Text, CombiningMacronDrawsABarOverThePreviousGlyph) {
  RasterImage image(40, 30, kWhite);
  draw_text(image, 2, 1, "d\u0304", 1, kInk);
  for (int c = 0; c < 5; ++c) EXPECT_EQ(image.pixel(2 + c, 1), kInk) << c;
  EXPECT_EQ(image.pixel(7, 1), kWhite);
  for (int c = 0; c < 7; ++c) EXPECT_EQ(image.pixel(1 + c, 2), kWhite) << c;  // the gap row
}

TEST(Text, UnknownAndMalformedCodePointsAreQuestionMarks) {
  EXPECT_EQ(decode_utf8("a\xC3(θ"), (std::vector<char32_t>{U'a', 0xFFFD, U'(', U'θ'}));
  RasterImage unknown(20, 12, kWhite), question(20, 12, kWhite);
  draw_text(unknown, 0, 0, "\u2603", 1, kInk);  // a snowman: not in the font
  draw_text(question, 0, 0, "?", 1, kInk);
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 12; ++y) ASSERT_EQ(unknown.pixel(x, y), question.pixel(x, y));
}

TEST(Text, ClippedAtTheImageEdges) {
  RasterImage image(8, 8, kWhite);
  EXPECT_NO_THROW(draw_text(image, -7, -3, "WWW", 2, kInk));
  EXPECT_NO_THROW(draw_text(image, 5, 6, "g", 3, kInk));
}

}  // namespace
}  // namespace unjam

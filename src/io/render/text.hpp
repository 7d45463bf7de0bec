// Text on a RasterImage with the bitmap font (bitmap_font.hpp), each font pixel drawn as a
// `scale` × `scale` block of pixels, unblended (the glyphs are crisp at any integer scale).
//
// A line of text occupies a box `text_width` wide and `line_height` high whose top-left corner
// is the (x, y) given to draw_text: 2 font rows for the macron above the glyphs, then the 9-row
// cell (7 rows above the baseline, 2 for descenders). A glyph advances 6 font pixels (5 + 1
// of spacing); the combining macron advances none and draws a bar over the glyph before it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "raster_image.hpp"

namespace unjam {

inline constexpr int kTextTopRows = 2;  // font rows above the glyph cells (the macron's)

// The code points of UTF-8 text; a malformed sequence gives U+FFFD (drawn as '?').
std::vector<char32_t> decode_utf8(std::string_view text);

int text_width(std::string_view text, int scale);  // [px]
int line_height(int scale);                        // [px]: (2 + 9) × scale

// Draws `text` with its box's top-left corner at pixel (x, y), clipped to the image; a code point
// the font lacks is drawn as '?'. Returns the x just past the text.
int draw_text(RasterImage& image, int x, int y, std::string_view text, int scale, Rgb colour);

}  // namespace unjam

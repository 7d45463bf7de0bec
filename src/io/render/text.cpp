#include "text.hpp"

#include "bitmap_font.hpp"

namespace unjam {
namespace {

constexpr int kAdvance = kGlyphWidth + 1;  // [font pixels]
constexpr char32_t kReplacement = 0xFFFD;

// The length of the UTF-8 sequence that `lead` begins (0 for a byte that begins none), and the
// bits it contributes.
int sequence_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead & 0xE0) == 0xC0) return 2;
  if ((lead & 0xF0) == 0xE0) return 3;
  if ((lead & 0xF8) == 0xF0) return 4;
  return 0;
}

const Glyph& glyph_or_question_mark(char32_t code) {
  static constexpr const Glyph* question = find_glyph(U'?');
  const Glyph* g = find_glyph(code);
  return g ? *g : *question;
}

}  // namespace

std::vector<char32_t> decode_utf8(std::string_view text) {
  std::vector<char32_t> codes;
  for (std::size_t k = 0; k < text.size();) {
    const auto lead = static_cast<unsigned char>(text[k]);
    const int n = sequence_length(lead);
    bool valid = n > 0 && k + n <= text.size();
    char32_t code = n == 1 ? lead : n == 2 ? lead & 0x1F : n == 3 ? lead & 0x0F : lead & 0x07;
    for (int j = 1; valid && j < n; ++j) {
      const auto next = static_cast<unsigned char>(text[k + j]);
      valid = (next & 0xC0) == 0x80;
      code = code << 6 | (next & 0x3F);
    }
    codes.push_back(valid ? code : kReplacement);
    k += valid ? n : 1;
  }
  return codes;
}

int text_width(std::string_view text, int scale) {
  int glyphs = 0;
  for (char32_t c : decode_utf8(text)) glyphs += c != kCombiningMacron;
  return glyphs == 0 ? 0 : (glyphs * kAdvance - 1) * scale;
}

int line_height(int scale) {
  return (kTextTopRows + kGlyphRows) * scale;
}

int draw_text(RasterImage& image, int x, int y, std::string_view text, int scale, Rgb colour) {
  const int cell_top = y + kTextTopRows * scale;
  int pen = x;
  for (char32_t c : decode_utf8(text)) {
    if (c == kCombiningMacron) {  // over the previous glyph, one font row above its cell
      const int left = pen - kAdvance * scale;
      image.fill_rect(left, cell_top - 2 * scale, left + kGlyphWidth * scale, cell_top - scale,
                      colour);
      continue;
    }
    const Glyph& g = glyph_or_question_mark(c);
    for (int row = 0; row < kGlyphRows; ++row)
      for (int column = 0; column < kGlyphWidth; ++column)
        if (g.ink(column, row))
          image.fill_rect(pen + column * scale, cell_top + row * scale, pen + (column + 1) * scale,
                          cell_top + (row + 1) * scale, colour);
    pen += kAdvance * scale;
  }
  return pen - (pen > x ? scale : 0);
}

}  // namespace unjam

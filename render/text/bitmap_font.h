// A 5x7 bitmap font for backends that have no text of their own (the OSMesa
// image): printable ASCII; other characters draw as '?'.
#pragma once

#include <string>
#include <vector>

namespace gengrasp::render {

inline constexpr int kGlyphWidth = 5;    // font units
inline constexpr int kGlyphHeight = 7;   // font units above the baseline (capital letters fill it)
inline constexpr int kGlyphDescent = 2;  // font units below it (g, j, p, q, y)
inline constexpr int kGlyphAdvance = 6;  // font units from one character to the next

// True when the font pixel (col from the left, row from the top; rows kGlyphHeight and on are
// below the baseline) of `c` is set.
bool glyph_pixel(char c, int col, int row);

// One lit font pixel of a laid-out string: column from the left edge of the
// string, row from its baseline (y up; negative for descenders), both in font units.
struct TextCell {
  int x = 0;
  int y = 0;
};

// The lit pixels of `text` on one line; font units.
std::vector<TextCell> layout_text(const std::string& text);
// Width of `text` in font units (0 for an empty string).
int text_width(const std::string& text);
// Output pixels per font unit for a capital-letter height in pixels (>= 1).
int text_scale(int pixel_height);

}  // namespace gengrasp::render

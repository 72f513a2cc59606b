// A tiny 5×7 bitmap font (digits, capital letters, common punctuation) for
// labels in rendered pictures. Lower-case letters are drawn as capitals;
// characters without a glyph are drawn as '?'.
#ifndef AMLOC_ENGINE_IO_BITMAP_FONT_H_
#define AMLOC_ENGINE_IO_BITMAP_FONT_H_

#include <string>

#include "engine/io/png_image.h"

namespace amloc {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // glyph plus one column of spacing

// Returns the width in pixels of `text` drawn with `scale`× pixels.
int TextWidth(const std::string& text, int scale = 1);

// Draws `text` left to right with its top-left corner at (x, y), each font pixel
// a `scale` × `scale` block.
void DrawText(RgbImage& image, int x, int y, const std::string& text, Rgb color, int scale = 1);

// Draws `text` rotated a quarter turn counter-clockwise (reading bottom to top)
// with its bottom-left corner at (x, y).
void DrawTextVertical(RgbImage& image, int x, int y, const std::string& text, Rgb color,
                      int scale = 1);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_BITMAP_FONT_H_

// GLUT's fonts as tables: bitmap fonts rendered from TrueType fonts and the Hershey stroke
// fonts, both produced at build time by fontgen (src/glut/fontgen).
#pragma once

#include <cstdint>

namespace rastrum::glut {

// One glyph for glBitmap: rows bottom to top, each padded to whole bytes, most significant
// bit leftmost; (x_origin, y_origin) is the baseline's point inside the bitmap.
struct BitmapGlyph {
  std::uint8_t width, height;
  std::int8_t x_origin, y_origin;
  std::uint8_t advance;
  std::uint32_t offset;  // into BitmapFont::bits
};

struct BitmapFont {
  const char* name;
  int height;                 // line spacing in pixels
  const BitmapGlyph* glyphs;  // 256, Latin-1
  const std::uint8_t* bits;
};

struct StrokePoint {
  float x, y;
};

struct Stroke {
  std::uint32_t first_point;
  std::uint32_t point_count;
};

struct StrokeGlyph {
  float advance;
  std::uint32_t first_stroke;
  std::uint32_t stroke_count;
};

struct StrokeFont {
  const char* name;
  float height;               // from the lowest descender to the highest top
  const StrokeGlyph* glyphs;  // 128, ASCII
  const Stroke* strokes;
  const StrokePoint* points;
};

extern const BitmapFont kBitmap8By13, kBitmap9By15, kBitmapTimesRoman10, kBitmapTimesRoman24,
    kBitmapHelvetica10, kBitmapHelvetica12, kBitmapHelvetica18;
extern const StrokeFont kStrokeRoman, kStrokeMonoRoman;

}  // namespace rastrum::glut

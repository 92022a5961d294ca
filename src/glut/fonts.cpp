// GLUT's bitmap fonts (drawn with glBitmap at the raster position) and stroke fonts
// (line strips in the modelview's units, advancing with glTranslatef).
#include <GL/freeglut.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "glut/font_data_p.hpp"

using rastrum::glut::BitmapFont;
using rastrum::glut::StrokeFont;

extern "C" {
// The font handles are the addresses of these objects; their contents are never read.
void* glutStrokeRoman = nullptr;
void* glutStrokeMonoRoman = nullptr;
void* glutBitmap9By15 = nullptr;
void* glutBitmap8By13 = nullptr;
void* glutBitmapTimesRoman10 = nullptr;
void* glutBitmapTimesRoman24 = nullptr;
void* glutBitmapHelvetica10 = nullptr;
void* glutBitmapHelvetica12 = nullptr;
void* glutBitmapHelvetica18 = nullptr;
}

namespace {

// Handles are the addresses above, or the small numbers that freeglut's Windows headers
// use for the same fonts.
const BitmapFont* bitmap_font(void* font) {
  using namespace rastrum::glut;
  const auto number = reinterpret_cast<std::uintptr_t>(font);
  if (font == GLUT_BITMAP_8_BY_13 || number == 3) return &kBitmap8By13;
  if (font == GLUT_BITMAP_9_BY_15 || number == 2) return &kBitmap9By15;
  if (font == GLUT_BITMAP_TIMES_ROMAN_10 || number == 4) return &kBitmapTimesRoman10;
  if (font == GLUT_BITMAP_TIMES_ROMAN_24 || number == 5) return &kBitmapTimesRoman24;
  if (font == GLUT_BITMAP_HELVETICA_10 || number == 6) return &kBitmapHelvetica10;
  if (font == GLUT_BITMAP_HELVETICA_12 || number == 7) return &kBitmapHelvetica12;
  if (font == GLUT_BITMAP_HELVETICA_18 || number == 8) return &kBitmapHelvetica18;
  return nullptr;
}

const StrokeFont* stroke_font(void* font) {
  using namespace rastrum::glut;
  const auto number = reinterpret_cast<std::uintptr_t>(font);
  if (font == GLUT_STROKE_ROMAN || number == 0) return &kStrokeRoman;
  if (font == GLUT_STROKE_MONO_ROMAN || number == 1) return &kStrokeMonoRoman;
  return nullptr;
}

// glBitmap reads the glyphs with the default unpacking, whatever the program set.
class DefaultUnpacking {
 public:
  DefaultUnpacking() {
    for (int i = 0; i < kCount; ++i)
      glGetIntegerv(kNames[i], &saved_[i]);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~DefaultUnpacking() {
    for (int i = 0; i < kCount; ++i)
      glPixelStorei(kNames[i], saved_[i]);
  }
  DefaultUnpacking(const DefaultUnpacking&) = delete;
  DefaultUnpacking& operator=(const DefaultUnpacking&) = delete;

 private:
  static constexpr int kCount = 6;
  static constexpr GLenum kNames[kCount] = {GL_UNPACK_SWAP_BYTES,  GL_UNPACK_LSB_FIRST,
                                            GL_UNPACK_ROW_LENGTH,  GL_UNPACK_SKIP_ROWS,
                                            GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT};
  GLint saved_[kCount] = {};
};

void draw_glyph(const BitmapFont& font, int character) {
  if (character < 0 || character > 255) return;
  const auto& glyph = font.glyphs[character];
  glBitmap(glyph.width, glyph.height, GLfloat(glyph.x_origin), GLfloat(glyph.y_origin),
           GLfloat(glyph.advance), 0.0f, font.bits + glyph.offset);
}

void draw_stroke(const StrokeFont& font, int character) {
  if (character < 0 || character > 127) return;
  const auto& glyph = font.glyphs[character];
  for (std::uint32_t s = 0; s < glyph.stroke_count; ++s) {
    const auto& stroke = font.strokes[glyph.first_stroke + s];
    glBegin(GL_LINE_STRIP);
    for (std::uint32_t p = 0; p < stroke.point_count; ++p) {
      const auto& point = font.points[stroke.first_point + p];
      glVertex2f(point.x, point.y);
    }
    glEnd();
  }
  glTranslatef(glyph.advance, 0.0f, 0.0f);
}

float stroke_advance(const StrokeFont& font, int character) {
  return character >= 0 && character < 128 ? font.glyphs[character].advance : 0.0f;
}

}  // namespace

extern "C" {

void glutBitmapCharacter(void* font, int character) {
  const BitmapFont* data = bitmap_font(font);
  if (!data) return;
  DefaultUnpacking unpacking;
  draw_glyph(*data, character);
}

int glutBitmapWidth(void* font, int character) {
  const BitmapFont* data = bitmap_font(font);
  if (!data || character < 0 || character > 255) return 0;
  return data->glyphs[character].advance;
}

// A new line returns to where the string began, one line spacing lower.
void glutBitmapString(void* font, const unsigned char* string) {
  const BitmapFont* data = bitmap_font(font);
  if (!data || !string) return;
  DefaultUnpacking unpacking;
  int line_width = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      glBitmap(0, 0, 0.0f, 0.0f, GLfloat(-line_width), GLfloat(-data->height), nullptr);
      line_width = 0;
    } else {
      draw_glyph(*data, *c);
      line_width += data->glyphs[*c].advance;
    }
  }
}

// The widest line, as freeglut measures strings with new lines.
int glutBitmapLength(void* font, const unsigned char* string) {
  const BitmapFont* data = bitmap_font(font);
  if (!data || !string) return 0;
  int widest = 0, line = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      line = 0;
    } else {
      line += data->glyphs[*c].advance;
      widest = std::max(widest, line);
    }
  }
  return widest;
}

int glutBitmapHeight(void* font) {
  const BitmapFont* data = bitmap_font(font);
  return data ? data->height : 0;
}

void glutStrokeCharacter(void* font, int character) {
  if (const StrokeFont* data = stroke_font(font)) draw_stroke(*data, character);
}

void glutStrokeString(void* font, const unsigned char* string) {
  const StrokeFont* data = stroke_font(font);
  if (!data || !string) return;
  float line_width = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      glTranslatef(-line_width, -data->height, 0.0f);
      line_width = 0;
    } else {
      draw_stroke(*data, *c);
      line_width += stroke_advance(*data, *c);
    }
  }
}

int glutStrokeWidth(void* font, int character) {
  const StrokeFont* data = stroke_font(font);
  return data ? int(std::lround(stroke_advance(*data, character))) : 0;
}

int glutStrokeLength(void* font, const unsigned char* string) {
  const StrokeFont* data = stroke_font(font);
  if (!data || !string) return 0;
  float widest = 0, line = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      line = 0;
    } else {
      line += stroke_advance(*data, *c);
      widest = std::max(widest, line);
    }
  }
  return int(std::lround(widest));
}

GLfloat glutStrokeHeight(void* font) {
  const StrokeFont* data = stroke_font(font);
  return data ? data->height : 0.0f;
}

}  // extern "C"

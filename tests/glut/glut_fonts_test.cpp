// Bitmap fonts against FreeType rendering the same files at the same sizes (advances and
// every glyph's pixels), stroke fonts against the Hershey file read here, and the string
// functions against sums of their characters.
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "glut/glut_fixture.hpp"

namespace rastrum_glut_test {
namespace {

constexpr int kWidth = 200, kHeight = 120;

struct BitmapCase {
  const char* name;
  void* font;
  const char* file;
  int pixels;
  int fixed_advance;
  int fixed_height;
};

std::vector<BitmapCase> bitmap_cases() {
  return {{"8x13", GLUT_BITMAP_8_BY_13, RASTRUM_GLUT_MONO_FONT, 13, 8, 13},
          {"9x15", GLUT_BITMAP_9_BY_15, RASTRUM_GLUT_MONO_FONT, 15, 9, 15},
          {"times 10", GLUT_BITMAP_TIMES_ROMAN_10, RASTRUM_GLUT_SERIF_FONT, 10, 0, 0},
          {"times 24", GLUT_BITMAP_TIMES_ROMAN_24, RASTRUM_GLUT_SERIF_FONT, 24, 0, 0},
          {"helvetica 10", GLUT_BITMAP_HELVETICA_10, RASTRUM_GLUT_SANS_FONT, 10, 0, 0},
          {"helvetica 12", GLUT_BITMAP_HELVETICA_12, RASTRUM_GLUT_SANS_FONT, 12, 0, 0},
          {"helvetica 18", GLUT_BITMAP_HELVETICA_18, RASTRUM_GLUT_SANS_FONT, 18, 0, 0}};
}

class FreeTypeFace {
 public:
  FreeTypeFace(const char* file, int pixels) {
    EXPECT_EQ(FT_Init_FreeType(&library_), 0);
    EXPECT_EQ(FT_New_Face(library_, file, 0, &face_), 0) << file;
    EXPECT_EQ(FT_Set_Pixel_Sizes(face_, 0, FT_UInt(pixels)), 0);
  }
  ~FreeTypeFace() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  FT_GlyphSlot load(int code) {
    EXPECT_EQ(FT_Load_Char(face_, FT_ULong(code), FT_LOAD_RENDER | FT_LOAD_TARGET_MONO), 0);
    return face_->glyph;
  }
  FT_Face face() const { return face_; }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

class Fonts : public GlutTest {
 protected:
  void SetUp() override {
    GlutTest::SetUp();
    init();
    glutInitWindowSize(kWidth, kHeight);
    glutCreateWindow("fonts");
    glViewport(0, 0, kWidth, kHeight);
  }
  // One GL unit per pixel, origin at the bottom left corner.
  void pixel_projection() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kWidth, 0, kHeight, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
  }
  std::set<std::pair<int, int>> lit_pixels() {
    const auto rgba = read_color_buffer(kWidth, kHeight);
    std::set<std::pair<int, int>> lit;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        if (rgba[(std::size_t(y) * kWidth + x) * 4] > 0) lit.insert({x, y});
    return lit;
  }
};

TEST_F(Fonts, BitmapAdvancesAreFreeTypes) {
  for (const auto& c : bitmap_cases()) {
    SCOPED_TRACE(c.name);
    FreeTypeFace face(c.file, c.pixels);
    for (int code = 32; code <= 126; ++code) {
      const FT_GlyphSlot slot = face.load(code);
      const int expected = c.fixed_advance ? c.fixed_advance : int((slot->advance.x + 32) >> 6);
      EXPECT_EQ(glutBitmapWidth(c.font, code), expected) << char(code);
    }
    const int height =
        c.fixed_height ? c.fixed_height : int((face.face()->size->metrics.height + 32) >> 6);
    EXPECT_EQ(glutBitmapHeight(c.font), height);
    EXPECT_EQ(glutBitmapWidth(c.font, 7), 0);  // control characters have no glyph
  }
}

TEST_F(Fonts, BitmapGlyphsArePixelForPixelFreeTypesMonochromeRendering) {
  for (const auto& c : bitmap_cases()) {
    SCOPED_TRACE(c.name);
    FreeTypeFace face(c.file, c.pixels);
    for (int code : {int('A'), int('g'), int('W'), int('@'), int('j'), int('1'), int('%'), 0xE9}) {
      SCOPED_TRACE(code);
      pixel_projection();
      const int x0 = 40, y0 = 40;
      glRasterPos2i(x0, y0);
      glutBitmapCharacter(c.font, code);
      GLfloat raster[4];
      glGetFloatv(GL_CURRENT_RASTER_POSITION, raster);
      EXPECT_NEAR(raster[0], float(x0 + glutBitmapWidth(c.font, code)), 1e-3);
      const FT_GlyphSlot slot = face.load(code);
      std::set<std::pair<int, int>> expected;
      for (int row = 0; row < int(slot->bitmap.rows); ++row)
        for (int col = 0; col < int(slot->bitmap.width); ++col) {
          const unsigned char byte = slot->bitmap.buffer[row * slot->bitmap.pitch + col / 8];
          if (byte & (0x80 >> (col % 8)))
            expected.insert({x0 + slot->bitmap_left + col, y0 + slot->bitmap_top - 1 - row});
        }
      EXPECT_FALSE(expected.empty());
      EXPECT_EQ(lit_pixels(), expected);
    }
  }
}

TEST_F(Fonts, BitmapDrawingLeavesTheUnpackStateAsItWas) {
  pixel_projection();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glRasterPos2i(10, 10);
  glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, 'x');
  GLint alignment = 0, lsb_first = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb_first);
  EXPECT_EQ(alignment, 8);
  EXPECT_EQ(lsb_first, GL_TRUE);
}

TEST_F(Fonts, BitmapStringsAdvanceAndBreakLines) {
  void* font = GLUT_BITMAP_HELVETICA_18;
  const auto* text = reinterpret_cast<const unsigned char*>("Hello");
  int sum = 0;
  for (const char* c = "Hello"; *c; ++c)
    sum += glutBitmapWidth(font, *c);
  EXPECT_EQ(glutBitmapLength(font, text), sum);
  EXPECT_EQ(glutBitmapLength(font, reinterpret_cast<const unsigned char*>("ab\nHello\nc")), sum);
  pixel_projection();
  glRasterPos2i(5, 80);
  glutBitmapString(font, reinterpret_cast<const unsigned char*>("Hello\nab"));
  GLfloat raster[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, raster);
  EXPECT_NEAR(raster[0], float(5 + glutBitmapWidth(font, 'a') + glutBitmapWidth(font, 'b')), 1e-3);
  EXPECT_NEAR(raster[1], float(80 - glutBitmapHeight(font)), 1e-3);
}

// (left, right) bearings of the Hershey glyphs, read from the file.
std::vector<std::pair<int, int>> hershey_bearings() {
  std::ifstream in(RASTRUM_GLUT_STROKE_FONT);
  std::vector<std::pair<int, int>> bearings;
  for (std::string line; std::getline(in, line);) {
    if (line.size() >= 10) bearings.push_back({line[8] - 'R', line[9] - 'R'});
  }
  return bearings;
}

TEST_F(Fonts, StrokeWidthsAreTheHersheyBearingsInGlutUnits) {
  const auto bearings = hershey_bearings();
  ASSERT_GE(bearings.size(), 95u);
  for (int code = 32; code <= 126; ++code) {
    const auto [left, right] = bearings[std::size_t(code - 32)];
    EXPECT_EQ(glutStrokeWidth(GLUT_STROKE_ROMAN, code), std::lround((right - left) * 100.0 / 21))
        << char(code);
    EXPECT_EQ(glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, code), 105) << char(code);
  }
  EXPECT_NEAR(glutStrokeHeight(GLUT_STROKE_ROMAN), 152.38, 0.01);
  EXPECT_NEAR(glutStrokeHeight(GLUT_STROKE_MONO_ROMAN), 152.38, 0.01);
  double sum = 0;
  for (const char* c = "Hello"; *c; ++c) {
    const auto [left, right] = bearings[std::size_t(*c - 32)];
    sum += (right - left) * 100.0 / 21;
  }
  EXPECT_EQ(glutStrokeLength(GLUT_STROKE_ROMAN, reinterpret_cast<const unsigned char*>("Hello")),
            std::lround(sum));
  EXPECT_EQ(
      glutStrokeLength(GLUT_STROKE_MONO_ROMAN, reinterpret_cast<const unsigned char*>("ab\nabc")),
      std::lround(3 * 104.7619));
}

TEST_F(Fonts, StrokeCharactersSitOnTheBaselineAndAdvanceTheModelview) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-20, 180, -60, 60 + 120, -1, 1);  // one unit per pixel in x, 2 units per row
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  glutStrokeCharacter(GLUT_STROKE_ROMAN, 'H');
  GLfloat matrix[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, matrix);
  const auto [left, right] = hershey_bearings()[std::size_t('H' - 32)];
  EXPECT_NEAR(matrix[12], (right - left) * 100.0 / 21, 1e-3);
  // 'H' spans the capital height, 0 to 100 units: rows 30 to 80 here.
  int lowest = kHeight, highest = -1;
  for (const auto& [x, y] : lit_pixels()) {
    lowest = std::min(lowest, y);
    highest = std::max(highest, y);
  }
  EXPECT_NEAR(lowest, 30, 1);
  EXPECT_NEAR(highest, 80, 1);
}

TEST_F(Fonts, UnknownFontsDrawNothing) {
  int not_a_font = 0;
  EXPECT_EQ(glutBitmapWidth(&not_a_font, 'A'), 0);
  EXPECT_EQ(glutStrokeWidth(&not_a_font, 'A'), 0);
  EXPECT_EQ(glutBitmapHeight(&not_a_font), 0);
}

}  // namespace
}  // namespace rastrum_glut_test

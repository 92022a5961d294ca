// The pixel entry points: glWindowPos in every form, the integer forms of glPixelMap and
// glGetPixelMap, glPixelTransferi, and glDrawPixels / glReadPixels / glAccum through the C
// library.
#include <array>
#include <cmath>
#include <vector>

#include "gl_fixture.hpp"

namespace {

using rastrum::glapi_test::CurrentContext;
class PixelEntryPoints : public CurrentContext {};

std::array<float, 4> raster_position() {
  std::array<float, 4> p{};
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p.data());
  return p;
}

TEST_F(PixelEntryPoints, EveryWindowPosVariantSetsTheRasterPosition) {
  glDepthRange(0.25, 0.75);
  const double d[3] = {3, 4, 0.5};
  const float f[3] = {5, 6, 0.5f};
  const GLint i[3] = {7, 8, 1};
  const GLshort s[3] = {9, 10, 0};
  glWindowPos2d(1, 2);
  EXPECT_EQ(raster_position()[0], 1);
  EXPECT_EQ(raster_position()[2], 0.25f);  // z = 0 through the depth range
  glWindowPos2dv(d);
  EXPECT_EQ(raster_position()[1], 4);
  glWindowPos2f(1.5f, 2.5f);
  EXPECT_EQ(raster_position()[0], 1.5f);
  glWindowPos2fv(f);
  EXPECT_EQ(raster_position()[0], 5);
  glWindowPos2i(11, 12);
  EXPECT_EQ(raster_position()[1], 12);
  glWindowPos2iv(i);
  EXPECT_EQ(raster_position()[0], 7);
  glWindowPos2s(13, 14);
  EXPECT_EQ(raster_position()[0], 13);
  glWindowPos2sv(s);
  EXPECT_EQ(raster_position()[1], 10);
  glWindowPos3d(1, 2, 1);
  EXPECT_EQ(raster_position()[2], 0.75f);
  glWindowPos3dv(d);
  EXPECT_EQ(raster_position()[2], 0.5f);
  glWindowPos3f(2, 3, 0);
  EXPECT_EQ(raster_position()[2], 0.25f);
  glWindowPos3fv(f);
  EXPECT_EQ(raster_position()[1], 6);
  glWindowPos3i(4, 5, 1);
  EXPECT_EQ(raster_position()[2], 0.75f);
  glWindowPos3iv(i);
  EXPECT_EQ(raster_position()[0], 7);
  glWindowPos3s(6, 7, 0);
  EXPECT_EQ(raster_position()[0], 6);
  glWindowPos3sv(s);
  EXPECT_EQ(raster_position()[0], 9);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PixelEntryPoints, IntegerPixelMapsScaleColourMapsOnly) {
  const GLuint ui[2] = {0, 4294967295u};
  glPixelMapuiv(GL_PIXEL_MAP_R_TO_R, 2, ui);
  float back[4];  // room for the largest map read back below (3 entries)
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, back);
  EXPECT_EQ(back[0], 0);
  EXPECT_EQ(back[1], 1);
  const GLushort us[4] = {0, 65535, 13107, 3};
  glPixelMapusv(GL_PIXEL_MAP_G_TO_G, 3, us);
  glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, back);
  EXPECT_EQ(back[1], 1);
  GLushort us_back[3];
  glGetPixelMapusv(GL_PIXEL_MAP_G_TO_G, us_back);
  EXPECT_EQ(us_back[2], 13107);
  // Index maps keep the integers.
  glPixelMapusv(GL_PIXEL_MAP_I_TO_I, 4, us);
  GLuint idx[4];
  glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, idx);
  EXPECT_EQ(idx[1], 65535u);
  EXPECT_EQ(idx[3], 3u);
  GLint size = 0;
  glGetIntegerv(GL_PIXEL_MAP_I_TO_I_SIZE, &size);
  EXPECT_EQ(size, 4);
  glPixelTransferi(GL_INDEX_SHIFT, -3);
  glGetIntegerv(GL_INDEX_SHIFT, &size);
  EXPECT_EQ(size, -3);
  const GLuint three[3] = {0, 1, 2};  // an index map's size must be a power of two
  glPixelMapuiv(GL_PIXEL_MAP_I_TO_R, 3, three);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST_F(PixelEntryPoints, DrawReadCopyAndAccumulate) {
  std::vector<unsigned char> img(4 * 3 * 4);
  for (std::size_t k = 0; k < img.size(); ++k)
    img[k] = static_cast<unsigned char>(k * 5);
  glWindowPos2i(2, 3);
  glDrawPixels(4, 3, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glPixelZoom(1, 1);
  glWindowPos2i(10, 3);
  glCopyPixels(2, 3, 4, 3, GL_COLOR);
  std::vector<unsigned char> back(img.size());
  glReadPixels(10, 3, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(img, back);
  glClearAccum(0, 0, 0, 0);
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_ACCUM, 0.5f);
  glAccum(GL_RETURN, 2.0f);
  glReadPixels(2, 3, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(img, back);
  GLint bits = 0;
  glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits);
  EXPECT_EQ(bits, 16);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace

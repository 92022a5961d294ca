// Textures and the stencil state through the GL context: objects, images, parameters,
// queries, errors, display lists and attribute stacks, with GL's pixel formats checked by
// round trips.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "rastrum/gl/context.hpp"
#include "support/splitmix.hpp"

namespace {

using rastrum::gl::Context;
using rastrum::test_support::Rng;

std::unique_ptr<Context> make(int w = 32, int h = 32) {
  auto c = Context::create(w, h);
  EXPECT_TRUE(c.ok());
  return std::move(*c);
}

GLint level_int(Context& c, GLenum target, GLint level, GLenum pname) {
  GLfloat v = -1;
  c.GetTexLevelParameter(target, level, pname, &v);
  return GLint(v);
}

TEST(GlTextures, ObjectsAreNamedBoundAndDeleted) {
  auto c = make();
  GLuint names[3];
  c->GenTextures(3, names);
  EXPECT_NE(names[0], names[1]);
  EXPECT_FALSE(c->IsTexture(names[0]));  // a name only, until bound
  c->BindTexture(GL_TEXTURE_2D, names[0]);
  EXPECT_TRUE(c->IsTexture(names[0]));
  GLint bound = 0;
  c->GetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(GLuint(bound), names[0]);
  c->BindTexture(GL_TEXTURE_1D, names[0]);  // another target's texture
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->DeleteTextures(1, names);
  EXPECT_FALSE(c->IsTexture(names[0]));
  c->GetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 0);  // deleting a bound texture binds the default one
  c->BindTexture(GL_TEXTURE_3D, names[1]);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlTextures, ImageErrorsFollowTheSpecification) {
  auto c = make();
  const GLubyte texel[4] = {1, 2, 3, 4};
  struct Case {
    GLenum target;
    GLint level, internal;
    GLsizei w, h;
    GLint border;
    GLenum format, type, error;
  };
  const Case cases[] = {
      {GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_NO_ERROR},
      {GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {GL_TEXTURE_2D, -1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_2D, 0, 17, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_2D, 0, GL_RGBA, -1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_BITMAP, GL_INVALID_ENUM},
      {GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GL_INVALID_OPERATION},
      {GL_TEXTURE_2D, 0, GL_RGB, 100000, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
  };
  for (const Case& k : cases) {
    c->TexImage(k.target, k.level, k.internal, k.w, k.h, k.border, k.format, k.type, texel);
    EXPECT_EQ(c->GetError(), k.error) << std::hex << k.target << " " << k.internal;
  }
  // A proxy never records a size error: it reports zero sizes instead.
  c->TexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 100000, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level_int(*c, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  c->TexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGB5, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_int(*c, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 64);
  EXPECT_EQ(level_int(*c, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 32);
  EXPECT_EQ(level_int(*c, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_GREEN_SIZE), 6);
  // Inside glBegin/glEnd.
  c->Begin(GL_POINTS);
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

// Every colour format and type, through glTexImage and back through glGetTexImage with
// the same format and type, is the identity for 8-bit-exact values (and for packed types,
// for values their fields hold exactly).
TEST(GlTextures, ImagesRoundTripThroughEveryFormatAndType) {
  auto c = make();
  Rng rng{91};
  const GLenum formats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR};
  const GLenum types[] = {GL_UNSIGNED_BYTE,
                          GL_UNSIGNED_INT_8_8_8_8,
                          GL_UNSIGNED_INT_8_8_8_8_REV,
                          GL_FLOAT,
                          GL_UNSIGNED_SHORT,
                          GL_UNSIGNED_SHORT_5_6_5,
                          GL_UNSIGNED_SHORT_4_4_4_4,
                          GL_UNSIGNED_SHORT_1_5_5_5_REV,
                          GL_UNSIGNED_BYTE_3_3_2};
  int checked = 0;
  for (GLenum format : formats) {
    for (GLenum type : types) {
      const bool packed3 = type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_BYTE_3_3_2;
      const bool packed4 = type == GL_UNSIGNED_SHORT_4_4_4_4 || type == GL_UNSIGNED_INT_8_8_8_8 ||
                           type == GL_UNSIGNED_INT_8_8_8_8_REV ||
                           type == GL_UNSIGNED_SHORT_1_5_5_5_REV;
      const int n = format == GL_RGBA || format == GL_BGRA ? 4 : 3;
      if ((packed3 && n != 3) || (packed4 && n != 4)) continue;
      const int w = 5, h = 3;
      // Texel values that survive 8 bits and the packed fields: multiples of 255 / (2^b - 1).
      int bits = 8;
      if (type == GL_UNSIGNED_SHORT_4_4_4_4) bits = 4;
      if (type == GL_UNSIGNED_BYTE_3_3_2) bits = 2;
      if (type == GL_UNSIGNED_SHORT_1_5_5_5_REV) bits = 1;
      if (type == GL_UNSIGNED_SHORT_5_6_5) bits = 5;
      const int levels = (1 << bits) - 1;
      std::vector<float> values(std::size_t(w * h * n));
      for (float& v : values)
        v = float(rng.below(std::size_t(levels) + 1)) / float(levels);
      // Client bytes in `type` from the values, written with GL's own packing.
      std::vector<unsigned char> bytes(std::size_t(w * h) * 16 + 64, 0);
      {
        auto probe = make(w, h);
        probe->PixelStore(GL_UNPACK_ALIGNMENT, 1);
        probe->PixelStore(GL_PACK_ALIGNMENT, 1);
        probe->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, format, GL_FLOAT, values.data());
        probe->GetTexImage(GL_TEXTURE_2D, 0, format, type, bytes.data());
        ASSERT_EQ(probe->GetError(), GLenum(GL_NO_ERROR));
      }
      c->PixelStore(GL_UNPACK_ALIGNMENT, 1);
      c->PixelStore(GL_PACK_ALIGNMENT, 1);
      c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, format, type, bytes.data());
      std::vector<float> back(values.size(), -1);
      c->GetTexImage(GL_TEXTURE_2D, 0, format, GL_FLOAT, back.data());
      ASSERT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
      for (std::size_t k = 0; k < values.size(); ++k) {
        // Fields of fewer than 8 bits are kept to 8: the value comes back within half of
        // 1/255, plus, for 5-6-5 and 3-3-2, half a step of the wider fields the values
        // (steps of the narrowest field) do not fall on.
        float tolerance = 0.5f / 255.0f + 1e-6f;
        if (type == GL_UNSIGNED_SHORT_5_6_5) tolerance += 0.5f / 63.0f;
        if (type == GL_UNSIGNED_BYTE_3_3_2) tolerance += 0.5f / 7.0f;
        ASSERT_NEAR(back[k], values[k], tolerance)
            << std::hex << format << " " << type << " " << std::dec << k;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

// The unpack modes: row length, skips and alignment select the same texels a direct
// address computation does.
TEST(GlTextures, UnpackModesAddressTheTexelsGLSays) {
  Rng rng{92};
  for (int trial = 0; trial < 300; ++trial) {
    auto c = make();
    const int w = 1 + int(rng.below(7)), h = 1 + int(rng.below(5));
    const int row_length = rng.below(2) ? 0 : w + int(rng.below(4));
    const int skip_pixels = int(rng.below(3)), skip_rows = int(rng.below(3));
    const int alignment = 1 << rng.below(4);
    const int n = 3;  // GL_RGB bytes: rows are padded to the alignment
    const int l = row_length > 0 ? row_length : w;
    const int row_bytes = (n * l + alignment - 1) / alignment * alignment;
    std::vector<GLubyte> data(std::size_t(row_bytes * (h + skip_rows) + 64));
    for (GLubyte& b : data)
      b = GLubyte(rng.next());
    c->PixelStore(GL_UNPACK_ROW_LENGTH, row_length);
    c->PixelStore(GL_UNPACK_SKIP_PIXELS, skip_pixels);
    c->PixelStore(GL_UNPACK_SKIP_ROWS, skip_rows);
    c->PixelStore(GL_UNPACK_ALIGNMENT, alignment);
    c->TexImage(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, data.data());
    std::vector<GLubyte> back(std::size_t(w * h * 4));
    c->PixelStore(GL_PACK_ALIGNMENT, 1);
    c->GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        for (int k = 0; k < 3; ++k) {
          const GLubyte expected =
              data[std::size_t((j + skip_rows) * row_bytes + (i + skip_pixels) * n + k)];
          ASSERT_EQ(back[std::size_t((j * w + i) * 4 + k)], expected) << trial;
        }
  }
}

TEST(GlTextures, ParametersEnvironmentAndGenerationAreQueried) {
  auto c = make();
  c->BindTexture(GL_TEXTURE_2D, 5);
  GLfloat v[4] = {0, 0, 0, 0};
  c->GetTexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, v);
  EXPECT_EQ(GLenum(v[0]), GLenum(GL_NEAREST_MIPMAP_LINEAR));  // GL's initial value
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLfloat(GL_CLAMP_TO_EDGE));
  c->GetTexParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, v);
  EXPECT_EQ(GLenum(v[0]), GLenum(GL_CLAMP_TO_EDGE));
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLfloat(GL_LINEAR_MIPMAP_LINEAR));
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));  // no mipmaps for magnification
  const GLfloat border[4] = {0.25f, 2.0f, -1.0f, 0.5f};
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  c->GetTexParameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, v);
  EXPECT_EQ(v[0], 0.25f);
  EXPECT_EQ(v[1], 1.0f);  // clamped
  EXPECT_EQ(v[2], 0.0f);
  c->TexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLfloat(GL_DECAL));
  c->GetTexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, v);
  EXPECT_EQ(GLenum(v[0]), GLenum(GL_DECAL));
  c->TexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLfloat(GL_COMBINE));
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->TexGen(GL_R, GL_TEXTURE_GEN_MODE, GLdouble(GL_SPHERE_MAP));
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));  // sphere mapping is for s and t
  // The eye plane is stored times the inverse of the modelview in force.
  c->Translate(0, 0, -2);
  const GLdouble plane[4] = {0, 0, 1, 0};
  c->TexGen(GL_S, GL_EYE_PLANE, plane);
  GLdouble got[4];
  c->GetTexGen(GL_S, GL_EYE_PLANE, got);
  EXPECT_EQ(got[2], 1.0);
  EXPECT_EQ(got[3], 2.0);  // z_eye = z_obj - 2: the plane z_obj = 0 is z_eye + 2 = 0
  GLdouble initial[4];
  c->GetTexGen(GL_T, GL_OBJECT_PLANE, initial);
  EXPECT_EQ(initial[1], 1.0);
}

TEST(GlTextures, DisplayListsKeepTheImageOfCompileTime) {
  auto c = make(4, 4);
  GLubyte red[4] = {255, 0, 0, 255};
  const GLuint list = c->GenLists(1);
  c->NewList(list, GL_COMPILE);
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
  c->EndList();
  EXPECT_EQ(level_int(*c, GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);  // compiled, not run
  red[0] = 0;                                                       // the list copied the image
  c->CallList(list);
  GLubyte back[4];
  c->GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  EXPECT_EQ(back[0], 255);
}

TEST(GlTextures, AttributeStackRestoresBindingsAndEnvironment) {
  auto c = make();
  c->BindTexture(GL_TEXTURE_2D, 3);
  c->TexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLfloat(GL_REPLACE));
  c->Enable(GL_TEXTURE_2D);
  c->PushAttrib(GL_TEXTURE_BIT);
  c->BindTexture(GL_TEXTURE_2D, 4);
  c->TexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLfloat(GL_ADD));
  c->Disable(GL_TEXTURE_2D);
  c->PopAttrib();
  GLint bound = 0;
  c->GetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 3);
  GLfloat mode = 0;
  c->GetTexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(GLenum(mode), GLenum(GL_REPLACE));
  EXPECT_TRUE(c->IsEnabled(GL_TEXTURE_2D));
  // The bound textures' parameters are part of the group too.
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLfloat(GL_LINEAR));
  c->PushAttrib(GL_TEXTURE_BIT);
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLfloat(GL_NEAREST));
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLfloat(GL_CLAMP));
  c->PopAttrib();
  GLfloat v = 0;
  c->GetTexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_EQ(GLenum(v), GLenum(GL_LINEAR));
  c->GetTexParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &v);
  EXPECT_EQ(GLenum(v), GLenum(GL_REPEAT));
}

// A texture changed after a draw is queued draws that draw with the old texels: the
// draw holds its own reference until it is rasterized.
TEST(GlTextures, ADrawKeepsTheTextureItWasGiven) {
  auto c = make(8, 8);
  ASSERT_TRUE(c->set_threads(2).ok());
  const GLubyte green[4] = {0, 255, 0, 255}, blue[4] = {0, 0, 255, 255};
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, green);
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLfloat(GL_NEAREST));
  c->TexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLfloat(GL_REPLACE));
  c->Enable(GL_TEXTURE_2D);
  c->MatrixMode(GL_PROJECTION);
  c->Ortho(0, 8, 0, 8, -1, 1);
  c->Begin(GL_TRIANGLES);
  c->Vertex(0, 0, 0, 1);
  c->Vertex(8, 0, 0, 1);
  c->Vertex(0, 8, 0, 1);
  c->End();
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
  c->Begin(GL_TRIANGLES);
  c->Vertex(8, 8, 0, 1);
  c->Vertex(0, 8, 0, 1);
  c->Vertex(8, 0, 0, 1);
  c->End();
  const auto& img = c->framebuffer().color();
  EXPECT_EQ(img.at(1, 1).g, 255);
  EXPECT_EQ(img.at(6, 6).b, 255);
}

TEST(GlStencil, StateIsSetQueriedAndRestored) {
  auto c = make();
  GLint v = -1;
  c->GetIntegerv(GL_STENCIL_BITS, &v);
  EXPECT_EQ(v, 8);
  c->StencilFunc(GL_GEQUAL, 300, 0x1F3);
  c->StencilOp(GL_INCR_WRAP, GL_INVERT, GL_REPLACE);
  c->StencilMask(0xF0);
  c->ClearStencil(7);
  c->GetIntegerv(GL_STENCIL_FUNC, &v);
  EXPECT_EQ(GLenum(v), GLenum(GL_GEQUAL));
  c->GetIntegerv(GL_STENCIL_REF, &v);
  EXPECT_EQ(v, 255);  // clamped to the buffer's range
  c->GetIntegerv(GL_STENCIL_VALUE_MASK, &v);
  EXPECT_EQ(v, 0x1F3);
  c->GetIntegerv(GL_STENCIL_FAIL, &v);
  EXPECT_EQ(GLenum(v), GLenum(GL_INCR_WRAP));
  c->GetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &v);
  EXPECT_EQ(GLenum(v), GLenum(GL_INVERT));
  c->GetIntegerv(GL_STENCIL_WRITEMASK, &v);
  EXPECT_EQ(v, 0xF0);
  c->PushAttrib(GL_STENCIL_BUFFER_BIT);
  c->StencilFunc(GL_NEVER, 0, 0);
  c->StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  c->ClearStencil(0);
  c->PopAttrib();
  c->GetIntegerv(GL_STENCIL_FUNC, &v);
  EXPECT_EQ(GLenum(v), GLenum(GL_GEQUAL));
  c->GetIntegerv(GL_STENCIL_CLEAR_VALUE, &v);
  EXPECT_EQ(v, 7);
  c->StencilFunc(GL_LINE, 0, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->StencilOp(GL_KEEP, GL_INCR, 0x1234);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  // glClear writes the stencil through its write mask.
  c->StencilMask(0x0F);
  c->ClearStencil(0xFF);
  c->Clear(GL_STENCIL_BUFFER_BIT);
  EXPECT_EQ(c->framebuffer().stencil_at(3, 3), 0x0F);
}

}  // namespace

// Pixel rectangles and the accumulation buffer: round trips of every format and type,
// zoomed coverage against a brute-force reading of GL 1.3 section 3.6.5, the pixel
// transfer against its formulas, CopyPixels over itself, glAccum against closed forms,
// and the errors.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// The framebuffer's colour at (i, j).
std::array<int, 4> pixel(Context& c, int i, int j) {
  const auto p = c.framebuffer().color().at(i, j);
  return {p.r, p.g, p.b, p.a};
}

void unpack1(Context& c) {
  c.PixelStore(GL_UNPACK_ALIGNMENT, 1);
  c.PixelStore(GL_PACK_ALIGNMENT, 1);
}

// ---- Round trips ------------------------------------------------------------------------

struct Plain {
  GLenum type;
  int bytes;
  std::uint64_t max;  // of an unsigned type: 255 divides it
};

// ReadPixels(DrawPixels(x)) == x for every colour format and unsigned plain type, with
// values the 8-bit framebuffer holds exactly (multiples of max / 255).
TEST(GlPixels, RoundTripsEveryColourFormatAndUnsignedType) {
  const GLenum formats[] = {GL_RGBA, GL_RGB, GL_BGR, GL_BGRA, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
  const int comps[] = {4, 3, 3, 4, 1, 1, 1, 1};
  const Plain types[] = {
      {GL_UNSIGNED_BYTE, 1, 255}, {GL_UNSIGNED_SHORT, 2, 65535}, {GL_UNSIGNED_INT, 4, 4294967295u}};
  Rng rng{7};
  const int w = 13, h = 9;
  for (int f = 0; f < 8; ++f) {
    for (const Plain& t : types) {
      auto c = make();
      unpack1(*c);
      const std::size_t n = std::size_t(w * h * comps[f]);
      std::vector<std::uint8_t> in(n * std::size_t(t.bytes)), out(in.size(), 0xEE);
      std::vector<std::uint64_t> raw(n);
      for (std::size_t k = 0; k < n; ++k) {
        raw[k] = rng.below(256) * (t.max / 255);
        std::memcpy(&in[k * std::size_t(t.bytes)], &raw[k], std::size_t(t.bytes));
      }
      c->WindowPos(2.25f, 3.25f, 0);
      c->DrawPixels(w, h, formats[f], t.type, in.data());
      c->ReadPixels(2, 3, w, h, formats[f], t.type, out.data());
      EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
      if (t.bytes == 4) {
        // Colours travel as floats: 32-bit values come back as float(k / 255) * max.
        for (std::size_t k = 0; k < n; ++k) {
          std::uint32_t got;
          std::memcpy(&got, &out[k * 4], 4);
          const double u = double(float(raw[k] / (t.max / 255)) / 255.0f);
          ASSERT_EQ(got, std::uint32_t(std::llround(u * 4294967295.0)));
        }
      } else {
        EXPECT_EQ(in, out) << "format " << formats[f] << " type " << t.type;
      }
    }
  }
}

TEST(GlPixels, RoundTripsFloatsAndLuminance) {
  auto c = make();
  Rng rng{8};
  const int w = 10, h = 7;
  std::vector<float> rgba(std::size_t(w * h * 4)), back(rgba.size());
  for (float& v : rgba)
    v = float(rng.below(256)) / 255.0f;
  c->WindowPos(0, 0, 0);
  c->DrawPixels(w, h, GL_RGBA, GL_FLOAT, rgba.data());
  c->ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, back.data());
  EXPECT_EQ(rgba, back);
  // Luminance goes to red, green and blue; read back as luminance it is their sum,
  // clamped (GL 1.3 section 4.3.2).
  std::vector<std::uint8_t> la(std::size_t(w * h * 2)), rgb(std::size_t(w * h * 3)),
      l(std::size_t(w * h));
  for (auto& v : la)
    v = std::uint8_t(rng.below(256));
  unpack1(*c);
  c->DrawPixels(w, h, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la.data());
  c->ReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  c->ReadPixels(0, 0, w, h, GL_LUMINANCE, GL_UNSIGNED_BYTE, l.data());
  for (int k = 0; k < w * h; ++k) {
    for (int q = 0; q < 3; ++q)
      ASSERT_EQ(rgb[std::size_t(k * 3 + q)], la[std::size_t(k * 2)]);
    ASSERT_EQ(int(l[std::size_t(k)]), std::min(255, 3 * la[std::size_t(k * 2)]));
    ASSERT_EQ(pixel(*c, k % w, k / w)[3], la[std::size_t(k * 2 + 1)]);
  }
}

// Packed types: every field value of fewer than 8 bits survives the 8-bit framebuffer.
TEST(GlPixels, RoundTripsPackedTypes) {
  struct Packed {
    GLenum type, format;
    int bytes;
  };
  const Packed packed[] = {
      {GL_UNSIGNED_BYTE_3_3_2, GL_RGB, 1},     {GL_UNSIGNED_BYTE_2_3_3_REV, GL_RGB, 1},
      {GL_UNSIGNED_SHORT_5_6_5, GL_RGB, 2},    {GL_UNSIGNED_SHORT_5_6_5_REV, GL_BGR, 2},
      {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA, 2}, {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_BGRA, 2},
      {GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA, 2}, {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_BGRA, 2},
      {GL_UNSIGNED_INT_8_8_8_8, GL_RGBA, 4},   {GL_UNSIGNED_INT_8_8_8_8_REV, GL_BGRA, 4},
  };
  Rng rng{9};
  const int w = 11, h = 5;
  for (const Packed& p : packed) {
    auto c = make();
    unpack1(*c);
    std::vector<std::uint8_t> in(std::size_t(w * h * p.bytes)), out(in.size());
    for (auto& b : in)
      b = std::uint8_t(rng.below(256));
    c->WindowPos(1.5f, 1.5f, 0);
    c->DrawPixels(w, h, p.format, p.type, in.data());
    c->ReadPixels(1, 1, w, h, p.format, p.type, out.data());
    EXPECT_EQ(in, out) << "type " << p.type;
  }
  // 10-bit fields: the 8-bit buffer keeps round(v * 255 / 1023); read back as
  // round(c * 1023 / 255).
  auto c = make();
  std::vector<std::uint32_t> in(std::size_t(w * h)), out(in.size());
  for (auto& v : in)
    v = std::uint32_t(rng.next());
  c->WindowPos(0, 0, 0);
  c->DrawPixels(w, h, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, in.data());
  c->ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, out.data());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const int shifts[] = {22, 12, 2, 0}, bits[] = {10, 10, 10, 2};
    for (int q = 0; q < 4; ++q) {
      const double mx = double((1u << bits[q]) - 1);
      const double v = double((in[k] >> shifts[q]) & ((1u << bits[q]) - 1));
      const double c8 = std::round(v / mx * 255);
      ASSERT_EQ(double((out[k] >> shifts[q]) & ((1u << bits[q]) - 1)), std::round(c8 / 255 * mx));
    }
  }
}

// Signed types read back by the inverse of (2c + 1) / (2^b - 1).
TEST(GlPixels, ReadsSignedTypesByGlsMapping) {
  auto c = make(16, 16);
  Rng rng{10};
  std::vector<std::uint8_t> in(16 * 16 * 4);
  for (auto& v : in)
    v = std::uint8_t(rng.below(256));
  c->WindowPos(0, 0, 0);
  c->DrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, in.data());
  std::vector<std::int8_t> b(in.size());
  std::vector<std::int16_t> s(in.size());
  std::vector<std::int32_t> i32(in.size());
  c->ReadPixels(0, 0, 16, 16, GL_RGBA, GL_BYTE, b.data());
  c->ReadPixels(0, 0, 16, 16, GL_RGBA, GL_SHORT, s.data());
  c->ReadPixels(0, 0, 16, 16, GL_RGBA, GL_INT, i32.data());
  for (std::size_t k = 0; k < in.size(); ++k) {
    // The colour as the float the framebuffer's byte gives.
    const double u = double(float(in[k]) / 255.0f);
    ASSERT_EQ(b[k], std::int8_t(std::round((u * 255 - 1) / 2)));
    ASSERT_EQ(s[k], std::int16_t(std::round((u * 65535 - 1) / 2)));
    ASSERT_EQ(i32[k], std::int32_t(std::round((u * 4294967295.0 - 1) / 2)));
  }
}

TEST(GlPixels, RoundTripsDepthAndStencil) {
  auto c = make();
  Rng rng{11};
  const int w = 12, h = 10;
  std::vector<float> depth(std::size_t(w * h)), back(depth.size());
  for (float& d : depth)
    d = float(double(rng.below(1u << 24)) / 16777215.0);
  c->Enable(GL_DEPTH_TEST);
  c->DepthFunc(GL_ALWAYS);
  c->WindowPos(3, 4, 0);
  c->DrawPixels(w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  c->ReadPixels(3, 4, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, back.data());
  EXPECT_EQ(depth, back);
  std::vector<std::uint16_t> d16(depth.size()), b16(depth.size());
  for (auto& d : d16)
    d = std::uint16_t(rng.below(65536));
  c->DrawPixels(w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, d16.data());
  c->ReadPixels(3, 4, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, b16.data());
  EXPECT_EQ(d16, b16);

  unpack1(*c);
  std::vector<std::uint8_t> st(std::size_t(w * h)), sb(st.size());
  for (auto& v : st)
    v = std::uint8_t(rng.below(256));
  c->DrawPixels(w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st.data());
  c->ReadPixels(3, 4, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sb.data());
  EXPECT_EQ(st, sb);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      ASSERT_EQ(c->framebuffer().stencil_at(3 + i, 4 + j), st[std::size_t(j * w + i)]);
  // GL_BITMAP: one bit a pixel, rows padded to whole bytes, most significant bit first.
  const int bw = 21;
  std::vector<std::uint8_t> bits(std::size_t(3 * h)), bits_back(bits.size());
  for (auto& v : bits)
    v = std::uint8_t(rng.below(256));
  for (int j = 0; j < h; ++j)
    bits[std::size_t(j * 3 + 2)] &= 0xF8;  // the pad bits read back as 0
  c->DrawPixels(bw, h, GL_STENCIL_INDEX, GL_BITMAP, bits.data());
  c->ReadPixels(3, 4, bw, h, GL_STENCIL_INDEX, GL_BITMAP, bits_back.data());
  EXPECT_EQ(bits, bits_back);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < bw; ++i)
      ASSERT_EQ(c->framebuffer().stencil_at(3 + i, 4 + j),
                (bits[std::size_t(j * 3 + i / 8)] >> (7 - i % 8)) & 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlPixels, PixelStoreModesApplyToBothDirections) {
  auto c = make();
  Rng rng{12};
  // A 5 x 4 window of a 9-pixel-wide image, skipping 2 pixels and 1 row, alignment 8.
  std::vector<std::uint8_t> big(8 * 3 * 16 * 2);
  for (auto& v : big)
    v = std::uint8_t(rng.below(256));
  c->PixelStore(GL_UNPACK_ROW_LENGTH, 9);
  c->PixelStore(GL_UNPACK_SKIP_PIXELS, 2);
  c->PixelStore(GL_UNPACK_SKIP_ROWS, 1);
  c->PixelStore(GL_UNPACK_ALIGNMENT, 8);
  c->WindowPos(0, 0, 0);
  c->DrawPixels(5, 4, GL_RGB, GL_UNSIGNED_BYTE, big.data());
  const int row = (9 * 3 + 7) / 8 * 8;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i)
      for (int q = 0; q < 3; ++q)
        ASSERT_EQ(pixel(*c, i, j)[std::size_t(q)],
                  big[std::size_t((j + 1) * row + (i + 2) * 3 + q)]);
  std::vector<std::uint8_t> out(big.size(), 0);
  c->PixelStore(GL_PACK_ROW_LENGTH, 9);
  c->PixelStore(GL_PACK_SKIP_PIXELS, 2);
  c->PixelStore(GL_PACK_SKIP_ROWS, 1);
  c->PixelStore(GL_PACK_ALIGNMENT, 8);
  c->ReadPixels(0, 0, 5, 4, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i)
      for (int q = 0; q < 3; ++q) {
        const std::size_t at = std::size_t((j + 1) * row + (i + 2) * 3 + q);
        ASSERT_EQ(out[at], big[at]);
      }
}

// ---- Zoom --------------------------------------------------------------------------------

// Brute force of section 3.6.5: the image pixels whose zoomed rectangles hold the centre.
TEST(GlPixels, ZoomedCoverageMatchesBruteForce) {
  Rng rng{13};
  const int fw = 40, fh = 36;
  for (int trial = 0; trial < 300; ++trial) {
    auto c = make(fw, fh);
    const int w = 1 + int(rng.below(9)), h = 1 + int(rng.below(9));
    const float zx = float(rng.uniform(-4, 4)), zy = float(rng.uniform(-4, 4));
    const float xr = float(rng.uniform(0, fw)), yr = float(rng.uniform(0, fh));
    std::vector<std::uint8_t> img(std::size_t(w * h * 4));
    for (int k = 0; k < w * h; ++k) {
      img[std::size_t(k * 4)] = std::uint8_t(k + 1);
      img[std::size_t(k * 4 + 1)] = 0;
      img[std::size_t(k * 4 + 2)] = 0;
      img[std::size_t(k * 4 + 3)] = 255;
    }
    c->WindowPos(xr, yr, 0);
    c->PixelZoom(zx, zy);
    c->DrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    for (int y = 0; y < fh; ++y) {
      for (int x = 0; x < fw; ++x) {
        int expect = 0;
        const double cx = x + 0.5, cy = y + 0.5;
        for (int m = 0; m < h; ++m) {
          for (int n = 0; n < w; ++n) {
            const double x0 = xr + double(zx) * n, x1 = xr + double(zx) * (n + 1);
            const double y0 = yr + double(zy) * m, y1 = yr + double(zy) * (m + 1);
            if (cx >= std::min(x0, x1) && cx < std::max(x0, x1) && cy >= std::min(y0, y1) &&
                cy < std::max(y0, y1)) {
              expect = m * w + n + 1;
            }
          }
        }
        ASSERT_EQ(pixel(*c, x, y)[0], expect)
            << "trial " << trial << " at " << x << "," << y << " zoom " << zx << "," << zy;
      }
    }
  }
}

TEST(GlPixels, InvalidRasterPositionDrawsNothing) {
  auto c = make();
  c->RasterPos(5, 0, 0, 1);  // outside the default [-1, 1] volume
  GLboolean valid = 1;
  c->GetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_EQ(valid, 0);
  const std::uint8_t white[4] = {255, 255, 255, 255};
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  c->CopyPixels(0, 0, 4, 4, GL_COLOR);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i)
      ASSERT_EQ(pixel(*c, i, j)[3], 0);
  c->WindowPos(7, 8, 0.5f);
  float pos[4];
  c->GetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_EQ(pos[0], 7);
  EXPECT_EQ(pos[1], 8);
  EXPECT_EQ(pos[2], 0.5f);
  c->GetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_EQ(valid, 1);
}

// ---- The pixel transfer -------------------------------------------------------------------

TEST(GlPixels, ScaleBiasAndColourMapsFollowTheFormulas) {
  Rng rng{14};
  for (int trial = 0; trial < 200; ++trial) {
    auto c = make(8, 8);
    float scale[4], bias[4];
    const GLenum scales[] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE};
    const GLenum biases[] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS};
    for (int q = 0; q < 4; ++q) {
      scale[q] = float(rng.uniform(-1, 3));
      bias[q] = float(rng.uniform(-0.5, 0.5));
      c->PixelTransfer(scales[q], scale[q]);
      c->PixelTransfer(biases[q], bias[q]);
    }
    const bool map = rng.below(2) == 1;
    std::vector<float> table(1 + rng.below(256));
    for (float& v : table)
      v = float(rng.unit());
    if (map) {
      c->PixelTransfer(GL_MAP_COLOR, 1);
      for (GLenum m = GL_PIXEL_MAP_R_TO_R; m <= GL_PIXEL_MAP_A_TO_A; ++m)
        c->PixelMap(m, GLsizei(table.size()), table.data());
    }
    std::vector<float> in(8 * 8 * 4);
    for (float& v : in)
      v = float(rng.unit());
    c->WindowPos(0, 0, 0);
    c->DrawPixels(8, 8, GL_RGBA, GL_FLOAT, in.data());
    for (int k = 0; k < 64; ++k) {
      for (int q = 0; q < 4; ++q) {
        double v = double(in[std::size_t(k * 4 + q)]) * scale[q] + bias[q];
        if (map) v = table[std::size_t(std::lround(std::clamp(v, 0.0, 1.0) * (table.size() - 1)))];
        const int expect = int(std::lround(std::clamp(v, 0.0, 1.0) * 255));
        const int got = pixel(*c, k % 8, k / 8)[std::size_t(q)];
        ASSERT_LE(std::abs(got - expect), 1) << trial;  // float rounding at the halves
      }
    }
  }
}

TEST(GlPixels, TransferAppliesToReadPixelsAndTextures) {
  auto c = make(4, 4);
  c->ClearColor(0.6f, 0.4f, 0.2f, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->PixelTransfer(GL_RED_SCALE, 0.5f);
  c->PixelTransfer(GL_BLUE_BIAS, 0.25f);
  std::uint8_t px[4];
  c->ReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  const int r = int(std::lround(0.6 * 255)), b = int(std::lround(0.2 * 255));
  EXPECT_EQ(px[0], std::lround(r / 255.0 * 0.5 * 255));
  EXPECT_EQ(px[2], std::lround((b / 255.0 + 0.25) * 255));
  const std::uint8_t texel[4] = {200, 100, 50, 255};
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  std::uint8_t got[4];
  c->PixelTransfer(GL_RED_SCALE, 1);
  c->PixelTransfer(GL_BLUE_BIAS, 0);
  c->GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
  EXPECT_EQ(got[0], 100);
  EXPECT_EQ(got[2], std::lround((50 / 255.0 + 0.25) * 255));
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlPixels, ColourIndicesGoThroughTheIndexMaps) {
  auto c = make(16, 16);
  std::vector<float> r(256), g(256), b(256), a(256);
  for (int k = 0; k < 256; ++k) {
    r[std::size_t(k)] = float(k) / 255;
    g[std::size_t(k)] = float(255 - k) / 255;
    b[std::size_t(k)] = float((k * 7) % 256) / 255;
    a[std::size_t(k)] = 1;
  }
  c->PixelMap(GL_PIXEL_MAP_I_TO_R, 256, r.data());
  c->PixelMap(GL_PIXEL_MAP_I_TO_G, 256, g.data());
  c->PixelMap(GL_PIXEL_MAP_I_TO_B, 256, b.data());
  c->PixelMap(GL_PIXEL_MAP_I_TO_A, 256, a.data());
  c->PixelTransfer(GL_INDEX_SHIFT, 1);
  c->PixelTransfer(GL_INDEX_OFFSET, 3);
  std::vector<std::uint16_t> idx(16 * 16);
  Rng rng{15};
  for (auto& v : idx)
    v = std::uint16_t(rng.below(65536));
  c->WindowPos(0, 0, 0);
  c->DrawPixels(16, 16, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx.data());
  for (int k = 0; k < 256; ++k) {
    const int m = ((idx[std::size_t(k)] << 1) + 3) & 255;  // masked by the table's size
    const auto p = pixel(*c, k % 16, k / 16);
    ASSERT_EQ(p[0], m);
    ASSERT_EQ(p[1], 255 - m);
    ASSERT_EQ(p[2], (m * 7) % 256);
  }
  // A negative shift drops bits; GL_MAP_STENCIL maps stencil indices.
  std::vector<float> s(4, 0);
  s = {10, 20, 30, 40};
  c->PixelMap(GL_PIXEL_MAP_S_TO_S, 4, s.data());
  c->PixelTransfer(GL_MAP_STENCIL, 1);
  c->PixelTransfer(GL_INDEX_SHIFT, -2);
  c->PixelTransfer(GL_INDEX_OFFSET, 1);
  const std::uint8_t st[4] = {0, 4, 9, 13};
  c->PixelStore(GL_UNPACK_ALIGNMENT, 1);
  c->DrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(int(c->framebuffer().stencil_at(i, 0)), int(s[std::size_t(((st[i] >> 2) + 1) & 3)]));
}

TEST(GlPixels, PixelMapsAreQueriedInEveryType) {
  auto c = make(4, 4);
  GLint size = 0;
  c->GetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
  EXPECT_EQ(size, 1);
  c->GetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &size);
  EXPECT_EQ(size, 256);
  const float v[3] = {0.25f, 2.0f, -1.0f};  // colour values are clamped to [0, 1]
  c->PixelMap(GL_PIXEL_MAP_G_TO_G, 3, v);
  c->GetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, &size);
  EXPECT_EQ(size, 3);
  float back[3];
  c->GetPixelMap(GL_PIXEL_MAP_G_TO_G, back);
  EXPECT_EQ(back[0], 0.25f);
  EXPECT_EQ(back[1], 1.0f);
  EXPECT_EQ(back[2], 0.0f);
  // Errors: a bad map, a bad size, an index map whose size is no power of two.
  c->PixelMap(GL_PIXEL_MAP_I_TO_R, 3, v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->PixelMap(GL_PIXEL_MAP_R_TO_R, 0, v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->PixelMap(GL_PIXEL_MAP_R_TO_R, 257, v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->PixelMap(GL_TEXTURE_2D, 1, v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->PixelTransfer(GL_TEXTURE_2D, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST(GlPixels, PixelModeBitSavesTransferAndZoomNotMaps) {
  auto c = make(4, 4);
  c->PixelZoom(2, -3);
  c->PixelTransfer(GL_RED_SCALE, 0.5f);
  c->PixelTransfer(GL_MAP_COLOR, 1);
  c->PushAttrib(GL_PIXEL_MODE_BIT);
  c->PixelZoom(1, 1);
  c->PixelTransfer(GL_RED_SCALE, 4);
  c->PixelTransfer(GL_MAP_COLOR, 0);
  const float v[2] = {0.5f, 0.75f};
  c->PixelMap(GL_PIXEL_MAP_R_TO_R, 2, v);
  c->PopAttrib();
  float f[2];
  c->GetFloatv(GL_ZOOM_X, f);
  c->GetFloatv(GL_ZOOM_Y, f + 1);
  EXPECT_EQ(f[0], 2);
  EXPECT_EQ(f[1], -3);
  c->GetFloatv(GL_RED_SCALE, f);
  EXPECT_EQ(f[0], 0.5f);
  GLboolean map = 0;
  c->GetBooleanv(GL_MAP_COLOR, &map);
  EXPECT_EQ(map, 1);
  GLint size = 0;
  c->GetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
  EXPECT_EQ(size, 2);
}

// ---- Per-fragment operations ----------------------------------------------------------------

TEST(GlPixels, DrawnPixelsPassTheFragmentTests) {
  auto c = make(16, 16);
  c->ClearDepth(0.5);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  c->Enable(GL_DEPTH_TEST);
  std::vector<std::uint8_t> img(16 * 16 * 4, 255);
  c->WindowPos(0, 0, 0.75f);  // behind the cleared depth
  c->DrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(pixel(*c, 5, 5)[0], 0);
  c->Enable(GL_SCISSOR_TEST);
  c->Scissor(4, 4, 3, 2);
  c->WindowPos(0, 0, 0.25f);
  c->DrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i)
      ASSERT_EQ(pixel(*c, i, j)[0], (i >= 4 && i < 7 && j >= 4 && j < 6) ? 255 : 0);
  EXPECT_EQ(c->framebuffer().depth_at(5, 5), std::uint32_t(std::lround(0.25 * 16777215)));
  // Blending with the raster position's fragments.
  c->Disable(GL_SCISSOR_TEST);
  c->Disable(GL_DEPTH_TEST);
  c->Enable(GL_BLEND);
  c->BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const std::uint8_t half[4] = {255, 255, 255, 128};
  c->WindowPos(10.5f, 10.5f, 0);
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, half);
  EXPECT_NEAR(pixel(*c, 10, 10)[0], 128, 1);
}

// Texturing takes the raster position's texture coordinates; fog the raster distance.
TEST(GlPixels, DrawnPixelsAreTexturedAndFogged) {
  auto c = make(8, 8);
  const std::uint8_t texels[8] = {255, 0, 0, 255, 0, 0, 255, 255};  // red, then blue
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, float(GL_NEAREST));
  c->TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, float(GL_NEAREST));
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  c->Enable(GL_TEXTURE_2D);
  c->TexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, float(GL_MODULATE));
  const std::uint8_t grey[4] = {128, 128, 128, 255};
  c->TexCoord(0.75f, 0.5f, 0, 1);  // the blue texel
  c->WindowPos(1, 1, 0);
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey);
  const auto p = pixel(*c, 1, 1);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[2], 128);
  c->Disable(GL_TEXTURE_2D);
  // Linear fog from 0 to 2 at the raster distance 1 (a raster position one unit in front
  // of the eye): half the fog colour.
  c->Enable(GL_FOG);
  c->Fog(GL_FOG_MODE, float(GL_LINEAR));
  c->Fog(GL_FOG_START, 0.0f);
  c->Fog(GL_FOG_END, 2.0f);
  const float white[4] = {1, 1, 1, 1};
  c->Fog(GL_FOG_COLOR, white);
  c->MatrixMode(GL_PROJECTION);
  c->Ortho(-1, 1, -1, 1, 0, 2);
  c->RasterPos(0, 0, -1, 1);
  const std::uint8_t black[4] = {0, 0, 0, 255};
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, black);
  EXPECT_NEAR(pixel(*c, 4, 4)[0], 128, 1);
}

// ---- CopyPixels ----------------------------------------------------------------------------

TEST(GlPixels, CopyPixelsOverItselfReadsTheOldPixels) {
  Rng rng{16};
  for (int trial = 0; trial < 50; ++trial) {
    auto c = make(24, 20);
    std::vector<std::uint8_t> img(24 * 20 * 4);
    for (auto& v : img)
      v = std::uint8_t(rng.below(256));
    c->WindowPos(0, 0, 0);
    c->DrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    const int sx = int(rng.below(12)) - 2, sy = int(rng.below(10)) - 2;
    const int w = 1 + int(rng.below(14)), h = 1 + int(rng.below(12));
    const int dx = int(rng.below(10)), dy = int(rng.below(10));
    c->WindowPos(float(dx) + 0.3f, float(dy) + 0.4f, 0);
    c->CopyPixels(sx, sy, w, h, GL_COLOR);
    for (int y = 0; y < 20; ++y) {
      for (int x = 0; x < 24; ++x) {
        const int u = sx + (x - dx), v = sy + (y - dy);
        const bool copied =
            x >= dx && y >= dy && x < dx + w && y < dy + h && u >= 0 && v >= 0 && u < 24 && v < 20;
        const int at = copied ? (v * 24 + u) * 4 : (y * 24 + x) * 4;
        ASSERT_EQ(pixel(*c, x, y)[0], img[std::size_t(at)]) << trial << " " << x << "," << y;
      }
    }
  }
}

TEST(GlPixels, CopyPixelsCopiesDepthAndStencil) {
  auto c = make(8, 8);
  c->Enable(GL_DEPTH_TEST);
  c->DepthFunc(GL_ALWAYS);
  std::vector<float> d(16);
  for (int k = 0; k < 16; ++k)
    d[std::size_t(k)] = float(k) / 16;
  c->WindowPos(0, 0, 0);
  c->DrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  c->PixelTransfer(GL_DEPTH_SCALE, 0.5f);
  c->WindowPos(4, 4, 0);
  c->CopyPixels(0, 0, 4, 4, GL_DEPTH);
  for (int k = 0; k < 16; ++k)
    EXPECT_EQ(c->framebuffer().depth_at(4 + k % 4, 4 + k / 4),
              std::uint32_t(std::lround(k / 32.0 * 16777215)));
  std::uint8_t s[4] = {1, 2, 3, 4};
  c->PixelStore(GL_UNPACK_ALIGNMENT, 1);
  c->WindowPos(0, 0, 0);
  c->DrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  c->PixelTransfer(GL_INDEX_OFFSET, 10);
  c->WindowPos(1, 0, 0);
  c->CopyPixels(0, 0, 4, 1, GL_STENCIL);
  EXPECT_EQ(c->framebuffer().stencil_at(0, 0), 1);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(c->framebuffer().stencil_at(1 + i, 0), s[i] + 10);
}

// ---- Display lists ---------------------------------------------------------------------

TEST(GlPixels, DisplayListsKeepACopyAndTransferWhenRun) {
  auto c = make(8, 8);
  std::uint8_t img[4] = {200, 100, 50, 255};
  const GLuint list = c->GenLists(1);
  c->NewList(list, GL_COMPILE);
  c->WindowPos(2, 3, 0);
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  c->EndList();
  img[0] = 0;
  EXPECT_EQ(pixel(*c, 2, 3)[3], 0);  // compiled, not drawn
  c->PixelTransfer(GL_GREEN_SCALE, 0.5f);
  c->CallList(list);
  const auto p = pixel(*c, 2, 3);
  EXPECT_EQ(p[0], 200);
  EXPECT_EQ(p[1], 50);
  EXPECT_EQ(p[2], 50);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

// ---- Errors and bounds -----------------------------------------------------------------

TEST(GlPixels, BadArgumentsRecordErrors) {
  auto c = make(8, 8);
  std::uint8_t buf[64] = {};
  c->DrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->DrawPixels(1, 1, GL_RGBA, 0x1234, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->DrawPixels(1, 1, GL_RGBA, GL_BITMAP, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->DrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_BITMAP, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->DrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT_4_4_4_4, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->DrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->ReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->ReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->CopyPixels(0, 0, 1, 1, GL_RGBA);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->CopyPixels(0, 0, -1, 1, GL_COLOR);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->Accum(GL_RGBA, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->Begin(GL_POINTS);
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->Begin(GL_POINTS);
  c->Accum(GL_RETURN, 1);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

// A list keeps a copy of the image: one too large to copy records GL_OUT_OF_MEMORY when
// the list runs, without allocating it.
TEST(GlPixels, HugeCompiledImagesAreRefused) {
  auto c = make(8, 8);
  const GLuint list = c->GenLists(1);
  c->NewList(list, GL_COMPILE);
  c->DrawPixels(1 << 20, 1 << 20, GL_RGBA, GL_FLOAT, nullptr);
  c->EndList();
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  c->CallList(list);
  EXPECT_EQ(c->GetError(), GLenum(GL_OUT_OF_MEMORY));
}

TEST(GlPixels, ColourIndexBitmapsGoThroughTheMaps) {
  auto c = make(8, 8);
  const float red[2] = {0.2f, 1}, blue[2] = {1, 0};
  c->PixelMap(GL_PIXEL_MAP_I_TO_R, 2, red);
  c->PixelMap(GL_PIXEL_MAP_I_TO_B, 2, blue);
  const std::uint8_t bits[2] = {0xA0, 0x40};  // rows 10100000 and 01000000
  c->PixelStore(GL_UNPACK_ALIGNMENT, 1);
  c->PixelStore(GL_UNPACK_LSB_FIRST, 0);
  c->WindowPos(0, 0, 0);
  c->DrawPixels(3, 2, GL_COLOR_INDEX, GL_BITMAP, bits);
  const int expect[2][3] = {{1, 0, 1}, {0, 1, 0}};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(pixel(*c, i, j)[0], expect[j][i] ? 255 : 51);
      EXPECT_EQ(pixel(*c, i, j)[2], expect[j][i] ? 0 : 255);
    }
}

// A rectangle far larger than the framebuffer reads and writes only its visible part.
TEST(GlPixels, HugeRectanglesTouchOnlyTheFramebuffer) {
  auto c = make(8, 8);
  const int w = 1 << 20;
  std::vector<std::uint8_t> row(std::size_t(w) * 4, 77);
  c->WindowPos(-float(w) + 3.5f, 2, 0);  // the last 3 pixels cover centres 0.5 .. 2.5
  c->DrawPixels(w, 1, GL_RGBA, GL_UNSIGNED_BYTE, row.data());
  EXPECT_EQ(pixel(*c, 2, 2)[0], 77);
  EXPECT_EQ(pixel(*c, 3, 2)[0], 0);
  std::fill(row.begin(), row.end(), std::uint8_t(5));
  c->ReadPixels(-w + 8, 2, w, 1, GL_RGBA, GL_UNSIGNED_BYTE, row.data());
  EXPECT_EQ(row[std::size_t(w - 8) * 4 - 4], 5);  // window x = -1: untouched
  EXPECT_EQ(row[std::size_t(w - 6) * 4], 77);     // window x = 2
  EXPECT_EQ(row[std::size_t(w - 5) * 4], 0);      // window x = 3
  // A huge zoomed draw is clipped to the framebuffer too.
  const std::uint8_t one[4] = {9, 9, 9, 255};
  c->WindowPos(0, 0, 0);
  c->PixelZoom(1e9f, 1e9f);
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
  EXPECT_EQ(pixel(*c, 7, 7)[0], 9);
  c->PixelZoom(1, 1);
  c->CopyPixels(-(1 << 30), -(1 << 30), 1 << 30, 1 << 30, GL_COLOR);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

// ---- The accumulation buffer ----------------------------------------------------------------

TEST(GlAccum, AveragesFramesAsTheClosedForm) {
  Rng rng{17};
  auto c = make(16, 16);
  GLint bits = 0;
  c->GetIntegerv(GL_ACCUM_RED_BITS, &bits);
  EXPECT_EQ(bits, 16);
  const int frames = 8;
  std::vector<std::vector<std::uint8_t>> img(frames, std::vector<std::uint8_t>(16 * 16 * 4));
  c->ClearAccum(0, 0, 0, 0);
  c->Clear(GL_ACCUM_BUFFER_BIT);
  for (int f = 0; f < frames; ++f) {
    for (auto& v : img[std::size_t(f)])
      v = std::uint8_t(rng.below(256));
    c->WindowPos(0, 0, 0);
    c->DrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img[std::size_t(f)].data());
    c->Accum(f == 0 ? GL_LOAD : GL_ACCUM, 1.0f / frames);
  }
  c->Accum(GL_RETURN, 1);
  for (int k = 0; k < 16 * 16 * 4; ++k) {
    double sum = 0;
    for (int f = 0; f < frames; ++f)
      sum += img[std::size_t(f)][std::size_t(k)] / 255.0 / frames;
    const int got = pixel(*c, (k / 4) % 16, k / 64)[std::size_t(k % 4)];
    // Each 16-bit step truncates, by less than 1/32767: within that of the exact mean,
    // and its rounding away from the halves.
    const double bound = 0.5 + frames * 1.0 / 32767 * 255;
    ASSERT_LE(std::abs(got - sum * 255), bound);
    const double frac = sum * 255 - std::floor(sum * 255);
    if (std::abs(frac - 0.5) > bound - 0.5) {
      ASSERT_EQ(got, int(std::lround(sum * 255)));
    }
  }
}

TEST(GlAccum, OperationsClampMaskAndScissor) {
  auto c = make(8, 8);
  c->ClearColor(0.4f, 0.2f, 0.8f, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->ClearAccum(0.1f, -2, 0.5f, 0.25f);  // clamped to [-1, 1]
  float cv[4];
  c->GetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
  EXPECT_EQ(cv[1], -1);
  c->Clear(GL_ACCUM_BUFFER_BIT);
  c->Accum(GL_ADD, 0.2f);   // (0.3, -0.8, 0.7, 0.45)
  c->Accum(GL_MULT, 2.0f);  // (0.6, -1, 1, 0.9): saturates at 1
  c->ColorMask(1, 1, 1, 0);
  c->Accum(GL_RETURN, 1);
  auto p = pixel(*c, 3, 3);
  EXPECT_NEAR(p[0], 0.6 * 255, 0.6);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(p[3], 255);  // masked
  // GL_ACCUM adds the colour buffer times the value; everything inside the scissor only.
  c->ColorMask(1, 1, 1, 1);
  c->Accum(GL_LOAD, 0.5f);
  c->Enable(GL_SCISSOR_TEST);
  c->Scissor(0, 0, 2, 2);
  c->Accum(GL_ACCUM, 0.25f);
  c->Accum(GL_RETURN, 1.0f);
  c->Disable(GL_SCISSOR_TEST);
  const auto inside = pixel(*c, 1, 1), outside = pixel(*c, 5, 5);
  EXPECT_NEAR(inside[0], 153 * 0.75, 0.6);
  EXPECT_EQ(outside[0], 153);
  // A resize drops the buffer; the next use allocates it at the new size.
  ASSERT_TRUE(c->resize(4, 3).ok());
  c->Accum(GL_LOAD, 1);
  c->Accum(GL_RETURN, 2);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

}  // namespace

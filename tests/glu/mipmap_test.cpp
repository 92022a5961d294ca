// gluScaleImage and the mipmap builders through rastrum's GL, against an independent
// area-average resampler and box-filter chain computed here in exact integers or doubles.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/rastrum.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "support/splitmix.hpp"

namespace {

using rastrum::test_support::Rng;

struct Context {
  RastrumContext* c = rastrumCreateContext(8, 8);
  Context() { rastrumMakeCurrent(c); }
  ~Context() { rastrumDestroyContext(c); }
};

// The mean of the source over each destination pixel's footprint, integrated exactly on
// a grid fine enough for both sizes (lcm of the sizes per axis), in double.
std::vector<double> area_average(const std::vector<double>& in, int wi, int hi, int n, int wo,
                                 int ho) {
  std::vector<double> out(std::size_t(wo * ho * n), 0.0);
  const int gx = std::lcm(wi, wo), gy = std::lcm(hi, ho);
  for (int y = 0; y < gy; ++y)
    for (int x = 0; x < gx; ++x) {
      const int si = x / (gx / wi), sj = y / (gy / hi);
      const int di = x / (gx / wo), dj = y / (gy / ho);
      for (int c = 0; c < n; ++c)
        out[std::size_t((dj * wo + di) * n + c)] += in[std::size_t((sj * wi + si) * n + c)];
    }
  const double cells = double(gx / wo) * double(gy / ho);
  for (double& v : out)
    v /= cells;
  return out;
}

TEST(GluImages, ScaleImageIsTheAreaAverage) {
  Context ctx;
  Rng rng{5};
  for (int trial = 0; trial < 300; ++trial) {
    const int wi = 1 + int(rng.below(12)), hi = 1 + int(rng.below(12));
    const int wo = 1 + int(rng.below(12)), ho = 1 + int(rng.below(12));
    std::vector<GLubyte> in(std::size_t(wi * hi * 3));
    for (GLubyte& b : in)
      b = GLubyte(rng.next());
    std::vector<GLubyte> out(std::size_t(wo * ho * 3) + 16, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    ASSERT_EQ(gluScaleImage(GL_RGB, wi, hi, GL_UNSIGNED_BYTE, in.data(), wo, ho, GL_UNSIGNED_BYTE,
                            out.data()),
              0);
    std::vector<double> src(in.begin(), in.end());
    const std::vector<double> expected = area_average(src, wi, hi, 3, wo, ho);
    for (std::size_t k = 0; k < expected.size(); ++k) {
      // Rounded to the nearest byte (values exactly halfway may go either way).
      ASSERT_LE(std::abs(double(out[k]) - expected[k]), 0.5 + 1e-9)
          << trial << " " << wi << "x" << hi << " -> " << wo << "x" << ho;
    }
  }
  EXPECT_EQ(
      gluScaleImage(GL_RGB, -1, 1, GL_UNSIGNED_BYTE, nullptr, 1, 1, GL_UNSIGNED_BYTE, nullptr),
      GLU_INVALID_VALUE);
  EXPECT_EQ(gluScaleImage(GL_RGB, 1, 1, GL_BITMAP, nullptr, 1, 1, GL_UNSIGNED_BYTE, nullptr),
            GLU_INVALID_ENUM);
  EXPECT_EQ(gluScaleImage(GL_RGBA, 1, 1, GL_UNSIGNED_SHORT_5_6_5, nullptr, 1, 1, GL_UNSIGNED_BYTE,
                          nullptr),
            GLU_INVALID_OPERATION);
}

// Every level gluBuild2DMipmaps uploads is the 2 x 2 (or 2 x 1) mean of the one above,
// rounded half up, down to 1 x 1; sizes that are not powers of two are first rounded to
// one (3 -> 4, 5 -> 4, 6 -> 8).
TEST(GluImages, Build2DMipmapsMakesTheBoxFilteredChain) {
  Context ctx;
  Rng rng{6};
  const auto nearest_power = [](int v) {
    int p = 1;
    while (p * 2 <= v)
      p *= 2;
    return (v & (p >> 1)) != 0 && p > 1 ? p * 2 : p;  // the next bit set rounds up
  };
  EXPECT_EQ(nearest_power(3), 4);
  EXPECT_EQ(nearest_power(5), 4);
  EXPECT_EQ(nearest_power(6), 8);
  for (int trial = 0; trial < 40; ++trial) {
    const int w0 = 1 << rng.below(6), h0 = 1 << rng.below(6);
    std::vector<GLubyte> img(std::size_t(w0 * h0 * 4));
    for (GLubyte& b : img)
      b = GLubyte(rng.next());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    ASSERT_EQ(
        gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, w0, h0, GL_RGBA, GL_UNSIGNED_BYTE, img.data()),
        0);
    std::vector<int> level(img.begin(), img.end());
    int w = w0, h = h0;
    for (int k = 0;; ++k) {
      GLint gw = 0, gh = 0;
      glGetTexLevelParameteriv(GL_TEXTURE_2D, k, GL_TEXTURE_WIDTH, &gw);
      glGetTexLevelParameteriv(GL_TEXTURE_2D, k, GL_TEXTURE_HEIGHT, &gh);
      ASSERT_EQ(gw, w);
      ASSERT_EQ(gh, h);
      std::vector<GLubyte> got(std::size_t(w * h * 4));
      glGetTexImage(GL_TEXTURE_2D, k, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
      for (std::size_t p = 0; p < got.size(); ++p)
        ASSERT_EQ(int(got[p]), level[p]) << "trial " << trial << " level " << k;
      if (w == 1 && h == 1) break;
      const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
      const int fx = w > 1 ? 2 : 1, fy = h > 1 ? 2 : 1;
      std::vector<int> next(std::size_t(nw * nh * 4));
      for (int j = 0; j < nh; ++j)
        for (int i = 0; i < nw; ++i)
          for (int c = 0; c < 4; ++c) {
            int sum = 0;
            for (int y = 0; y < fy; ++y)
              for (int x = 0; x < fx; ++x)
                sum += level[std::size_t(((j * fy + y) * w + i * fx + x) * 4 + c)];
            const int count = fx * fy;
            next[std::size_t((j * nw + i) * 4 + c)] = (2 * sum + count) / (2 * count);
          }
      level = next;
      w = nw;
      h = nh;
    }
  }
  // A 5 x 6 image becomes 4 x 8.
  std::vector<GLubyte> odd(5 * 6 * 3, 100);
  ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 5, 6, GL_RGB, GL_UNSIGNED_BYTE, odd.data()),
            0);
  GLint w = 0, h = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 8);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 0, 6, GL_RGB, GL_UNSIGNED_BYTE, odd.data()),
            GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_1D, GL_RGB, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, odd.data()),
            GLU_INVALID_ENUM);
  // The levels form a complete chain: GL's completeness lets the texture be used.
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace

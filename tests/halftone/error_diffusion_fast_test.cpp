// The grey error diffusion against two oracles: the RGBA path on the grey image expanded to
// r = g = b (bit for bit), and a whole-image reference written from the definition in
// error_diffusion.hpp with GMP integers (floor division, explicit edge checks, nearest level
// by comparing distances to every level).
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/halftone/dither.hpp"
#include "rastrum/halftone/error_diffusion.hpp"
#include "support/splitmix.hpp"

namespace rastrum::halftone {
namespace {

using test_support::Rng;

constexpr int kLevelChoices[] = {2, 3, 4, 16, 256};

// A small grey image of random size: noise, a ramp or a flat grey (with some extremes).
GrayImage random_gray(Rng& rng) {
  const int w = 1 + int(rng.below(13)), h = 1 + int(rng.below(9));
  GrayImage g = *GrayImage::create(w, h);
  const std::size_t style = rng.below(3);
  const auto flat = std::uint8_t(rng.below(256));
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      std::uint8_t v = flat;
      if (style == 0) v = std::uint8_t(rng.next() >> 56);
      if (style == 1) v = std::uint8_t((255 * (i + j)) / (w + h - 1));
      g.at(i, j) = v;
    }
  }
  return g;
}

std::string describe(const DiffusionKernel& k, const DiffusionOptions& o) {
  return std::string(k.name) + " levels " + std::to_string(o.levels) +
         (o.serpentine ? " serpentine" : "") + (o.linear_light ? " linear" : "");
}

// The sRGB transfer function written out here, independently of the colour module.
double decode_srgb(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// The definition, on the whole image at once: tones in units of 2^-16 of a code value,
// errors kept for every pixel (scan coordinates, top row first), shares floor(R C_k / D)
// minus the previous one, shares off the image dropped.
GrayImage reference_diffuse(const GrayImage& in, const DiffusionKernel& kernel,
                            const DiffusionOptions& o) {
  const int w = in.width(), h = in.height();
  auto tone_of = [&](int code) -> mpz_class {
    if (!o.linear_light) return mpz_class(code) * 65536;
    return mpz_class(static_cast<long>(std::llround(decode_srgb(code / 255.0) * 255.0 * 65536.0)));
  };
  std::vector<mpz_class> error(std::size_t(w) * std::size_t(h), 0);
  GrayImage out = in;
  for (int y = 0; y < h; ++y) {
    const bool reversed = o.serpentine && y % 2 == 1;
    for (int n = 0; n < w; ++n) {
      const int x = reversed ? w - 1 - n : n;
      const int j = h - 1 - y;
      const mpz_class wanted = tone_of(in.at(x, j)) + error[std::size_t(y * w + x)];
      int best = 0;
      for (int k = 1; k < o.levels; ++k) {
        const mpz_class d_best = abs(wanted - tone_of(level_value(best, o.levels)));
        const mpz_class d_k = abs(wanted - tone_of(level_value(k, o.levels)));
        if (d_k < d_best) best = k;  // a tie keeps the lower level
      }
      out.at(x, j) = level_value(best, o.levels);
      const mpz_class residual = wanted - tone_of(level_value(best, o.levels));
      mpz_class cumulative = 0, before = 0;
      for (const DiffusionTap& t : kernel.taps) {
        cumulative += t.weight;
        mpz_class upto;
        const mpz_class product = residual * cumulative;
        const mpz_class divisor = kernel.divisor;
        mpz_fdiv_q(upto.get_mpz_t(), product.get_mpz_t(), divisor.get_mpz_t());
        const int xx = x + (reversed ? -t.dx : t.dx), yy = y + t.dy;
        if (xx >= 0 && xx < w && yy < h) error[std::size_t(yy * w + xx)] += upto - before;
        before = upto;
      }
    }
  }
  return out;
}

TEST(GrayErrorDiffusion, MatchesTheRgbaPathOnTheExpandedImage) {
  Rng rng{2024};
  int runs = 0;
  for (const DiffusionKernel& k : diffusion_kernels()) {
    for (int levels : kLevelChoices) {
      for (bool serpentine : {false, true}) {
        for (bool linear : {false, true}) {
          const DiffusionOptions o{levels, serpentine, linear};
          for (int n = 0; n < 30; ++n) {
            const GrayImage input = random_gray(rng);
            GrayImage gray = input;
            Image rgba = to_rgba(input);
            ASSERT_TRUE(error_diffuse(gray, k, o).ok());
            ASSERT_TRUE(error_diffuse(rgba, k, o).ok());
            for (int j = 0; j < input.height(); ++j) {
              for (int i = 0; i < input.width(); ++i) {
                const Rgba8 p = rgba.at(i, j);
                ASSERT_EQ(p.r, gray.at(i, j)) << describe(k, o) << " at " << i << "," << j;
                ASSERT_EQ(p.g, gray.at(i, j)) << describe(k, o);
                ASSERT_EQ(p.b, gray.at(i, j)) << describe(k, o);
                ASSERT_EQ(p.a, 255);
              }
            }
            ++runs;
          }
        }
      }
    }
  }
  RecordProperty("images", runs);
  EXPECT_EQ(runs, 6 * 5 * 2 * 2 * 30);
}

// Three different channels: each one comes out as its own grey diffusion, alpha untouched.
TEST(GrayErrorDiffusion, RgbaChannelsAreDiffusedIndependently) {
  Rng rng{7};
  for (const DiffusionKernel& k : diffusion_kernels()) {
    for (int levels : kLevelChoices) {
      const DiffusionOptions o{levels, levels % 2 == 0, levels == 16};
      for (int n = 0; n < 10; ++n) {
        const int w = 1 + int(rng.below(20)), h = 1 + int(rng.below(12));
        Image rgba = *Image::create(w, h);
        for (Rgba8& p : rgba.pixels()) {
          const std::uint64_t bits = rng.next();
          p = {std::uint8_t(bits), std::uint8_t(bits >> 8), std::uint8_t(bits >> 16),
               std::uint8_t(bits >> 24)};
        }
        const Image input = rgba;
        ASSERT_TRUE(error_diffuse(rgba, k, o).ok());
        for (int c = 0; c < 3; ++c) {
          GrayImage plane = *GrayImage::create(w, h);
          for (int j = 0; j < h; ++j) {
            for (int i = 0; i < w; ++i) {
              const Rgba8 p = input.at(i, j);
              plane.at(i, j) = c == 0 ? p.r : (c == 1 ? p.g : p.b);
            }
          }
          ASSERT_TRUE(error_diffuse(plane, k, o).ok());
          for (int j = 0; j < h; ++j) {
            for (int i = 0; i < w; ++i) {
              const Rgba8 p = rgba.at(i, j);
              ASSERT_EQ(c == 0 ? p.r : (c == 1 ? p.g : p.b), plane.at(i, j)) << describe(k, o);
              ASSERT_EQ(p.a, input.at(i, j).a);
            }
          }
        }
      }
    }
  }
}

TEST(GrayErrorDiffusion, MatchesTheExactWholeImageReference) {
  Rng rng{99};
  for (const DiffusionKernel& k : diffusion_kernels()) {
    for (int levels : kLevelChoices) {
      for (bool serpentine : {false, true}) {
        for (bool linear : {false, true}) {
          const DiffusionOptions o{levels, serpentine, linear};
          for (int n = 0; n < 12; ++n) {
            const GrayImage input = random_gray(rng);
            GrayImage fast = input;
            ASSERT_TRUE(error_diffuse(fast, k, o).ok());
            ASSERT_EQ(fast, reference_diffuse(input, k, o)) << describe(k, o);
          }
        }
      }
    }
  }
}

// Kernels that are not built in take the general path; the reference decides them too.
TEST(GrayErrorDiffusion, CustomKernelsMatchTheReference) {
  Rng rng{5};
  for (int n = 0; n < 400; ++n) {
    std::vector<DiffusionTap> taps;
    const int count = 1 + int(rng.below(8));
    int total = 0;
    for (int t = 0; t < count; ++t) {
      DiffusionTap tap;
      tap.dy = int(rng.below(3));
      tap.dx = tap.dy == 0 ? 1 + int(rng.below(2)) : int(rng.below(5)) - 2;
      tap.weight = int(rng.below(9));
      total += tap.weight;
      taps.push_back(tap);
    }
    const int divisor = std::max(1, total + int(rng.below(3)));
    const DiffusionKernel kernel{"custom", taps, divisor};
    const DiffusionOptions o{kLevelChoices[rng.below(5)], rng.below(2) == 1, rng.below(2) == 1};
    const GrayImage input = random_gray(rng);
    GrayImage fast = input;
    ASSERT_TRUE(error_diffuse(fast, kernel, o).ok());
    ASSERT_EQ(fast, reference_diffuse(input, kernel, o)) << "kernel " << n;
  }
}

// A built-in kernel with one zero-weight tap added is no longer recognised, so it runs
// through the general path: the specialised code must agree with it on larger images.
TEST(GrayErrorDiffusion, SpecialisedKernelsAgreeWithTheGeneralPath) {
  Rng rng{11};
  for (const DiffusionKernel& k : diffusion_kernels()) {
    std::vector<DiffusionTap> taps(k.taps.begin(), k.taps.end());
    taps.push_back({0, 1, 0});
    const DiffusionKernel general{"general copy", taps, k.divisor};
    for (int levels : kLevelChoices) {
      for (bool serpentine : {false, true}) {
        for (bool linear : {false, true}) {
          const DiffusionOptions o{levels, serpentine, linear};
          GrayImage input = *GrayImage::create(97, 41);
          for (std::uint8_t& v : input.pixels())
            v = std::uint8_t(rng.next() >> 56);
          GrayImage fast = input, slow = input;
          ASSERT_TRUE(error_diffuse(fast, k, o).ok());
          ASSERT_TRUE(error_diffuse(slow, general, o).ok());
          ASSERT_EQ(fast, slow) << describe(k, o);
        }
      }
    }
  }
}

TEST(GrayErrorDiffusion, DegenerateImagesAndLevels) {
  for (const DiffusionKernel& k : diffusion_kernels()) {
    // 256 code-value levels: every value is a level already, nothing moves.
    GrayImage ramp = *GrayImage::create(256, 3);
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 256; ++i)
        ramp.at(i, j) = std::uint8_t(i);
    }
    GrayImage same = ramp;
    ASSERT_TRUE(error_diffuse(same, k, {256, true, false}).ok());
    EXPECT_EQ(same, ramp) << k.name;
    // Black and white stay black and white at every level count.
    for (int levels : kLevelChoices) {
      for (std::uint8_t v : {std::uint8_t(0), std::uint8_t(255)}) {
        GrayImage flat = *GrayImage::create(9, 7, v);
        ASSERT_TRUE(error_diffuse(flat, k, {levels, false, levels == 3}).ok());
        EXPECT_EQ(flat, *GrayImage::create(9, 7, v)) << k.name << " " << levels;
      }
    }
    // One pixel, one row, one column.
    GrayImage one = *GrayImage::create(1, 1, 200);
    ASSERT_TRUE(error_diffuse(one, k).ok());
    EXPECT_EQ(one.at(0, 0), 255);
    // Grey 100 on one row or one column: the error that stays in the line (the dy = 0 taps,
    // or the dx = 0 ones) builds up past mid-grey for every kernel, so some pixels turn
    // white, but far fewer than half.
    GrayImage row = *GrayImage::create(64, 1, 100), column = *GrayImage::create(1, 64, 100);
    ASSERT_TRUE(error_diffuse(row, k).ok());
    ASSERT_TRUE(error_diffuse(column, k).ok());
    int row_white = 0, column_white = 0;
    for (int n = 0; n < 64; ++n) {
      row_white += row.at(n, 0) == 255;
      column_white += column.at(0, n) == 255;
    }
    EXPECT_GT(row_white, 0) << k.name;
    EXPECT_LT(row_white, 32) << k.name;
    EXPECT_GT(column_white, 0) << k.name;
    EXPECT_LT(column_white, 32) << k.name;
  }
}

TEST(GrayErrorDiffusion, RefusalsLeaveTheImageAlone) {
  GrayImage image = *GrayImage::create(16, 4, 77);
  const DiffusionTap backwards[] = {{-1, 0, 1}};
  const DiffusionTap heavy[] = {{1, 0, 3}};
  EXPECT_FALSE(error_diffuse(image, {"backwards", backwards, 1}).ok());
  EXPECT_FALSE(error_diffuse(image, {"heavy", heavy, 2}).ok());
  EXPECT_FALSE(error_diffuse(image, diffusion_kernel(KernelId::sierra), {1, false, false}).ok());
  EXPECT_FALSE(error_diffuse(image, diffusion_kernel(KernelId::sierra), {257, false, false}).ok());
  EXPECT_EQ(image, *GrayImage::create(16, 4, 77));
}

// A flat grey keeps its tone at one bit on a large image, in code values and in light.
TEST(GrayErrorDiffusion, FlatGreysKeepTheirTone) {
  for (int v : {1, 37, 128, 200, 254}) {
    GrayImage flat = *GrayImage::create(300, 300, std::uint8_t(v));
    ASSERT_TRUE(error_diffuse(flat, diffusion_kernel(KernelId::floyd_steinberg)).ok());
    long white = 0;
    for (std::uint8_t p : flat.pixels())
      white += p == 255;
    const double mean = 255.0 * double(white) / (300.0 * 300.0);
    EXPECT_NEAR(mean, v, 0.003 * 255) << v;

    GrayImage lit = *GrayImage::create(300, 300, std::uint8_t(v));
    ASSERT_TRUE(error_diffuse(lit, diffusion_kernel(KernelId::floyd_steinberg), {2, true, true}));
    long lit_white = 0;
    for (std::uint8_t p : lit.pixels())
      lit_white += p == 255;
    EXPECT_NEAR(double(lit_white) / (300.0 * 300.0), decode_srgb(v / 255.0), 0.003) << v;
  }
}

}  // namespace
}  // namespace rastrum::halftone

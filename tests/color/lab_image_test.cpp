// The bulk 8-bit sRGB -> float Lab conversion: every one of the 2^24 colours against the
// double-precision path of models.hpp, the same bits for every thread count, vector unit
// and position in the buffer, published reference values, and the refused inputs.
#include "rastrum/color/lab_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "rastrum/color/lab8.hpp"
#include "rastrum/color/models.hpp"
#include "support/splitmix.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::color;

constexpr double kTolerance = 1e-4;

#if defined(__SANITIZE_ADDRESS__)
#define RASTRUM_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RASTRUM_TEST_SANITIZED 1
#endif
#endif
// Under the sanitizers every 7th red code (37 of 256, 2.4 million colours) keeps the run
// short; otherwise all 2^24 colours are checked.
#ifdef RASTRUM_TEST_SANITIZED
constexpr int kRedStep = 7;
#else
constexpr int kRedStep = 1;
#endif

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

std::vector<std::uint8_t> random_rgb(std::size_t pixels, std::uint64_t seed) {
  test_support::Rng rng{seed};
  std::vector<std::uint8_t> rgb(3 * pixels);
  for (std::uint8_t& v : rgb)
    v = static_cast<std::uint8_t>(rng.next() >> 56);
  return rgb;
}

std::vector<float> convert_or_fail(const std::vector<std::uint8_t>& rgb,
                                   const LabConvertOptions& options) {
  std::vector<float> lab(rgb.size());
  const Status s = srgb8_to_lab(rgb, lab, options);
  EXPECT_TRUE(s.ok()) << s.message();
  return lab;
}

// The double path of models.hpp with the decoded codes taken from a table: the same
// doubles that convert(srgb, lab) computes (checked on a sample below), at a fraction of
// the cost, so that all 2^24 colours fit in a few seconds.
struct DoublePath {
  std::array<double, 256> linear{};
  DoublePath() {
    for (int k = 0; k < 256; ++k)
      linear[k] = srgb_decode(k / 255.0);
  }
  Triple lab(int r, int g, int b) const {
    return xyz_to_lab(linear_rgb_to_xyz({linear[r], linear[g], linear[b]}));
  }
};

TEST(ColorLabImage, DoublePathShortcutIsConvert) {
  const DoublePath path;
  test_support::Rng rng{11};
  for (int i = 0; i < 20000; ++i) {
    const int r = int(rng.below(256)), g = int(rng.below(256)), b = int(rng.below(256));
    const auto full = convert(Model::srgb, Model::lab, {r / 255.0, g / 255.0, b / 255.0, 0.0});
    ASSERT_TRUE(full.ok());
    const Triple mine = path.lab(r, g, b);
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(mine[c], (*full)[c]) << r << " " << g << " " << b;
  }
}

// Every colour, one red code at a time (65,536 pixels per call), through the best and the
// baseline vector units: the same bits, and within 1e-4 of the double path.
TEST(ColorLabImage, AllColoursWithinToleranceOfDoublePath) {
  const DoublePath path;
  std::vector<std::uint8_t> rgb(3 * 65536);
  LabConvertOptions best, baseline;
  baseline.simd = LabSimd::baseline;
  std::array<double, 3> worst{};
  std::array<std::array<int, 3>, 3> worst_at{};
  std::size_t checked = 0;
  for (int r = 0; r < 256; r += kRedStep) {
    for (int i = 0; i < 65536; ++i) {
      rgb[3 * i] = std::uint8_t(r);
      rgb[3 * i + 1] = std::uint8_t(i >> 8);
      rgb[3 * i + 2] = std::uint8_t(i & 255);
    }
    const std::vector<float> fast = convert_or_fail(rgb, best);
    ASSERT_TRUE(same_bits(fast, convert_or_fail(rgb, baseline))) << "red " << r;
    for (int i = 0; i < 65536; ++i) {
      const int g = i >> 8, b = i & 255;
      const Triple want = path.lab(r, g, b);
      for (int c = 0; c < 3; ++c) {
        const double err = std::fabs(double(fast[3 * i + c]) - want[c]);
        if (!(err <= worst[c])) {  // NaN counts as the worst
          worst[c] = std::isnan(err) ? INFINITY : err;
          worst_at[c] = {r, g, b};
        }
      }
    }
    checked += 65536;
  }
  const char* names[3] = {"L*", "a*", "b*"};
  const char* properties[3] = {"max_error_L", "max_error_a", "max_error_b"};
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(worst[c], kTolerance)
        << names[c] << " at " << worst_at[c][0] << " " << worst_at[c][1] << " " << worst_at[c][2];
    RecordProperty(properties[c], std::to_string(worst[c]));
  }
  std::printf("checked %zu colours; max |dL| %.3g, |da| %.3g, |db| %.3g\n", checked, worst[0],
              worst[1], worst[2]);
}

TEST(ColorLabImage, PublishedValues) {
  // sRGB primaries and white in CIE Lab (D65), as colour references tabulate them.
  struct Case {
    std::uint8_t r, g, b;
    double l, a, bb;
  };
  const Case cases[] = {{255, 255, 255, 100.0, 0.0, 0.0},
                        {0, 0, 0, 0.0, 0.0, 0.0},
                        {255, 0, 0, 53.24, 80.09, 67.20},
                        {0, 255, 0, 87.73, -86.18, 83.18},
                        {0, 0, 255, 32.30, 79.19, -107.86}};
  for (const Case& c : cases) {
    const std::vector<std::uint8_t> rgb = {c.r, c.g, c.b};
    const std::vector<float> lab = convert_or_fail(rgb, {});
    EXPECT_NEAR(lab[0], c.l, 0.01) << int(c.r) << " " << int(c.g) << " " << int(c.b);
    EXPECT_NEAR(lab[1], c.a, 0.01) << int(c.r) << " " << int(c.g) << " " << int(c.b);
    EXPECT_NEAR(lab[2], c.bb, 0.01) << int(c.r) << " " << int(c.g) << " " << int(c.b);
  }
}

TEST(ColorLabImage, GreysHaveNoChroma) {
  std::vector<std::uint8_t> rgb;
  for (int k = 0; k < 256; ++k)
    rgb.insert(rgb.end(), {std::uint8_t(k), std::uint8_t(k), std::uint8_t(k)});
  const std::vector<float> lab = convert_or_fail(rgb, {});
  float previous = -1;
  for (int k = 0; k < 256; ++k) {
    EXPECT_NEAR(lab[3 * k + 1], 0.0, kTolerance) << k;
    EXPECT_NEAR(lab[3 * k + 2], 0.0, kTolerance) << k;
    EXPECT_GT(lab[3 * k], previous) << k;  // lightness rises with the code
    previous = lab[3 * k];
  }
}

TEST(ColorLabImage, SameBitsForEveryThreadCount) {
  // Odd size: a tail of pixels after the last group of four, and chunks for 7 threads.
  const std::size_t pixels = 7 * 20011 + 3;
  const std::vector<std::uint8_t> rgb = random_rgb(pixels, 5);
  LabConvertOptions options;
  const std::vector<float> one = convert_or_fail(rgb, options);
  for (int threads : {2, 3, 7, 0, 1000}) {
    options.threads = threads;
    EXPECT_TRUE(same_bits(one, convert_or_fail(rgb, options))) << threads << " threads";
    options.simd = LabSimd::baseline;
    EXPECT_TRUE(same_bits(one, convert_or_fail(rgb, options))) << threads << " threads, baseline";
    options.simd = LabSimd::best;
  }
}

TEST(ColorLabImage, SameBitsWhereverThePixelSits) {
  // Each pixel alone (the tail path), and every length up to two groups of eight plus one
  // from every offset within a group.
  const std::vector<std::uint8_t> rgb = random_rgb(4099, 6);
  const std::vector<float> all = convert_or_fail(rgb, {});
  for (std::size_t p = 0; p < 4099; p += 37) {
    const std::vector<std::uint8_t> alone(rgb.begin() + 3 * p, rgb.begin() + 3 * p + 3);
    const std::vector<float> lab = convert_or_fail(alone, {});
    EXPECT_EQ(std::memcmp(lab.data(), all.data() + 3 * p, sizeof(float) * 3), 0) << p;
  }
  for (std::size_t count = 0; count <= 17; ++count) {
    for (std::size_t shift = 0; shift < 8; ++shift) {
      const std::vector<std::uint8_t> part(rgb.begin() + 3 * shift,
                                           rgb.begin() + 3 * (shift + count));
      const std::vector<float> lab = convert_or_fail(part, {});
      const std::vector<float> expected(all.begin() + 3 * shift, all.begin() + 3 * (shift + count));
      EXPECT_TRUE(same_bits(lab, expected)) << count << " pixels from " << shift;
    }
  }
}

TEST(ColorLabImage, ImageOverloadMatchesPackedAndIgnoresAlpha) {
  auto image = Image::create(301, 17);
  ASSERT_TRUE(image.ok());
  test_support::Rng rng{8};
  std::vector<std::uint8_t> rgb;
  for (Rgba8& p : image->pixels()) {
    p = {std::uint8_t(rng.next() >> 56), std::uint8_t(rng.next() >> 56),
         std::uint8_t(rng.next() >> 56), std::uint8_t(rng.next() >> 56)};
    rgb.insert(rgb.end(), {p.r, p.g, p.b});
  }
  const std::vector<float> packed = convert_or_fail(rgb, {});
  for (int threads : {1, 3}) {
    for (LabSimd simd : {LabSimd::best, LabSimd::baseline}) {
      std::vector<float> lab(packed.size());
      ASSERT_TRUE(srgb8_to_lab(*image, lab, {threads, simd}).ok());
      EXPECT_TRUE(same_bits(packed, lab)) << threads << " threads";
    }
  }
  // Alpha never reaches the result.
  for (Rgba8& p : image->pixels())
    p.a = 255 - p.a;
  std::vector<float> lab(packed.size());
  ASSERT_TRUE(srgb8_to_lab(*image, lab).ok());
  EXPECT_TRUE(same_bits(packed, lab));
  // And the image path agrees with lab8.hpp's image_to_lab to well within the tolerance.
  const std::vector<LabPixel> reference = image_to_lab(*image);
  for (std::size_t i = 0; i < reference.size(); ++i) {
    EXPECT_NEAR(lab[3 * i], reference[i].l, kTolerance) << i;
    EXPECT_NEAR(lab[3 * i + 1], reference[i].a, kTolerance) << i;
    EXPECT_NEAR(lab[3 * i + 2], reference[i].b, kTolerance) << i;
  }
}

TEST(ColorLabImage, RefusesMismatchedBuffersAndWritesNothing) {
  const std::vector<std::uint8_t> rgb = random_rgb(10, 9);
  std::vector<float> lab(30, -7.0f);
  auto untouched = [&] {
    return std::all_of(lab.begin(), lab.end(), [](float v) { return v == -7.0f; });
  };
  const std::vector<std::uint8_t> ragged(rgb.begin(), rgb.end() - 1);
  Status s = srgb8_to_lab(ragged, std::span<float>(lab).first(27));
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("29 bytes"), std::string::npos) << s.message();
  s = srgb8_to_lab(rgb, std::span<float>(lab).first(29));
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("29 floats"), std::string::npos) << s.message();
  std::vector<float> longer(33, -7.0f);
  EXPECT_FALSE(srgb8_to_lab(rgb, longer).ok());
  s = srgb8_to_lab(rgb, lab, {-1, LabSimd::best});
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("-1"), std::string::npos) << s.message();
  EXPECT_TRUE(untouched());

  auto image = Image::create(2, 5);
  ASSERT_TRUE(image.ok());
  EXPECT_FALSE(srgb8_to_lab(*image, std::span<float>(lab).first(29)).ok());
  EXPECT_TRUE(untouched());
  EXPECT_TRUE(srgb8_to_lab(*image, lab).ok());
  EXPECT_FALSE(untouched());
}

TEST(ColorLabImage, EmptyInputIsFine) {
  EXPECT_TRUE(srgb8_to_lab(std::span<const std::uint8_t>{}, std::span<float>{}).ok());
  EXPECT_TRUE(srgb8_to_lab(std::span<const std::uint8_t>{}, std::span<float>{}, {8}).ok());
}

TEST(ColorLabImage, NamesTheVectorUnit) {
  const std::string_view best = lab_simd_name(LabSimd::best);
  const std::string_view baseline = lab_simd_name(LabSimd::baseline);
  EXPECT_TRUE(best == "avx2" || best == "sse2" || best == "generic") << best;
  EXPECT_TRUE(baseline == "sse2" || baseline == "generic") << baseline;
}

}  // namespace

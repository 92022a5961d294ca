#include "rastrum/halftone/palette.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "rastrum/color/models.hpp"
#include "support/splitmix.hpp"

namespace rastrum::halftone {
namespace {

using test_support::Rng;

// The metrics from their definitions, for brute-force oracles.
std::int64_t reference_distance(Rgba8 a, Rgba8 b, PaletteMetric metric) {
  static const auto linear = [] {
    std::array<std::int64_t, 256> t{};
    for (int v = 0; v < 256; ++v)
      t[std::size_t(v)] = std::lround(65535.0 * color::srgb_decode(v / 255.0));
    return t;
  }();
  auto coord = [metric](std::uint8_t v) -> std::int64_t {
    return metric == PaletteMetric::srgb ? v : linear[v];
  };
  auto sq = [](std::int64_t v) { return v * v; };
  return sq(coord(a.r) - coord(b.r)) + sq(coord(a.g) - coord(b.g)) + sq(coord(a.b) - coord(b.b));
}

int brute_nearest(Rgba8 c, const std::vector<Rgba8>& palette, PaletteMetric metric) {
  int best = 0;
  for (std::size_t k = 1; k < palette.size(); ++k)
    if (reference_distance(c, palette[k], metric) <
        reference_distance(c, palette[std::size_t(best)], metric))
      best = int(k);
  return best;
}

std::vector<Rgba8> random_palette(Rng& rng, std::size_t n) {
  std::vector<Rgba8> p(n);
  for (Rgba8& c : p)
    c = {std::uint8_t(rng.next()), std::uint8_t(rng.next()), std::uint8_t(rng.next()), 255};
  return p;
}

// A smooth colour field with a little seeded noise: many distinct colours.
Image colour_field(int w, int h, std::uint64_t seed) {
  Rng rng{seed};
  Image img = *Image::create(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      auto v = [&](double base) {
        return std::uint8_t(std::clamp(base + double(rng.below(9)) - 4.0, 0.0, 255.0));
      };
      img.at(i, j) = {v(255.0 * i / w), v(255.0 * j / h), v(128 + 100 * std::sin(0.1 * (i + j))),
                      255};
    }
  }
  return img;
}

// Sum over pixels of the distance to the nearest palette entry, by brute force.
std::int64_t total_error(const Image& img, const std::vector<Rgba8>& palette) {
  std::int64_t total = 0;
  for (Rgba8 p : img.pixels())
    total +=
        reference_distance(p, palette[std::size_t(brute_nearest(p, palette, PaletteMetric::srgb))],
                           PaletteMetric::srgb);
  return total;
}

std::size_t distinct_colours(const std::vector<Rgba8>& palette) {
  std::set<std::uint32_t> s;
  for (Rgba8 c : palette)
    s.insert(std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b);
  return s.size();
}

TEST(PaletteText, ParsesColoursCommentsAndBlankLines) {
  auto p = parse_palette("; a palette\n#000000\n\n  #FFffFF ; white\r\n\t#12345678\n#abcdef");
  ASSERT_TRUE(p.ok()) << p.error().message;
  const std::vector<Rgba8> expected = {
      {0, 0, 0, 255}, {255, 255, 255, 255}, {0x12, 0x34, 0x56, 0x78}, {0xab, 0xcd, 0xef, 255}};
  EXPECT_EQ(*p, expected);
  auto again = parse_palette(format_palette(*p));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, expected);
  EXPECT_EQ(format_palette(expected), "#000000\n#ffffff\n#12345678\n#abcdef\n");
}

TEST(PaletteText, ErrorsNameTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"#000000\nff0000\n", "line 2"}, {"#000000\n\n#12345\n", "line 3"}, {"#00000g\n", "line 1"},
      {"#0000000\n", "line 1"},        {"#000000 #ffffff\n", "line 1"},
  };
  for (auto [text, where] : cases) {
    auto p = parse_palette(text);
    ASSERT_FALSE(p.ok()) << text;
    EXPECT_NE(p.error().message.find(where), std::string::npos) << p.error().message;
  }
  EXPECT_FALSE(parse_palette("").ok());
  EXPECT_FALSE(parse_palette("; only a comment\n\n").ok());
  std::string many;
  for (int k = 0; k < 256; ++k)
    many += "#0000" + std::string(1, "0123456789abcdef"[k / 16]) +
            std::string(1, "0123456789abcdef"[k % 16]) + "\n";
  EXPECT_TRUE(parse_palette(many).ok());
  auto too_many = parse_palette(many + "#ffffff\n");
  ASSERT_FALSE(too_many.ok());
  EXPECT_NE(too_many.error().message.find("line 257"), std::string::npos);
}

TEST(PaletteMatcher, FastPathEqualsBruteForceOverTheWholeCube) {
  Rng rng{11};
  // Eight random colours (sRGB codes), and a grey ramp with repeated entries, whose ties
  // must go to the lowest index, in linear light.
  std::vector<Rgba8> grey;
  for (int k = 0; k < 6; ++k) {
    const auto v = std::uint8_t(k * 51);
    grey.push_back({v, v, v, 255});
    if (k % 2 == 0) grey.push_back({v, v, v, 255});
  }
  const std::pair<std::vector<Rgba8>, PaletteMetric> cases[] = {
      {random_palette(rng, 8), PaletteMetric::srgb},
      {grey, PaletteMetric::linear_light},
  };
  for (const auto& [palette, metric] : cases) {
    auto m = PaletteMatcher::create(palette, metric);
    ASSERT_TRUE(m.ok());
    std::vector<std::int64_t> d(palette.size());
    std::size_t mismatches = 0;
    for (std::uint32_t v = 0; v < (1u << 24); ++v) {
      const Rgba8 c{std::uint8_t(v >> 16), std::uint8_t(v >> 8), std::uint8_t(v), 255};
      const int fast = m->nearest(c);
      // Brute force, inline: the smallest distance, first index among equals.
      int best = 0;
      for (std::size_t k = 0; k < palette.size(); ++k) {
        d[k] = reference_distance(c, palette[k], metric);
        if (d[k] < d[std::size_t(best)]) best = int(k);
      }
      mismatches += fast != best;
    }
    EXPECT_EQ(mismatches, 0u);
  }
}

TEST(PaletteMatcher, FastPathEqualsBruteForceOnLargePalettes) {
  Rng rng{12};
  for (PaletteMetric metric : {PaletteMetric::srgb, PaletteMetric::linear_light}) {
    for (std::size_t n : {1u, 2u, 17u, 100u, 256u}) {
      std::vector<Rgba8> palette = random_palette(rng, n);
      if (n > 2) palette[n - 1] = palette[n / 2];  // a duplicate entry: ties
      auto m = PaletteMatcher::create(palette, metric);
      ASSERT_TRUE(m.ok());
      for (int s = 0; s < 40000; ++s) {
        const Rgba8 c{std::uint8_t(rng.next()), std::uint8_t(rng.next()), std::uint8_t(rng.next()),
                      std::uint8_t(rng.next())};
        const int expected = brute_nearest(c, palette, metric);
        ASSERT_EQ(m->nearest(c), expected) << n;
        ASSERT_EQ(m->nearest_exhaustive(c), expected);
      }
      for (const Rgba8& entry : palette)
        EXPECT_EQ(palette[std::size_t(m->nearest(entry))], entry);
    }
  }
  EXPECT_FALSE(PaletteMatcher::create({}).ok());
  EXPECT_FALSE(PaletteMatcher::create(std::vector<Rgba8>(257)).ok());
}

TEST(ChoosePalette, GivesExactlyKDistinctColours) {
  const Image img = colour_field(96, 64, 3);
  for (int k : {1, 2, 3, 7, 16, 64, 255, 256}) {
    auto p = choose_palette(img, k);
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(p->size(), std::size_t(k));
    EXPECT_EQ(distinct_colours(*p), std::size_t(k));
    EXPECT_TRUE(std::is_sorted(p->begin(), p->end(), [](Rgba8 a, Rgba8 b) {
      return std::tie(a.r, a.g, a.b) < std::tie(b.r, b.g, b.b);
    }));
    for (Rgba8 c : *p)
      EXPECT_EQ(c.a, 255);
  }
}

TEST(ChoosePalette, FewerDistinctColoursComeBackExactly) {
  const std::vector<Rgba8> colours = {
      {200, 10, 10, 255}, {0, 0, 0, 255}, {10, 200, 10, 7}, {0, 0, 1, 255}, {255, 255, 255, 0}};
  Image img = *Image::create(20, 11);
  Rng rng{5};
  for (Rgba8& p : img.pixels())
    p = colours[rng.below(colours.size())];
  for (int k : {5, 6, 256}) {
    auto p = choose_palette(img, k);
    ASSERT_TRUE(p.ok());
    const std::vector<Rgba8> expected = {{0, 0, 0, 255},
                                         {0, 0, 1, 255},
                                         {10, 200, 10, 255},
                                         {200, 10, 10, 255},
                                         {255, 255, 255, 255}};
    EXPECT_EQ(*p, expected);
  }
  auto four = choose_palette(img, 4);
  ASSERT_TRUE(four.ok());
  EXPECT_EQ(distinct_colours(*four), 4u);
  // A one-colour image asked for many colours gives that colour once.
  auto flat = choose_palette(*Image::create(8, 8, {1, 2, 3, 255}), 16);
  ASSERT_TRUE(flat.ok());
  EXPECT_EQ(*flat, (std::vector<Rgba8>{{1, 2, 3, 255}}));
}

TEST(ChoosePalette, KMeansNeverRaisesTheErrorOfMedianCut) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Image img = colour_field(64, 48, seed);
    for (int k : {2, 5, 16, 40}) {
      auto start = choose_palette(img, k, {0, PaletteMetric::srgb});
      auto refined = choose_palette(img, k, {16, PaletteMetric::srgb});
      ASSERT_TRUE(start.ok() && refined.ok());
      const std::int64_t e0 = total_error(img, *start), e1 = total_error(img, *refined);
      EXPECT_LE(e1, e0) << "seed " << seed << " k " << k;
    }
  }
  const Image img = colour_field(64, 48, 9);
  EXPECT_TRUE(choose_palette(img, 8, {4, PaletteMetric::linear_light}).ok());
}

TEST(ChoosePalette, LargeHistogramsFollowTheSameRules) {
  // 81920 distinct colours: past the size where the k-means rounds switch to the grid.
  Image img = *Image::create(320, 256);
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 320; ++i)
      img.at(i, j) = {std::uint8_t(i % 256), std::uint8_t(j), std::uint8_t(i / 256 * 128 + j % 7),
                      255};
  auto start = choose_palette(img, 12, {0, PaletteMetric::srgb});
  auto refined = choose_palette(img, 12, {3, PaletteMetric::srgb});
  ASSERT_TRUE(start.ok() && refined.ok());
  EXPECT_EQ(distinct_colours(*refined), 12u);
  EXPECT_LE(total_error(img, *refined), total_error(img, *start));
  EXPECT_EQ(*refined, *choose_palette(img, 12, {3, PaletteMetric::srgb}));
}

TEST(ChoosePalette, DeterministicAndIndependentOfPixelOrder) {
  const Image img = colour_field(80, 40, 21);
  Image mirrored = img;
  for (int j = 0; j < img.height(); ++j)
    for (int i = 0; i < img.width(); ++i)
      mirrored.at(i, j) = img.at(img.width() - 1 - i, img.height() - 1 - j);
  for (int k : {3, 12, 100}) {
    auto a = choose_palette(img, k);
    auto b = choose_palette(img, k);
    auto c = choose_palette(mirrored, k);
    ASSERT_TRUE(a.ok() && b.ok() && c.ok());
    EXPECT_EQ(*a, *b);
    EXPECT_EQ(*a, *c);
  }
}

TEST(ChoosePalette, RefusesBadArguments) {
  const Image img = colour_field(8, 8, 1);
  EXPECT_FALSE(choose_palette(img, 0).ok());
  EXPECT_FALSE(choose_palette(img, 257).ok());
  EXPECT_FALSE(choose_palette(img, 4, {-1, PaletteMetric::srgb}).ok());
}

TEST(Quantize, NearestEntryForEveryPixel) {
  Rng rng{31};
  const Image img = colour_field(50, 30, 4);
  const std::vector<Rgba8> palette = random_palette(rng, 23);
  for (PaletteMetric metric : {PaletteMetric::srgb, PaletteMetric::linear_light}) {
    auto q = quantize(img, palette, metric);
    ASSERT_TRUE(q.ok());
    for (int j = 0; j < img.height(); ++j)
      for (int i = 0; i < img.width(); ++i)
        ASSERT_EQ(q->at(i, j), brute_nearest(img.at(i, j), palette, metric));
  }
}

TEST(Quantize, TheImagesOwnPaletteIsLossless) {
  Rng rng{8};
  Image img = *Image::create(40, 25);
  const std::vector<Rgba8> colours = random_palette(rng, 200);
  for (Rgba8& p : img.pixels())
    p = colours[rng.below(colours.size())];
  auto palette = choose_palette(img, 256);
  ASSERT_TRUE(palette.ok());
  EXPECT_EQ(palette->size(),
            distinct_colours(std::vector<Rgba8>(img.pixels().begin(), img.pixels().end())));
  auto indices = quantize(img, *palette);
  ASSERT_TRUE(indices.ok());
  auto back = apply_palette(*indices, *palette);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, img);
  // Diffusion has no error to hand on when every colour is in the palette.
  auto diffused = quantize_diffused(img, *palette, diffusion_kernel(KernelId::floyd_steinberg));
  ASSERT_TRUE(diffused.ok());
  EXPECT_EQ(*diffused, *indices);
}

std::array<double, 3> mean_colour(const GrayImage& indices, const std::vector<Rgba8>& palette) {
  std::array<double, 3> sum{};
  for (std::uint8_t k : indices.pixels()) {
    sum[0] += palette[k].r;
    sum[1] += palette[k].g;
    sum[2] += palette[k].b;
  }
  for (double& s : sum)
    s /= double(indices.pixels().size());
  return sum;
}

TEST(QuantizeDiffused, FlatFieldsKeepTheirMeanColour) {
  // The corners of the colour cube: every colour inside is a mix of them.
  std::vector<Rgba8> cube;
  for (int v = 0; v < 8; ++v)
    cube.push_back({std::uint8_t(v & 4 ? 255 : 0), std::uint8_t(v & 2 ? 255 : 0),
                    std::uint8_t(v & 1 ? 255 : 0), 255});
  const Rgba8 fields[] = {{100, 150, 200, 255}, {30, 30, 30, 255}, {250, 5, 128, 255}};
  for (const DiffusionKernel& kernel : diffusion_kernels()) {
    if (kernel.name == "atkinson") continue;  // drops a quarter of the error by design
    for (bool serpentine : {false, true}) {
      for (Rgba8 field : fields) {
        const Image img = *Image::create(128, 128, field);
        auto q = quantize_diffused(img, cube, kernel, {serpentine, PaletteMetric::srgb});
        ASSERT_TRUE(q.ok());
        const auto mean = mean_colour(*q, cube);
        EXPECT_NEAR(mean[0], field.r, 2.5) << kernel.name;
        EXPECT_NEAR(mean[1], field.g, 2.5) << kernel.name;
        EXPECT_NEAR(mean[2], field.b, 2.5) << kernel.name;
      }
    }
  }
  // In linear light the mean of the decoded values is kept instead.
  const Image grey = *Image::create(128, 128, {128, 128, 128, 255});
  auto q = quantize_diffused(grey, cube, diffusion_kernel(KernelId::floyd_steinberg),
                             {false, PaletteMetric::linear_light});
  ASSERT_TRUE(q.ok());
  std::size_t white = 0;
  for (std::uint8_t k : q->pixels())
    white += cube[k].r == 255;
  EXPECT_NEAR(double(white) / double(q->pixels().size()), color::srgb_decode(128 / 255.0), 0.01);
}

TEST(QuantizeDiffused, DeterministicAndRefusesBadKernels) {
  const Image img = colour_field(40, 30, 6);
  auto palette = choose_palette(img, 6);
  ASSERT_TRUE(palette.ok());
  const auto& kernel = diffusion_kernel(KernelId::stucki);
  auto a = quantize_diffused(img, *palette, kernel, {true, PaletteMetric::srgb});
  auto b = quantize_diffused(img, *palette, kernel, {true, PaletteMetric::srgb});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
  const DiffusionTap backwards[] = {{-1, 0, 1}};
  EXPECT_FALSE(quantize_diffused(img, *palette, {"bad", backwards, 1}).ok());
  const DiffusionTap heavy[] = {{1, 0, 3}};
  EXPECT_FALSE(quantize_diffused(img, *palette, {"heavy", heavy, 2}).ok());
  EXPECT_FALSE(quantize_diffused(img, {}, kernel).ok());
}

TEST(QuantizeOrdered, GreyPaletteGivesTheMapsFillFractions) {
  const ThresholdMap bayer = *bayer_matrix(8);
  const std::vector<Rgba8> bw = {{0, 0, 0, 255}, {255, 255, 255, 255}};
  for (int v : {0, 32, 64, 100, 128, 200, 255}) {
    const auto g = std::uint8_t(v);
    const Image img = *Image::create(64, 64, {g, g, g, 255});
    auto q = quantize_ordered(img, bw, bayer);
    ASSERT_TRUE(q.ok());
    double white = 0;
    for (std::uint8_t k : q->pixels())
      white += k;
    EXPECT_NEAR(white / double(q->pixels().size()), v / 255.0, 1.0 / 64 + 1e-9) << v;
  }
  // A 1 x 1 map moves nothing: plain nearest colour.
  const Image img = colour_field(30, 20, 2);
  Rng rng{4};
  const std::vector<Rgba8> palette = random_palette(rng, 9);
  auto ordered = quantize_ordered(img, palette, *bayer_matrix(1));
  ASSERT_TRUE(ordered.ok());
  EXPECT_EQ(*ordered, *quantize(img, palette));
  ThresholdMap broken = bayer;
  broken.rank[0] = broken.rank[1];
  EXPECT_FALSE(quantize_ordered(img, palette, broken).ok());
  EXPECT_FALSE(quantize_ordered(img, palette, ThresholdMap{}).ok());
}

TEST(ApplyPalette, RefusesIndicesPastThePalette) {
  GrayImage indices = *GrayImage::create(3, 2, 1);
  indices.at(2, 1) = 2;
  const std::vector<Rgba8> two = {{0, 0, 0, 255}, {9, 9, 9, 255}};
  auto img = apply_palette(indices, two);
  ASSERT_FALSE(img.ok());
  EXPECT_NE(img.error().message.find("(2, 1)"), std::string::npos);
  indices.at(2, 1) = 0;
  ASSERT_TRUE(apply_palette(indices, two).ok());
  EXPECT_EQ(apply_palette(indices, two)->at(2, 1), two[0]);
}

}  // namespace
}  // namespace rastrum::halftone

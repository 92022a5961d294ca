#include <gtest/gtest.h>
#include <spng.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "rastrum/io/png.hpp"
#include "support/splitmix.hpp"

namespace rastrum {
namespace {

Image random_image(int w, int h, unsigned seed) {
  auto img = Image::create(w, h);
  std::mt19937 rng(seed);
  for (Rgba8& p : img->pixels())
    p = {std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
  return std::move(img).value();
}

TEST(Png, RoundTripIsExact) {
  for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {64, 65}, {300, 2}}) {
    Image img = random_image(w, h, unsigned(w * 31 + h));
    auto bytes = io::encode_png(img);
    ASSERT_TRUE(bytes.ok());
    auto back = io::decode_png(*bytes);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, img);
  }
}

TEST(Png, FileRowsAreFlipped) {
  // Pixel (0, 0) is the bottom-left corner: the first pixel of the file's last row.
  auto img = Image::create(2, 3, {0, 0, 0, 255});
  img->at(0, 0) = {255, 0, 0, 255};
  auto bytes = io::encode_png(*img);
  ASSERT_TRUE(bytes.ok());
  // Decode with libspng directly, independent of the library's reader.
  spng_ctx* ctx = spng_ctx_new(0);
  spng_set_png_buffer(ctx, bytes->data(), bytes->size());
  std::vector<std::uint8_t> raw(2 * 3 * 4);
  ASSERT_EQ(spng_decode_image(ctx, raw.data(), raw.size(), SPNG_FMT_RGBA8, 0), 0);
  spng_ctx_free(ctx);
  const std::size_t last_row = 2 * 2 * 4;
  EXPECT_EQ(raw[last_row + 0], 255);
  EXPECT_EQ(raw[0], 0);
}

TEST(Png, BrokenInputIsAnError) {
  auto bytes = io::encode_png(random_image(8, 8, 1));
  ASSERT_TRUE(bytes.ok());
  std::vector<std::uint8_t> truncated(bytes->begin(), bytes->begin() + bytes->size() / 2);
  EXPECT_FALSE(io::decode_png(truncated).ok());
  std::vector<std::uint8_t> garbage(100, 7);
  EXPECT_FALSE(io::decode_png(garbage).ok());
  EXPECT_FALSE(io::decode_png({}).ok());
}

TEST(Png, AtomicWriteLeavesNoPartialFileBehind) {
  auto dir = std::filesystem::temp_directory_path() / "rastrum_png_test";
  std::filesystem::create_directories(dir);
  auto path = (dir / "out.png").string();
  ASSERT_TRUE(io::write_png(random_image(5, 5, 2), path).ok());
  auto read = io::read_png(path);
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(*read, random_image(5, 5, 2));
  EXPECT_FALSE(io::write_png(*read, (dir / "no-such-dir" / "x.png").string()).ok());
  EXPECT_FALSE(io::read_png((dir / "missing.png").string()).ok());
  std::size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  std::filesystem::remove_all(dir);
}

// The chunk types of a PNG file, in order, read straight from the bytes.
std::vector<std::string> chunk_types(const std::vector<std::uint8_t>& bytes) {
  std::vector<std::string> types;
  std::size_t at = 8;
  while (at + 12 <= bytes.size()) {
    const std::size_t length = std::size_t(bytes[at]) << 24 | std::size_t(bytes[at + 1]) << 16 |
                               std::size_t(bytes[at + 2]) << 8 | bytes[at + 3];
    types.emplace_back(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
    at += 12 + length;
  }
  return types;
}

bool has_chunk(const std::vector<std::uint8_t>& bytes, const std::string& type) {
  for (const std::string& t : chunk_types(bytes))
    if (t == type) return true;
  return false;
}

// A PNG written by libspng directly: `rows` holds the file's rows, top first, in the
// layout of the colour type and depth.
std::vector<std::uint8_t> spng_write(std::uint32_t w, std::uint32_t h, int color_type, int depth,
                                     const std::vector<std::uint8_t>& rows,
                                     const spng_trns* trns = nullptr) {
  spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
  spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr ihdr{};
  ihdr.width = w;
  ihdr.height = h;
  ihdr.bit_depth = std::uint8_t(depth);
  ihdr.color_type = std::uint8_t(color_type);
  EXPECT_EQ(spng_set_ihdr(ctx, &ihdr), 0);
  if (trns) {
    spng_trns copy = *trns;
    EXPECT_EQ(spng_set_trns(ctx, &copy), 0);
  }
  // SPNG_FMT_RAW: the rows as the file stores them (16-bit samples big-endian).
  EXPECT_EQ(spng_encode_image(ctx, rows.data(), rows.size(), SPNG_FMT_RAW, SPNG_ENCODE_FINALIZE),
            0);
  std::size_t size = 0;
  int rc = 0;
  void* buffer = spng_get_png_buffer(ctx, &size, &rc);
  std::vector<std::uint8_t> bytes(static_cast<std::uint8_t*>(buffer),
                                  static_cast<std::uint8_t*>(buffer) + size);
  std::free(buffer);
  spng_ctx_free(ctx);
  return bytes;
}

// Grey image whose values are levels of `depth` bits: k * 255 / (2^depth - 1).
GrayImage random_levels(int w, int h, int depth, std::uint64_t seed) {
  test_support::Rng rng{seed};
  GrayImage img = *GrayImage::create(w, h);
  const int top = (1 << depth) - 1;
  for (std::uint8_t& v : img.pixels())
    v = std::uint8_t(int(rng.below(std::size_t(top + 1))) * 255 / top);
  return img;
}

TEST(PngGray, RoundTripEveryDepthAndSize) {
  for (int depth : {1, 2, 4, 8}) {
    for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {8, 2}, {9, 5}, {33, 17}, {64, 1}}) {
      GrayImage img = random_levels(w, h, depth, std::uint64_t(depth * 1000 + w * 31 + h));
      auto bytes = io::encode_png_gray(img, depth);
      ASSERT_TRUE(bytes.ok()) << bytes.error().message;
      auto info = io::read_png_info(*bytes);
      ASSERT_TRUE(info.ok());
      EXPECT_EQ(info->width, w);
      EXPECT_EQ(info->height, h);
      EXPECT_EQ(info->color_type, io::PngColorType::gray);
      EXPECT_EQ(info->bit_depth, depth);
      auto back = io::decode_png_gray(*bytes);
      ASSERT_TRUE(back.ok()) << back.error().message;
      EXPECT_EQ(*back, img) << "depth " << depth << " size " << w << "x" << h;
      // libspng's own expansion to RGBA agrees level for level, rows flipped the same way.
      auto rgba = io::decode_png(*bytes);
      ASSERT_TRUE(rgba.ok());
      EXPECT_EQ(*rgba, to_rgba(img));
    }
  }
}

TEST(PngGray, EveryEncodeOptionRoundTrips) {
  GrayImage img = random_levels(50, 20, 1, 5);
  for (int level = io::kPngAutomaticLevel; level <= 9; ++level) {
    for (io::PngFilter filter :
         {io::PngFilter::automatic, io::PngFilter::none, io::PngFilter::adaptive}) {
      for (int depth : {1, 8}) {
        for (io::PngStrategy strategy :
             {io::PngStrategy::default_search, io::PngStrategy::run_length}) {
          auto bytes = io::encode_png_gray(img, depth, {level, filter, strategy});
          ASSERT_TRUE(bytes.ok());
          auto back = io::decode_png_gray(*bytes);
          ASSERT_TRUE(back.ok());
          EXPECT_EQ(*back, img);
        }
      }
    }
  }
  auto fast = io::encode_png_gray(img, 1, io::PngEncodeOptions::fastest());
  ASSERT_TRUE(fast.ok());
  EXPECT_EQ(*io::decode_png_gray(*fast), img);
  EXPECT_FALSE(io::encode_png_gray(img, 8, {10, io::PngFilter::none}).ok());
  EXPECT_FALSE(io::encode_png_gray(img, 8, {-2, io::PngFilter::none}).ok());
  Image rgba = random_image(9, 4, 3);
  for (int level : {0, 1, 9}) {
    auto bytes = io::encode_png(rgba, {level, io::PngFilter::automatic});
    ASSERT_TRUE(bytes.ok());
    EXPECT_EQ(*io::decode_png(*bytes), rgba);
  }
}

TEST(PngGray, LevelsOffTheDepthAreRefusedByPixel) {
  GrayImage img = *GrayImage::create(4, 3, 255);
  img.at(2, 1) = 128;
  for (int depth : {1, 2, 4}) {
    auto bytes = io::encode_png_gray(img, depth);
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.error().message.find("(2, 1)"), std::string::npos) << bytes.error().message;
  }
  EXPECT_TRUE(io::encode_png_gray(img, 8).ok());
  // 85 is a 2-bit level, not a 1-bit one; 17 a 4-bit level only.
  img.at(2, 1) = 85;
  EXPECT_FALSE(io::encode_png_gray(img, 1).ok());
  EXPECT_TRUE(io::encode_png_gray(img, 2).ok());
  img.at(2, 1) = 17;
  EXPECT_FALSE(io::encode_png_gray(img, 2).ok());
  EXPECT_TRUE(io::encode_png_gray(img, 4).ok());
  for (int depth : {0, 3, 5, 16})
    EXPECT_FALSE(io::encode_png_gray(img, depth).ok());
}

TEST(PngGray, SixteenBitSamplesRoundToEightBits) {
  // Every 16-bit value once, across 256 rows of 256 samples (big-endian in the file).
  std::vector<std::uint8_t> rows(256 * 256 * 2);
  for (unsigned s = 0; s < 65536; ++s) {
    rows[2 * s] = std::uint8_t(s >> 8);
    rows[2 * s + 1] = std::uint8_t(s & 255);
  }
  auto bytes = spng_write(256, 256, SPNG_COLOR_TYPE_GRAYSCALE, 16, rows);
  auto info = io::read_png_info(bytes);
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->bit_depth, 16);
  auto img = io::decode_png_gray(bytes);
  ASSERT_TRUE(img.ok()) << img.error().message;
  for (unsigned s = 0; s < 65536; ++s) {
    const int i = int(s % 256), file_row = int(s / 256);
    // Closed form: the nearest integer to s * 255 / 65535 = s / 257 (never a half).
    const long expected = std::lround(double(s) / 257.0);
    ASSERT_EQ(img->at(i, 255 - file_row), expected) << "sample " << s;
  }
}

TEST(PngGray, OtherColourTypesAndTransparencyAreRefusedByName) {
  auto rgba = io::encode_png(random_image(3, 3, 4));
  auto gray = io::decode_png_gray(*rgba);
  ASSERT_FALSE(gray.ok());
  EXPECT_NE(gray.error().message.find("rgba"), std::string::npos) << gray.error().message;
  const Rgba8 palette[] = {{0, 0, 0, 255}, {255, 0, 0, 255}};
  auto indexed = io::encode_png_indexed(*GrayImage::create(2, 2, 1), palette);
  ASSERT_TRUE(indexed.ok());
  gray = io::decode_png_gray(*indexed);
  ASSERT_FALSE(gray.ok());
  EXPECT_NE(gray.error().message.find("indexed"), std::string::npos);
  auto ga = spng_write(2, 1, SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, 8, {1, 2, 3, 4});
  gray = io::decode_png_gray(ga);
  ASSERT_FALSE(gray.ok());
  EXPECT_NE(gray.error().message.find("gray-alpha"), std::string::npos);
  EXPECT_EQ(io::read_png_info(ga)->color_type, io::PngColorType::gray_alpha);
  auto rgb = spng_write(1, 1, SPNG_COLOR_TYPE_TRUECOLOR, 8, {0, 1, 2});
  EXPECT_EQ(io::read_png_info(rgb)->color_type, io::PngColorType::rgb);
  EXPECT_NE(io::decode_png_gray(rgb).error().message.find("rgb"), std::string::npos);

  spng_trns trns{};
  trns.gray = 7;
  auto keyed = spng_write(2, 1, SPNG_COLOR_TYPE_GRAYSCALE, 8, {0, 7}, &trns);
  ASSERT_TRUE(has_chunk(keyed, "tRNS"));
  gray = io::decode_png_gray(keyed);
  ASSERT_FALSE(gray.ok());
  EXPECT_NE(gray.error().message.find("tRNS"), std::string::npos);
  EXPECT_TRUE(io::decode_png(keyed).ok());
}

TEST(PngGray, OversizedHeadersAreRefusedBeforeDecoding) {
  // A 16385 x 1 one-bit file is tiny, but one pixel wider than any image may be.
  std::vector<std::uint8_t> rows((kMaxImageSide + 1 + 7) / 8, 0);
  auto bytes = spng_write(std::uint32_t(kMaxImageSide) + 1, 1, SPNG_COLOR_TYPE_GRAYSCALE, 1, rows);
  EXPECT_FALSE(io::read_png_info(bytes).ok());
  EXPECT_FALSE(io::decode_png_gray(bytes).ok());
  EXPECT_FALSE(io::decode_png(bytes).ok());
  auto edge = spng_write(std::uint32_t(kMaxImageSide), 1, SPNG_COLOR_TYPE_GRAYSCALE, 1,
                         std::vector<std::uint8_t>(kMaxImageSide / 8, 0xff));
  auto img = io::decode_png_gray(edge);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width(), kMaxImageSide);
  EXPECT_EQ(img->at(kMaxImageSide - 1, 0), 255);
}

TEST(PngGray, EveryTruncationIsAnError) {
  const Rgba8 palette[] = {{10, 20, 30, 255}, {1, 2, 3, 128}, {9, 9, 9, 255}};
  GrayImage indices = *GrayImage::create(5, 4, 2);
  indices.at(1, 1) = 1;
  std::vector<std::vector<std::uint8_t>> files = {
      *io::encode_png_gray(random_levels(6, 5, 1, 1), 1),
      *io::encode_png_gray(random_levels(6, 5, 8, 2), 8),
      *io::encode_png_indexed(indices, palette),
  };
  for (const auto& bytes : files) {
    ASSERT_TRUE(io::decode_png(bytes).ok());
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      std::span<const std::uint8_t> cut(bytes.data(), n);
      EXPECT_FALSE(io::decode_png(cut).ok()) << n;
      EXPECT_FALSE(io::decode_png_gray(cut).ok()) << n;
      // The header is the signature and the IHDR chunk: 8 + 25 bytes.
      EXPECT_EQ(io::read_png_info(cut).ok(), n >= 33) << n;
    }
  }
}

TEST(PngIndexed, RoundTripGivesThePaletteColoursBack) {
  test_support::Rng rng{77};
  for (std::size_t colours : {1u, 2u, 3u, 4u, 5u, 15u, 16u, 17u, 255u, 256u}) {
    std::vector<Rgba8> palette(colours);
    for (Rgba8& c : palette)
      c = {std::uint8_t(rng.next()), std::uint8_t(rng.next()), std::uint8_t(rng.next()), 255};
    const int w = 13, h = 7;
    GrayImage indices = *GrayImage::create(w, h);
    for (std::uint8_t& v : indices.pixels())
      v = std::uint8_t(rng.below(colours));
    auto bytes = io::encode_png_indexed(indices, palette);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    auto info = io::read_png_info(*bytes);
    ASSERT_TRUE(info.ok());
    EXPECT_EQ(info->color_type, io::PngColorType::indexed);
    const int expected_depth = colours <= 2 ? 1 : colours <= 4 ? 2 : colours <= 16 ? 4 : 8;
    EXPECT_EQ(info->bit_depth, expected_depth) << colours << " colours";
    EXPECT_FALSE(has_chunk(*bytes, "tRNS"));
    EXPECT_TRUE(has_chunk(*bytes, "PLTE"));
    auto image = io::decode_png(*bytes);
    ASSERT_TRUE(image.ok());
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        ASSERT_EQ(image->at(i, j), palette[indices.at(i, j)]);
  }
}

TEST(PngIndexed, TransparencyChunkOnlyWhenNeeded) {
  std::vector<Rgba8> palette = {{0, 0, 0, 255}, {255, 255, 255, 255}, {9, 8, 7, 255}};
  GrayImage indices = *GrayImage::create(3, 1);
  for (int i = 0; i < 3; ++i)
    indices.at(i, 0) = std::uint8_t(i);
  auto opaque = io::encode_png_indexed(indices, palette);
  ASSERT_TRUE(opaque.ok());
  EXPECT_FALSE(has_chunk(*opaque, "tRNS"));
  palette[1].a = 0;
  auto clear = io::encode_png_indexed(indices, palette);
  ASSERT_TRUE(clear.ok());
  const auto types = chunk_types(*clear);
  const auto plte = std::find(types.begin(), types.end(), "PLTE");
  const auto trns = std::find(types.begin(), types.end(), "tRNS");
  const auto idat = std::find(types.begin(), types.end(), "IDAT");
  ASSERT_NE(trns, types.end());
  EXPECT_LT(plte, trns);  // tRNS follows PLTE and precedes IDAT, as the format requires
  EXPECT_LT(trns, idat);
  auto image = io::decode_png(*clear);
  ASSERT_TRUE(image.ok());
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(image->at(i, 0), palette[std::size_t(i)]);
}

TEST(PngIndexed, BadIndicesAndPalettesAreRefused) {
  const std::vector<Rgba8> palette = {{0, 0, 0, 255}, {1, 1, 1, 255}, {2, 2, 2, 255}};
  GrayImage indices = *GrayImage::create(4, 4, 2);
  indices.at(3, 2) = 3;
  auto bytes = io::encode_png_indexed(indices, palette);
  ASSERT_FALSE(bytes.ok());
  EXPECT_NE(bytes.error().message.find("(3, 2)"), std::string::npos) << bytes.error().message;
  EXPECT_FALSE(io::encode_png_indexed(indices, {}).ok());
  EXPECT_FALSE(io::encode_png_indexed(indices, std::vector<Rgba8>(257)).ok());
  EXPECT_TRUE(io::encode_png_indexed(indices, std::vector<Rgba8>(256)).ok());
}

TEST(PngInfo, ColourTypeNames) {
  EXPECT_STREQ(io::png_color_type_name(io::PngColorType::gray), "gray");
  EXPECT_STREQ(io::png_color_type_name(io::PngColorType::gray_alpha), "gray-alpha");
  EXPECT_STREQ(io::png_color_type_name(io::PngColorType::rgb), "rgb");
  EXPECT_STREQ(io::png_color_type_name(io::PngColorType::rgba), "rgba");
  EXPECT_STREQ(io::png_color_type_name(io::PngColorType::indexed), "indexed");
  auto info = io::read_png_info(*io::encode_png(random_image(4, 2, 9)));
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->color_type, io::PngColorType::rgba);
  EXPECT_EQ(info->bit_depth, 8);
  EXPECT_FALSE(io::read_png_info({}).ok());
}

}  // namespace
}  // namespace rastrum

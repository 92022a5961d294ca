#include <gtest/gtest.h>
#include <spng.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "rastrum/io/png.hpp"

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

}  // namespace
}  // namespace rastrum

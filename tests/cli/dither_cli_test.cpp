// rastrum dither as a user runs it. The library's own functions are the oracle: the command
// must write exactly what they compute, in the smallest suitable PNG form, and refuse bad
// input with one line and exit status 2 without writing anything.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "rastrum/core/gray_image.hpp"
#include "rastrum/halftone/dither.hpp"
#include "rastrum/halftone/error_diffusion.hpp"
#include "rastrum/io/png.hpp"
#include "support/splitmix.hpp"

namespace {

using namespace rastrum_cli_test;
using rastrum::GrayImage;
using rastrum::Image;
using rastrum::Rgba8;

bool one_line(const std::string& s) {
  return !s.empty() && s.find('\n') == s.size() - 1;
}

// A grey ramp with noise, so every method has work to do.
GrayImage gray_test_image(int w, int h) {
  rastrum::test_support::Rng rng(42);
  GrayImage g = GrayImage::create(w, h).value();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      int v = (255 * (i + j)) / (w + h - 2) + int(rng.next() % 17) - 8;
      g.at(i, j) = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
    }
  return g;
}

Image colour_test_image(int w, int h, bool translucent) {
  Image img = Image::create(w, h).value();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      img.at(i, j) = {std::uint8_t(255 * i / (w - 1)), std::uint8_t(255 * j / (h - 1)),
                      std::uint8_t((i * j) % 256), std::uint8_t(translucent ? 128 + i % 128 : 255)};
  return img;
}

class DitherCli : public CliTest {
 protected:
  void write_png(const std::string& name, const std::vector<std::uint8_t>& bytes) {
    write_text(path(name), std::string(bytes.begin(), bytes.end()));
  }
  std::vector<std::uint8_t> read_bytes(const std::string& name) {
    const std::string text = read_text(path(name));
    return {text.begin(), text.end()};
  }
  void expect_refused(const std::string& args, const std::string& fragment) {
    Outcome r = run_program(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.png"))) << args;
  }
};

TEST_F(DitherCli, GreyFloydSteinbergIsTheLibrarysResultAtOneBit) {
  const GrayImage in = gray_test_image(61, 37);
  write_png("in.png", rastrum::io::encode_png_gray(in).value());
  for (bool serpentine : {false, true}) {
    Outcome r = run_program(std::string("dither in.png -o out.png --method floyd-steinberg") +
                            (serpentine ? " --serpentine" : ""));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto bytes = read_bytes("out.png");
    auto info = rastrum::io::read_png_info(bytes);
    ASSERT_TRUE(info.ok());
    EXPECT_EQ(info->color_type, rastrum::io::PngColorType::gray);
    EXPECT_EQ(info->bit_depth, 1);
    GrayImage expected = in;
    rastrum::halftone::DiffusionOptions options;
    options.serpentine = serpentine;
    ASSERT_TRUE(rastrum::halftone::error_diffuse(
        expected, rastrum::halftone::diffusion_kernel(rastrum::halftone::KernelId::floyd_steinberg),
        options));
    EXPECT_EQ(rastrum::io::decode_png_gray(bytes).value(), expected);
  }
}

TEST_F(DitherCli, GreyLevelsPickTheBitDepth) {
  write_png("in.png", rastrum::io::encode_png_gray(gray_test_image(40, 30)).value());
  for (auto [levels, depth] : {std::pair{2, 1}, {4, 2}, {16, 4}, {3, 8}, {256, 8}}) {
    Outcome r = run_program("dither in.png -o out.png --method atkinson --levels " +
                            std::to_string(levels));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto bytes = read_bytes("out.png");
    EXPECT_EQ(rastrum::io::read_png_info(bytes)->bit_depth, depth) << levels;
    std::set<int> values;
    const GrayImage out = rastrum::io::decode_png_gray(bytes).value();
    for (std::uint8_t v : out.pixels())
      values.insert(v);
    EXPECT_LE(int(values.size()), levels) << levels;
    for (int v : values) {
      bool is_level = false;
      for (int k = 0; k < levels; ++k)
        is_level |= v == rastrum::halftone::level_value(k, levels);
      EXPECT_TRUE(is_level) << v;
    }
  }
}

TEST_F(DitherCli, EveryMethodRunsOnGreyAndColourAndIsDeterministic) {
  write_png("grey.png", rastrum::io::encode_png_gray(gray_test_image(33, 20)).value());
  write_png("rgb.png", rastrum::io::encode_png(colour_test_image(33, 20, false)).value());
  for (const char* method :
       {"threshold", "halftone", "ordered", "random", "blue-noise", "floyd-steinberg",
        "jarvis-judice-ninke", "stucki", "burkes", "sierra", "atkinson"}) {
    for (const char* file : {"grey.png", "rgb.png"}) {
      const std::string args = std::string("dither ") + file + " --method " + method;
      Outcome a = run_program(args + " -o a.png");
      ASSERT_EQ(a.status, 0) << args << ": " << a.err;
      Outcome b = run_program(args + " -o b.png");
      ASSERT_EQ(b.status, 0) << args;
      EXPECT_EQ(read_text(path("a.png")), read_text(path("b.png"))) << args;
      Image out = rastrum::io::decode_png(read_bytes("a.png")).value();
      for (Rgba8 c : out.pixels())
        for (std::uint8_t v : {c.r, c.g, c.b})
          ASSERT_TRUE(v == 0 || v == 255) << args;
    }
  }
}

TEST_F(DitherCli, ColourOrderedDitherIsTheLibrarysPerChannelResultKeepingAlpha) {
  const Image in = colour_test_image(48, 31, true);
  write_png("in.png", rastrum::io::encode_png(in).value());
  Outcome r = run_program("dither in.png -o out.png --method ordered --matrix 4 --levels 3");
  ASSERT_EQ(r.status, 0) << r.err;
  Image expected = in;
  ASSERT_TRUE(
      rastrum::halftone::ordered_dither(expected, rastrum::halftone::bayer_matrix(4).value(), 3));
  const auto bytes = read_bytes("out.png");
  // 3 levels in 3 channels, with 128 alphas: more than 256 colours, so RGBA.
  EXPECT_EQ(rastrum::io::decode_png(bytes).value(), expected);
  // Opaque few-colour output is written as an indexed PNG.
  write_png("opaque.png", rastrum::io::encode_png(colour_test_image(48, 31, false)).value());
  ASSERT_EQ(run_program("dither opaque.png -o out.png --method stucki").status, 0);
  EXPECT_EQ(rastrum::io::read_png_info(read_bytes("out.png"))->color_type,
            rastrum::io::PngColorType::indexed);
}

TEST_F(DitherCli, PaletteFileAndChosenPalettesGiveIndexedOutput) {
  write_png("in.png", rastrum::io::encode_png(colour_test_image(40, 40, false)).value());
  write_text(path("pal.txt"), "#000000\n#ffffff\n#ff0000\n#00ff80\n");
  const std::set<std::uint32_t> allowed{0x000000, 0xffffff, 0xff0000, 0x00ff80};
  for (const char* method : {"threshold", "ordered", "blue-noise", "floyd-steinberg", "sierra"}) {
    Outcome r =
        run_program(std::string("dither in.png -o out.png --palette pal.txt --method ") + method);
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    const auto bytes = read_bytes("out.png");
    EXPECT_EQ(rastrum::io::read_png_info(bytes)->color_type, rastrum::io::PngColorType::indexed);
    const Image out = rastrum::io::decode_png(bytes).value();
    for (Rgba8 c : out.pixels())
      ASSERT_TRUE(allowed.count(std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b))
          << method;
  }
  Outcome r = run_program("dither in.png -o out.png --palette 5 --method floyd-steinberg");
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::uint32_t> colours;
  const Image chosen = rastrum::io::decode_png(read_bytes("out.png")).value();
  for (Rgba8 c : chosen.pixels())
    colours.insert(std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b);
  EXPECT_LE(colours.size(), 5u);
  EXPECT_GE(colours.size(), 2u);
}

TEST_F(DitherCli, StandardInputAndOutput) {
  write_png("in.png", rastrum::io::encode_png_gray(gray_test_image(20, 20)).value());
  ASSERT_EQ(run_program("dither in.png -o ref.png --method burkes").status, 0);
  Outcome r = run_program("dither - -o - --method burkes", "< in.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, read_text(path("ref.png")));
  Outcome s = run_program("dither - -o piped.png --method burkes", "< in.png");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(read_text(path("piped.png")), read_text(path("ref.png")));
}

TEST_F(DitherCli, BadInputIsOneLineAndExitStatusTwo) {
  write_png("in.png", rastrum::io::encode_png_gray(gray_test_image(20, 20)).value());
  expect_refused("dither in.png -o out.png --method sharpen", "method");
  expect_refused("dither in.png -o out.png --method threshold --levels 1", "--levels");
  expect_refused("dither in.png -o out.png --method threshold --levels 300", "--levels");
  expect_refused("dither in.png -o out.png --method threshold --serpentine", "--serpentine");
  expect_refused("dither in.png -o out.png --method ordered --linear", "--linear");
  expect_refused("dither in.png -o out.png --method ordered --matrix 6", "power of two");
  expect_refused("dither in.png -o out.png --method halftone --levels 3", "--cell");
  expect_refused("dither in.png -o out.png --method halftone --cell 40", "--cell");
  expect_refused("dither in.png -o out.png --method threshold --levels 4 --palette 3", "exclude");
  expect_refused("dither in.png -o out.png --method threshold --palette 0", "1..256");
  expect_refused("dither in.png -o out.png --method random --palette 4", "--levels");
  expect_refused("dither missing.png -o out.png --method threshold", "no such file");
  write_text(path("pal.txt"), "#000000\nnot a colour\n");
  expect_refused("dither in.png -o out.png --method threshold --palette pal.txt", "line 2");
  write_text(path("text.png"), "this is not a PNG file");
  expect_refused("dither text.png -o out.png --method threshold", "text.png");
  const std::string png = read_text(path("in.png"));
  for (std::size_t cut : {std::size_t(8), std::size_t(30), png.size() / 2, png.size() - 5}) {
    write_text(path("cut.png"), png.substr(0, cut));
    expect_refused("dither cut.png -o out.png --method floyd-steinberg", "cut.png");
  }
}

}  // namespace

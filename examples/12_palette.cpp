// Chapter "coloring with limited intensities", colour indexing: one colour source reduced to
// palettes of 2, 4 and 16 colours chosen from it (median cut and k-means), each shown three
// ways, magnified 2x, in a grid read left to right: nearest colour, Floyd-Steinberg error
// diffusion against the palette (serpentine), Bayer 8x8 ordered dithering against the
// palette. The source is on the top row. Prints each palette and the panels' mean colours.
// Writes palettes.png, or the path given.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/color/models.hpp"
#include "rastrum/halftone/palette.hpp"
#include "rastrum/io/png.hpp"

using namespace rastrum;
namespace ht = rastrum::halftone;

namespace {

constexpr int kWidth = 160, kHeight = 96, kZoom = 2, kGap = 6, kColumns = 3;

// Hue runs across, value up the lower part and saturation down the upper part.
Image source() {
  Image image = *Image::create(kWidth, kHeight);
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      const double hue = 360.0 * i / kWidth;
      const double t = j / double(kHeight - 1);
      const double saturation = t < 0.5 ? 1.0 : 1.0 - 1.6 * (t - 0.5);
      const double value = t < 0.5 ? 0.25 + 1.5 * t : 1.0;
      const color::Triple rgb = color::hsv_to_srgb({hue, saturation, value});
      auto code = [](double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
      image.at(i, j) = {code(rgb[0]), code(rgb[1]), code(rgb[2]), 255};
    }
  }
  return image;
}

void paste(Image& sheet, const Image& panel, int column, int row_from_top) {
  const int cell_w = kWidth * kZoom + kGap, cell_h = kHeight * kZoom + kGap;
  const int x0 = kGap + column * cell_w;
  const int y0 = sheet.height() - (row_from_top + 1) * cell_h;
  for (int j = 0; j < kHeight * kZoom; ++j)
    for (int i = 0; i < kWidth * kZoom; ++i)
      sheet.at(x0 + i, y0 + j) = panel.at(i / kZoom, j / kZoom);
}

void print_mean(const char* what, int colours, const Image& image) {
  double r = 0, g = 0, b = 0;
  for (Rgba8 p : image.pixels()) {
    r += p.r;
    g += p.g;
    b += p.b;
  }
  const double n = double(image.pixels().size());
  std::printf("%2d colours %-16s mean (%.1f, %.1f, %.1f)\n", colours, what, r / n, g / n, b / n);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "palettes.png";
  const Image input = source();
  const int sizes[] = {2, 4, 16};
  const int cell_w = kWidth * kZoom + kGap, cell_h = kHeight * kZoom + kGap;
  auto sheet = Image::create(kColumns * cell_w + kGap, 4 * cell_h + kGap, {96, 96, 110, 255});
  if (!sheet) return 1;
  paste(*sheet, input, 1, 0);
  print_mean("source", 0, input);
  const ht::ThresholdMap bayer = *ht::bayer_matrix(8);
  const auto& kernel = ht::diffusion_kernel(ht::KernelId::floyd_steinberg);
  for (int row = 0; row < 3; ++row) {
    const int k = sizes[row];
    auto palette = ht::choose_palette(input, k);
    if (!palette) {
      std::fprintf(stderr, "%s\n", palette.error().message.c_str());
      return 1;
    }
    std::printf("%d colours:\n%s", k, ht::format_palette(*palette).c_str());
    const Result<GrayImage> panels[] = {
        ht::quantize(input, *palette),
        ht::quantize_diffused(input, *palette, kernel, {true, ht::PaletteMetric::srgb}),
        ht::quantize_ordered(input, *palette, bayer),
    };
    const char* names[] = {"nearest", "floyd-steinberg", "bayer 8x8"};
    for (int column = 0; column < kColumns; ++column) {
      if (!panels[column]) {
        std::fprintf(stderr, "%s\n", panels[column].error().message.c_str());
        return 1;
      }
      auto shown = ht::apply_palette(*panels[column], *palette);
      if (!shown) return 1;
      print_mean(names[column], k, *shown);
      paste(*sheet, *shown, column, row + 1);
    }
  }
  if (Status s = io::write_png(*sheet, path); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  return 0;
}

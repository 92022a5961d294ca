// Chapter "coloring with limited intensities": one source (a grey ramp above a smooth
// two-dimensional gradient) reduced to black and white by each method, magnified 2x, in a
// grid of two columns read left to right, top to bottom:
//   source, threshold, Bayer 8x8, blue noise 64x64, random thresholds, halftone 4x4
//   clustered, halftone 4x4 with error diffusion between blocks, Floyd-Steinberg,
//   Floyd-Steinberg in linear light, Jarvis-Judice-Ninke, Stucki, Burkes, Sierra, Atkinson.
// Prints the mean grey of each panel. Writes dithering.png, or the path given.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "rastrum/halftone/dither.hpp"
#include "rastrum/halftone/error_diffusion.hpp"
#include "rastrum/io/png.hpp"

using namespace rastrum;
namespace ht = rastrum::halftone;

namespace {

constexpr int kWidth = 192, kHeight = 96, kZoom = 2, kGap = 6, kColumns = 2;

Image source() {
  Image image = *Image::create(kWidth, kHeight);
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      double v;
      if (j >= kHeight / 2) {
        v = i / double(kWidth - 1);  // upper half (rows grow upwards): linear ramp
      } else {
        const double x = i / double(kWidth), y = j / double(kHeight / 2);
        v = 0.5 + 0.45 * std::sin(5.0 * x + 2.0 * y) * std::cos(3.0 * y - 2.0 * x);
      }
      const auto g = static_cast<std::uint8_t>(std::lround(v * 255.0));
      image.at(i, j) = {g, g, g, 255};
    }
  }
  return image;
}

double mean_grey(const Image& image) {
  double sum = 0;
  for (Rgba8 p : image.pixels())
    sum += p.r;
  return sum / double(image.pixels().size());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "dithering.png";
  using Method = std::function<Status(Image&)>;
  const auto& kernel = [](ht::KernelId id) -> const ht::DiffusionKernel& {
    return ht::diffusion_kernel(id);
  };
  const ht::ThresholdMap bayer = *ht::bayer_matrix(8);
  const ht::ThresholdMap blue = *ht::blue_noise_mask(64, 1);
  const std::vector<std::pair<const char*, Method>> methods = {
      {"source", [](Image&) { return Status{}; }},
      {"threshold", [](Image& im) { return ht::threshold(im); }},
      {"bayer 8x8", [&](Image& im) { return ht::ordered_dither(im, bayer); }},
      {"blue noise 64x64", [&](Image& im) { return ht::ordered_dither(im, blue); }},
      {"random", [](Image& im) { return ht::random_dither(im, 7); }},
      {"halftone 4x4", [](Image& im) { return ht::halftone(im, 4, ht::CellOrder::clustered); }},
      {"halftone 4x4 + diffusion",
       [&](Image& im) {
         return ht::diffused_halftone(im, 4, ht::CellOrder::clustered,
                                      kernel(ht::KernelId::floyd_steinberg));
       }},
      {"floyd-steinberg",
       [&](Image& im) { return ht::error_diffuse(im, kernel(ht::KernelId::floyd_steinberg)); }},
      {"floyd-steinberg linear light",
       [&](Image& im) {
         return ht::error_diffuse(im, kernel(ht::KernelId::floyd_steinberg), {2, true, true});
       }},
      {"jarvis-judice-ninke",
       [&](Image& im) { return ht::error_diffuse(im, kernel(ht::KernelId::jarvis_judice_ninke)); }},
      {"stucki", [&](Image& im) { return ht::error_diffuse(im, kernel(ht::KernelId::stucki)); }},
      {"burkes", [&](Image& im) { return ht::error_diffuse(im, kernel(ht::KernelId::burkes)); }},
      {"sierra", [&](Image& im) { return ht::error_diffuse(im, kernel(ht::KernelId::sierra)); }},
      {"atkinson",
       [&](Image& im) { return ht::error_diffuse(im, kernel(ht::KernelId::atkinson)); }},
  };
  const int rows = int(methods.size() + kColumns - 1) / kColumns;
  const int cell_w = kWidth * kZoom + kGap, cell_h = kHeight * kZoom + kGap;
  auto sheet = Image::create(kColumns * cell_w + kGap, rows * cell_h + kGap, {96, 96, 110, 255});
  if (!sheet) return 1;
  const Image input = source();
  for (std::size_t m = 0; m < methods.size(); ++m) {
    Image panel = input;
    if (Status s = methods[m].second(panel); !s) {
      std::fprintf(stderr, "%s: %s\n", methods[m].first, s.message().c_str());
      return 1;
    }
    std::printf("%-30s mean grey %.2f\n", methods[m].first, mean_grey(panel));
    // Panel m sits at column m % 2, row m / 2 counted from the top of the sheet.
    const int x0 = kGap + int(m % kColumns) * cell_w;
    const int y0 = sheet->height() - (int(m / kColumns) + 1) * cell_h;
    for (int j = 0; j < kHeight * kZoom; ++j) {
      for (int i = 0; i < kWidth * kZoom; ++i) {
        sheet->at(x0 + i, y0 + j) = panel.at(i / kZoom, j / kZoom);
      }
    }
  }
  if (Status s = io::write_png(*sheet, path); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  return 0;
}

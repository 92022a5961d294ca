// Chapter "boundary fill" and "flood fill": the notes' caution that filling must not escape
// through an edge or a corner. One outline drawn with lines (which step diagonally), filled
// from the same interior seed three ways, magnified so that the pixels show:
//   left:   4-connected boundary fill: the diagonal steps hold it;
//   middle: 8-connected boundary fill: it leaks through every diagonal step;
//   right:  8-connected boundary fill inside the outline made 4-connected: it holds again.
// Writes fill-leak.png, or the path given as the first argument.
#include <cstdio>
#include <vector>

#include "rastrum/io/png.hpp"
#include "rastrum/raster/fill.hpp"
#include "rastrum/raster/line.hpp"

using namespace rastrum;

namespace {

constexpr int kSide = 40;    // pixels of each panel
constexpr int kScale = 8;    // magnification
constexpr int kMargin = 16;  // between panels, in output pixels
constexpr Rgba8 kBackground{16, 20, 30, 255};
constexpr Rgba8 kOutline{235, 235, 225, 255};
constexpr Rgba8 kFill{46, 196, 182, 255};

// Adds a pixel at every diagonal step of the outline so that it is closed under
// 4-connectivity too (what an 8-connected fill needs).
void close_diagonal_steps(Image& image) {
  for (int y = 0; y + 1 < image.height(); ++y) {
    for (int x = 0; x + 1 < image.width(); ++x) {
      const bool a = image.at(x, y) == kOutline, b = image.at(x + 1, y) == kOutline;
      const bool c = image.at(x, y + 1) == kOutline, d = image.at(x + 1, y + 1) == kOutline;
      if (a && d && !b && !c) image.at(x + 1, y) = kOutline;
      if (b && c && !a && !d) image.at(x, y) = kOutline;
    }
  }
}

// Copies `panel` into `out` at column `left`, each pixel a kScale x kScale block with a
// darker last row and column, so that the pixel grid shows.
void blit_magnified(const Image& panel, Image& out, int left) {
  for (int y = 0; y < panel.height(); ++y) {
    for (int x = 0; x < panel.width(); ++x) {
      const Rgba8 p = panel.at(x, y);
      const Rgba8 edge{std::uint8_t(p.r * 3 / 4), std::uint8_t(p.g * 3 / 4),
                       std::uint8_t(p.b * 3 / 4), 255};
      for (int v = 0; v < kScale; ++v) {
        for (int u = 0; u < kScale; ++u) {
          const bool grid = u == kScale - 1 || v == 0;
          out.at(left + x * kScale + u, kMargin + y * kScale + v) = grid ? edge : p;
        }
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "fill-leak.png";
  auto outline = Image::create(kSide, kSide, kBackground);
  if (!outline) return 1;
  // An irregular hexagon: every edge but the vertical one steps diagonally somewhere.
  const std::vector<Point2i> hexagon{{6, 14}, {17, 4}, {33, 8}, {35, 25}, {22, 36}, {6, 29}};
  if (!raster::draw_polyline(*outline, hexagon, true, kOutline)) return 1;
  const Point2i seed{20, 20};

  Image four = *outline, eight = *outline, closed = *outline;
  close_diagonal_steps(closed);
  raster::FillStats stats[3];
  if (!raster::boundary_fill(four, seed, kOutline, kFill, raster::Connectivity::four, &stats[0]))
    return 1;
  if (!raster::boundary_fill(eight, seed, kOutline, kFill, raster::Connectivity::eight, &stats[1]))
    return 1;
  if (!raster::boundary_fill(closed, seed, kOutline, kFill, raster::Connectivity::eight, &stats[2]))
    return 1;
  const char* names[3] = {"4-connected fill, 8-connected outline",
                          "8-connected fill, 8-connected outline",
                          "8-connected fill, 4-connected outline"};
  for (int k = 0; k < 3; ++k) {
    std::printf("%s: %llu pixels in %llu spans\n", names[k], (unsigned long long)stats[k].pixels,
                (unsigned long long)stats[k].spans);
  }

  const int panel = kSide * kScale;
  auto out = Image::create(3 * panel + 4 * kMargin, panel + 2 * kMargin, {8, 10, 14, 255});
  if (!out) return 1;
  blit_magnified(four, *out, kMargin);
  blit_magnified(eight, *out, 2 * kMargin + panel);
  blit_magnified(closed, *out, 3 * kMargin + 2 * panel);
  return io::write_png(*out, path) ? 0 : 1;
}

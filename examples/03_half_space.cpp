// Chapter "scan conversion of polygons", the GPU way: the same star filled with the
// half-space rasterizer, which works in 8 x 8 tiles. Each pixel of a 64 x 40 raster is
// drawn as an 8 x 8 block, its tile shaded by what the polygon does there: covers it
// completely (the whole tile is settled at once), misses it, or covers it in part (an
// edge runs through it and the edge functions are evaluated per pixel).
// Writes half-space-tiles.png, or the path given as the first argument.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/io/png.hpp"
#include "rastrum/raster/polygon.hpp"

using namespace rastrum;

namespace {

constexpr int kWidth = 64, kHeight = 40;  // raster pixels
constexpr int kTile = 8;                  // the rasterizer's tile side, in pixels
constexpr int kScale = 8;                 // output pixels per raster pixel

enum class TileKind { outside, inside, partial };

void fill_block(Image& out, int x0, int y0, int size, Rgba8 color) {
  for (int y = y0; y < y0 + size; ++y)
    for (int x = x0; x < x0 + size; ++x)
      out.at(x, y) = color;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "half-space-tiles.png";
  // A seven-pointed star, concave, with vertices off the pixel grid.
  std::vector<Point2d> star;
  for (int k = 0; k < 14; ++k) {
    const double a = M_PI / 2 + k * M_PI / 7;
    const double r = k % 2 ? 8.5 : 19.0;
    star.push_back({31.7 + r * std::cos(a), 19.4 + r * std::sin(a)});
  }
  const std::vector<raster::Contour> contours{star};
  raster::PolygonOptions options;
  options.algorithm = raster::PolygonAlgorithm::half_space;
  options.rule = raster::FillRule::nonzero;
  std::vector<std::vector<bool>> inside(kHeight, std::vector<bool>(kWidth, false));
  raster::ScanStats stats;
  const Status scanned = raster::scan_polygon(
      contours, {0, 0, kWidth - 1, kHeight - 1}, options,
      [&](raster::Span s) {
        for (int i = s.x0; i < s.x1; ++i)
          inside[std::size_t(s.y)][std::size_t(i)] = true;
      },
      &stats);
  if (!scanned) {
    std::fprintf(stderr, "%s\n", scanned.message().c_str());
    return 1;
  }

  auto image = Image::create(kWidth * kScale, kHeight * kScale);
  if (!image) return 1;
  // Colours: per tile kind, a background (pixel outside) and a fill (pixel inside).
  const Rgba8 background[] = {{22, 26, 36, 255}, {22, 26, 36, 255}, {70, 52, 28, 255}};
  const Rgba8 fill[] = {{0, 0, 0, 255}, {46, 140, 132, 255}, {242, 178, 64, 255}};
  int counts[3] = {0, 0, 0};
  for (int ty = 0; ty < kHeight / kTile; ++ty)
    for (int tx = 0; tx < kWidth / kTile; ++tx) {
      int covered = 0;
      for (int j = ty * kTile; j < (ty + 1) * kTile; ++j)
        for (int i = tx * kTile; i < (tx + 1) * kTile; ++i)
          covered += inside[std::size_t(j)][std::size_t(i)];
      const TileKind kind = covered == 0               ? TileKind::outside
                            : covered == kTile * kTile ? TileKind::inside
                                                       : TileKind::partial;
      ++counts[int(kind)];
      for (int j = ty * kTile; j < (ty + 1) * kTile; ++j)
        for (int i = tx * kTile; i < (tx + 1) * kTile; ++i) {
          const bool in = inside[std::size_t(j)][std::size_t(i)];
          const Rgba8 c = in ? fill[int(kind)] : background[int(kind)];
          // Each raster pixel as a block with a one-pixel gap, so pixels stay visible.
          fill_block(*image, i * kScale, j * kScale, kScale, {12, 14, 20, 255});
          fill_block(*image, i * kScale, j * kScale, kScale - 1, c);
        }
    }
  // Tile borders.
  for (int y = 0; y < image->height(); ++y)
    for (int x = 0; x < image->width(); ++x)
      if (x % (kTile * kScale) == 0 || y % (kTile * kScale) == 0) {
        image->at(x, y) = {200, 200, 210, 255};
      }
  std::printf(
      "tiles: %d outside, %d inside, %d partial; %llu edge-function evaluations, %llu exact\n",
      counts[0], counts[1], counts[2], (unsigned long long)stats.crossings,
      (unsigned long long)stats.exact_calls);
  return io::write_png(*image, path) ? 0 : 1;
}

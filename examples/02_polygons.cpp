// Chapter "scan conversion of polygons": a self-intersecting star under the two fill
// rules, and what the edge table and active edge list did (crossings per fill).
// Writes polygons.png.
#include <cmath>
#include <cstdio>
#include <vector>

#include "rastrum/io/png.hpp"
#include "rastrum/raster/polygon.hpp"

using namespace rastrum;

int main() {
  auto image = Image::create(512, 256, {16, 20, 30, 255});
  if (!image) return 1;
  for (int half = 0; half < 2; ++half) {
    // A {7/3} heptagram: every edge crosses others.
    std::vector<Point2d> star;
    for (int k = 0; k < 7; ++k) {
      const double a = M_PI / 2 + k * 3 * 2 * M_PI / 7;
      star.push_back({128 + 256 * half + 110 * std::cos(a), 128 + 110 * std::sin(a)});
    }
    raster::PolygonOptions options;
    options.rule = half == 0 ? raster::FillRule::even_odd : raster::FillRule::nonzero;
    raster::ScanStats stats;
    if (!raster::fill_polygon(*image, star, {46, 196, 182, 255}, options, &stats)) return 1;
    std::printf("%s: %llu edge/scanline crossings, %llu decided exactly\n",
                half == 0 ? "even-odd" : "nonzero", (unsigned long long)stats.crossings,
                (unsigned long long)stats.exact_calls);
  }
  return io::write_png(*image, "polygons.png") ? 0 : 1;
}

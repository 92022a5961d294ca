// The deterministic algorithm: apply the whole system to a set of pixels until it settles.
#include <algorithm>
#include <cmath>

#include "fractal/affine_p.hpp"
#include "rastrum/fractal/render.hpp"
#include "rastrum/raster/polygon.hpp"

namespace rastrum::fractal {

Result<DeterministicResult> deterministic_ifs(const Ifs& ifs, const RenderRegion& region,
                                              const DeterministicOptions& options) {
  if (Status s = check_contractive(ifs); !s) return s.error();
  if (options.iterations < 1 || options.iterations > 10000)
    return make_error("iterations: expected 1 to 10000");
  auto image = GrayImage::create(region.width, region.height, 0);
  if (!image) return image.error();
  const int w = region.width, h = region.height;
  const std::size_t pixels = std::size_t(w) * std::size_t(h);

  // The condensation polygons, in pixel coordinates, scan converted once.
  std::vector<std::uint8_t> condensation(pixels, 0);
  for (const auto& polygon : ifs.condensation) {
    std::vector<Point2d> points;
    for (Point2d p : polygon)
      points.push_back(region.to_pixel.apply(p));
    const raster::Contour contour = points;
    Status s = raster::scan_polygon(
        std::span<const raster::Contour>(&contour, 1), PixelRect{0, 0, w - 1, h - 1},
        raster::PolygonOptions{}, [&](raster::Span span) {
          std::fill(condensation.begin() + std::ptrdiff_t(span.y) * w + span.x0,
                    condensation.begin() + std::ptrdiff_t(span.y) * w + span.x1, 1);
        });
    if (!s) return s.error();
  }

  // The starting set: the fitted bounding box, filled.
  auto bounds = attractor_bounds(ifs);
  if (!bounds) return bounds.error();
  const Point2d lo = region.to_pixel.apply(Point2d{bounds->xmin, bounds->ymin});
  const Point2d hi = region.to_pixel.apply(Point2d{bounds->xmax, bounds->ymax});
  auto clamp_x = [](double v, int n) {
    return int(std::clamp(std::floor(v + 0.5), 0.0, double(n - 1)));
  };
  std::vector<std::uint8_t> current(pixels, 0);
  {
    const int x0 = clamp_x(std::min(lo.x, hi.x), w), x1 = clamp_x(std::max(lo.x, hi.x), w);
    const int y0 = clamp_x(std::min(lo.y, hi.y), h), y1 = clamp_x(std::max(lo.y, hi.y), h);
    for (int j = y0; j <= y1; ++j)
      std::fill(current.begin() + std::ptrdiff_t(j) * w + x0,
                current.begin() + std::ptrdiff_t(j) * w + x1 + 1, 1);
  }

  struct PixelMap {
    Mat3 m;
    int samples;
  };
  std::vector<PixelMap> maps;
  for (const IfsMap& m : ifs.maps)
    maps.push_back({detail::conjugate(m.transform, region.to_pixel),
                    contraction_factor(m.transform) > 0.5 ? 2 : 1});

  DeterministicResult result;
  std::vector<std::uint8_t> next(pixels);
  for (result.iterations = 0; result.iterations < options.iterations;) {
    next = condensation;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        if (!current[std::size_t(j) * w + i]) continue;
        for (const PixelMap& pm : maps)
          for (int a = 0; a < pm.samples; ++a)
            for (int b = 0; b < pm.samples; ++b) {
              const double dx = (a + 0.5) / pm.samples - 0.5, dy = (b + 0.5) / pm.samples - 0.5;
              const Point2d p = pm.m.apply(Point2d{i + dx, j + dy});
              const double fx = std::floor(p.x + 0.5), fy = std::floor(p.y + 0.5);
              if (fx >= 0 && fx < w && fy >= 0 && fy < h)
                next[std::size_t(fy) * w + std::size_t(fx)] = 1;
            }
      }
    ++result.iterations;
    const bool same = next == current;
    current.swap(next);
    if (same) {
      result.stable = true;
      break;
    }
  }
  for (std::size_t p = 0; p < pixels; ++p)
    image->pixels()[p] = current[p] ? 255 : 0;
  result.set = std::move(*image);
  return result;
}

}  // namespace rastrum::fractal

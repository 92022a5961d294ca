// Chapter "fractals and iterated function systems", fractal tennis: how close the chaos
// game comes to the attractor as it plots more points. For the Sierpinski gasket and
// Barnsley's fern at 512 x 512, the deterministic attractor (the set map iterated until it
// stops changing) is the reference; the chaos game's set after N points (every pixel hit
// at least once) is compared with it by the exact Hausdorff distance in pixels. The plot
// shows the distance against N on log-log axes, N = 10^3 .. 10^7 (left to right, a grey
// tick per power of ten), distance 0.5 .. 256 pixels (bottom to top, a tick per power of
// two): the gasket in orange, the fern in green; a point at the bottom edge means the
// distance is below half a pixel. Prints the table. Writes chaos-convergence.png, or the
// path given.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/fractal/hausdorff.hpp"
#include "rastrum/fractal/ifs.hpp"
#include "rastrum/fractal/render.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"

using namespace rastrum;
namespace fr = rastrum::fractal;

namespace {

constexpr int kSide = 512;
constexpr int kWidth = 640, kHeight = 420, kMargin = 40;
constexpr double kMinLogN = 3, kMaxLogN = 7;
constexpr double kMinLogD = -1, kMaxLogD = 8;  // log2 of the distance

GrayImage hit_pixels(const fr::DensityImage& density) {
  GrayImage set = *GrayImage::create(density.width, density.height);
  for (int j = 0; j < density.height; ++j)
    for (int i = 0; i < density.width; ++i)
      set.at(i, j) = density.at(i, j) > 0 ? 255 : 0;
  return set;
}

Point2d to_plot(double log_n, double log_d) {
  const double x = kMargin + (log_n - kMinLogN) / (kMaxLogN - kMinLogN) * (kWidth - 2 * kMargin);
  const double y = kMargin + (std::clamp(log_d, kMinLogD, kMaxLogD) - kMinLogD) /
                                 (kMaxLogD - kMinLogD) * (kHeight - 2 * kMargin);
  return {x, y};
}

Point2i pixel(Point2d p) {
  return {std::llround(p.x), std::llround(p.y)};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "chaos-convergence.png";
  Image plot = *Image::create(kWidth, kHeight, {24, 26, 34, 255});
  const Rgba8 axis{120, 124, 140, 255}, grid{50, 54, 68, 255};
  for (int e = 3; e <= 7; ++e) {
    const Point2d a = to_plot(e, kMinLogD), b = to_plot(e, kMaxLogD);
    (void)raster::draw_line(plot, pixel(a), pixel(b), grid);
  }
  for (int e = int(kMinLogD); e <= int(kMaxLogD); ++e) {
    const Point2d a = to_plot(kMinLogN, e), b = to_plot(kMaxLogN, e);
    (void)raster::draw_line(plot, pixel(a), pixel(b), grid);
  }
  (void)raster::draw_line(plot, pixel(to_plot(kMinLogN, kMinLogD)),
                          pixel(to_plot(kMaxLogN, kMinLogD)), axis);
  (void)raster::draw_line(plot, pixel(to_plot(kMinLogN, kMinLogD)),
                          pixel(to_plot(kMinLogN, kMaxLogD)), axis);

  struct Series {
    const char* preset;
    Rgba8 color;
  };
  const Series series[] = {{"sierpinski", {255, 160, 80, 255}}, {"fern", {110, 230, 140, 255}}};
  // The two directed distances say which set has points the other lacks: chaos to
  // deterministic is how far a plotted point can be from the attractor, deterministic to
  // chaos how much of the attractor the points have not reached yet.
  std::printf("%-11s %10s %12s %15s %15s\n", "attractor", "points", "hausdorff_px",
              "chaos_to_det_px", "det_to_chaos_px");
  for (const Series& s : series) {
    const fr::Ifs ifs = *fr::ifs_preset(s.preset);
    const auto region =
        *fr::fit(*fr::attractor_bounds(ifs), kSide, kSide, fr::default_region(kSide, kSide));
    fr::DeterministicOptions det;
    det.iterations = 200;
    const auto reference = *fr::deterministic_ifs(ifs, region, det);
    std::vector<Point2i> line;
    for (double log_n = kMinLogN; log_n <= kMaxLogN + 1e-9; log_n += 0.5) {
      fr::ChaosOptions options;
      options.points = std::uint64_t(std::llround(std::pow(10.0, log_n)));
      const auto density = *fr::chaos_game(ifs, region, options);
      const GrayImage hits = hit_pixels(density);
      const double d = *fr::hausdorff_distance(hits, reference.set);
      const double to_det = std::sqrt(double(*fr::squared_directed_hausdorff(hits, reference.set)));
      const double to_chaos =
          std::sqrt(double(*fr::squared_directed_hausdorff(reference.set, hits)));
      std::printf("%-11s %10llu %12.3f %15.3f %15.3f\n", s.preset,
                  (unsigned long long)options.points, d, to_det, to_chaos);
      const Point2d p = to_plot(log_n, d > 0 ? std::log2(d) : kMinLogD);
      line.push_back(pixel(p));
      const std::vector<Point2d> marker = {
          {p.x - 3, p.y - 3}, {p.x + 4, p.y - 3}, {p.x + 4, p.y + 4}, {p.x - 3, p.y + 4}};
      (void)raster::fill_polygon(plot, std::span<const Point2d>(marker), s.color);
    }
    (void)raster::draw_polyline(plot, line, false, s.color);
  }
  if (auto written = io::write_png(plot, out); !written) {
    std::fprintf(stderr, "%s\n", written.message().c_str());
    return 1;
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

// Chapter "clipping lines": the notes' round-off warning, drawn. A line is clipped to a
// window with real bounds two ways: exactly (rastrum's clipped walk starts at the entry
// pixel with the unclipped line's state) and naively (clip the real segment, round the new
// end points, draw the rounded segment). Writes line-clipping.png (or the path given):
// magnified pixels, the window's outline, pixels both draw in white, pixels only the exact
// clip draws in green, pixels only the naive one draws in orange.
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rastrum/geometry/clip_line.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"

using namespace rastrum;

namespace {

constexpr int kCols = 44, kRows = 28, kCell = 16;
const geometry::Window kWindow{6.5, 4.3, 36.6, 22.4};

using PixelSet = std::set<std::pair<std::int64_t, std::int64_t>>;

PixelSet as_set(const std::vector<Point2i>& v) {
  PixelSet s;
  for (Point2i p : v)
    s.insert({p.x, p.y});
  return s;
}

struct Comparison {
  PixelSet exact, naive;
  std::size_t differing = 0;
};

bool compare(Point2i from, Point2i to, PixelRect clip, Comparison& out) {
  auto exact = raster::line_pixels(from, to, clip);
  auto cut = geometry::clip_line_cohen_sutherland(
      {{double(from.x), double(from.y)}, {double(to.x), double(to.y)}}, kWindow);
  if (!exact || !cut) return false;
  out.exact = as_set(*exact);
  out.naive.clear();
  if (cut->has_value()) {
    const geometry::Segment s = **cut;
    auto naive = raster::line_pixels({std::llround(s.a.x), std::llround(s.a.y)},
                                     {std::llround(s.b.x), std::llround(s.b.y)}, clip);
    if (!naive) return false;
    out.naive = as_set(*naive);
  }
  out.differing = 0;
  for (const auto& p : out.exact)
    out.differing += !out.naive.count(p);
  for (const auto& p : out.naive)
    out.differing += !out.exact.count(p);
  return true;
}

void fill_cell(Image& image, std::int64_t i, std::int64_t j, Rgba8 color) {
  for (int y = 1; y < kCell - 1; ++y)
    for (int x = 1; x < kCell - 1; ++x)
      image.at(int(i) * kCell + x, int(j) * kCell + y) = color;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string output = argc > 1 ? argv[1] : "line-clipping.png";
  auto clip = raster::window_pixels(kWindow.xmin, kWindow.ymin, kWindow.xmax, kWindow.ymax);
  if (!clip) return 1;
  // The first of a fixed family of lines across the window whose naive clip differs most.
  Point2i best_from{}, best_to{};
  Comparison best, c;
  for (std::int64_t y0 = 0; y0 < 8; ++y0)
    for (std::int64_t y1 = 20; y1 < kRows; ++y1) {
      const Point2i from{-3, y0}, to{kCols + 2, y1};
      if (!compare(from, to, *clip, c)) return 1;
      if (c.differing > best.differing) best = c, best_from = from, best_to = to;
    }
  auto image = Image::create(kCols * kCell, kRows * kCell, {16, 20, 30, 255});
  if (!image) return 1;
  for (std::int64_t j = 0; j < kRows; ++j)
    for (std::int64_t i = 0; i < kCols; ++i) {
      const bool inside = clip->contains(i, j);
      fill_cell(*image, i, j, inside ? Rgba8{40, 48, 66, 255} : Rgba8{26, 30, 42, 255});
    }
  // The whole unclipped line, faintly, then the two clipped versions.
  auto full = raster::line_pixels(best_from, best_to, image->bounds());
  if (!full) return 1;
  for (Point2i p : *full)
    if (p.x >= 0 && p.x < kCols && p.y >= 0 && p.y < kRows)
      fill_cell(*image, p.x, p.y, {70, 80, 110, 255});
  for (const auto& [i, j] : best.exact)
    fill_cell(*image, i, j,
              best.naive.count({i, j}) ? Rgba8{235, 235, 235, 255} : Rgba8{60, 200, 90, 255});
  for (const auto& [i, j] : best.naive)
    if (!best.exact.count({i, j})) fill_cell(*image, i, j, {245, 150, 40, 255});
  // The window's outline: pixel i's cell spans [i - 1/2, i + 1/2] of the plane.
  auto to_image = [](double v) { return std::int64_t(std::lround((v + 0.5) * kCell)); };
  const std::int64_t x0 = to_image(kWindow.xmin), x1 = to_image(kWindow.xmax);
  const std::int64_t y0 = to_image(kWindow.ymin), y1 = to_image(kWindow.ymax);
  const Rgba8 yellow{250, 220, 60, 255};
  const std::vector<Point2i> outline{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (!raster::draw_polyline(*image, outline, true, yellow)) return 1;
  std::printf(
      "line (%lld, %lld)-(%lld, %lld), window [%g, %g] x [%g, %g]: exact clip %zu pixels, "
      "clip-then-round %zu pixels, %zu differ\n",
      (long long)best_from.x, (long long)best_from.y, (long long)best_to.x, (long long)best_to.y,
      kWindow.xmin, kWindow.xmax, kWindow.ymin, kWindow.ymax, best.exact.size(), best.naive.size(),
      best.differing);
  return io::write_png(*image, output) ? 0 : 1;
}

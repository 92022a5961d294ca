// Chapter "clipping polygons", Weiler-Atherton: a concave subject with a hole clipped by a
// concave window, which leaves several pieces (left: the inputs, right: the result, one
// colour per piece, the window outlined); then a degenerate pair on a grid whose edges
// overlap and whose vertices lie on each other's edges. Prints the pieces and areas.
// Writes weiler-atherton.png and weiler-atherton-degenerate.png, or the two paths given.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"

using namespace rastrum;
namespace g = rastrum::geometry;

namespace {

constexpr int kPanel = 360;
constexpr Rgba8 kBackground{16, 20, 30, 255};
constexpr Rgba8 kSubject{70, 110, 170, 255};
constexpr Rgba8 kSubjectLine{150, 190, 240, 255};
constexpr Rgba8 kWindowLine{250, 200, 70, 255};
constexpr Rgba8 kPieces[] = {{46, 196, 182, 255},  {231, 111, 81, 255}, {233, 196, 106, 255},
                             {160, 120, 220, 255}, {120, 200, 90, 255}, {240, 130, 170, 255}};

struct View {
  double scale;  // pixels per world unit
  Vec2d offset;  // pixel position of the world origin in the left panel
};

Point2d to_pixels(const View& v, Point2d p, int panel) {
  return {v.offset.x + panel * kPanel + v.scale * p.x, v.offset.y + v.scale * p.y};
}

bool fill(Image& image, const View& v, const g::Polygon& polygon, int panel, Rgba8 color) {
  std::vector<std::vector<Point2d>> rings;
  for (std::size_t r = 0; r <= polygon.holes.size(); ++r) {
    const g::Ring& ring = r == 0 ? polygon.shell : polygon.holes[r - 1];
    rings.emplace_back();
    for (Point2d p : ring)
      rings.back().push_back(to_pixels(v, p, panel));
  }
  std::vector<raster::Contour> contours(rings.begin(), rings.end());
  return raster::fill_polygon(image, contours, color).ok();
}

bool outline(Image& image, const View& v, const g::Polygon& polygon, int panel, Rgba8 color) {
  for (std::size_t r = 0; r <= polygon.holes.size(); ++r) {
    const g::Ring& ring = r == 0 ? polygon.shell : polygon.holes[r - 1];
    std::vector<Point2i> pixels;
    for (Point2d p : ring) {
      const Point2d q = to_pixels(v, p, panel);
      pixels.push_back({std::int64_t(std::lround(q.x)), std::int64_t(std::lround(q.y))});
    }
    if (!raster::draw_polyline(image, pixels, true, color)) return false;
  }
  return true;
}

// Left: subject filled, window outlined. Right: the pieces, subject and window outlined.
bool draw_pair(const std::string& path, const View& v, const g::MultiPolygon& subject,
               const g::MultiPolygon& window) {
  auto pieces = g::clip_weiler_atherton(subject, window);
  if (!pieces) {
    std::fprintf(stderr, "%s\n", pieces.error().message.c_str());
    return false;
  }
  std::printf("%s: %zu piece(s), area %.4f (subject %.4f, window %.4f)\n", path.c_str(),
              pieces->size(), g::area(*pieces), g::area(subject), g::area(window));
  auto image = Image::create(2 * kPanel, kPanel, kBackground);
  if (!image) return false;
  for (const g::Polygon& p : subject)
    if (!fill(*image, v, p, 0, kSubject) || !outline(*image, v, p, 0, kSubjectLine)) return false;
  for (std::size_t k = 0; k < pieces->size(); ++k)
    if (!fill(*image, v, (*pieces)[k], 1, kPieces[k % std::size(kPieces)])) return false;
  for (const g::Polygon& p : subject)
    if (!outline(*image, v, p, 1, {90, 110, 140, 255})) return false;
  for (int panel = 0; panel < 2; ++panel)
    for (const g::Polygon& p : window)
      if (!outline(*image, v, p, panel, kWindowLine)) return false;
  return io::write_png(*image, path).ok();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "weiler-atherton.png";
  const std::string second = argc > 2 ? argv[2] : "weiler-atherton-degenerate.png";

  // An eight-pointed star with a hexagonal hole, and a comb whose teeth cut it apart.
  g::Polygon star;
  for (int k = 0; k < 16; ++k) {
    const double a = M_PI / 2 + k * M_PI / 8, r = k % 2 ? 2.3 : 4.4;
    star.shell.push_back({5 + r * std::cos(a), 5 + r * std::sin(a)});
  }
  g::Ring hole;
  for (int k = 0; k < 6; ++k) {
    const double a = -k * M_PI / 3;  // clockwise
    hole.push_back({5 + 1.3 * std::cos(a), 5 + 1.3 * std::sin(a)});
  }
  star.holes.push_back(hole);
  const g::MultiPolygon comb{{{{0.8, 0.9},
                               {9.2, 0.9},
                               {9.2, 9.1},
                               {7.6, 9.1},
                               {7.6, 3.2},
                               {6.0, 3.2},
                               {6.0, 9.1},
                               {4.2, 9.1},
                               {4.2, 3.2},
                               {2.6, 3.2},
                               {2.6, 9.1},
                               {0.8, 9.1}},
                              {}}};
  if (!draw_pair(first, {34, {10, 10}}, {star}, comb)) return 1;

  // On the integer grid: a skyline and a staircase sharing their base partly, with vertical
  // edges on each other's edges and a corner of one on an edge of the other.
  const g::MultiPolygon skyline{
      {{{0, 0}, {8, 0}, {8, 3}, {6, 3}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 5}, {0, 5}}, {}}};
  const g::MultiPolygon stairs{
      {{{2, 0}, {9, 0}, {9, 7}, {6, 7}, {6, 4}, {4, 4}, {4, 3}, {2, 3}}, {}}};
  return draw_pair(second, {36, {18, 20}}, skyline, stairs) ? 0 : 1;
}

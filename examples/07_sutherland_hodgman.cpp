// Chapter "clipping polygons", Sutherland-Hodgman: three panels.
//  1. A comb clipped by a rectangle: the three teeth come out as one ring, joined by
//     zero-width edges along the window's bottom edge (red).
//  2. A non-rectangular convex window (a hexagon) clipping a star.
//  3. Why the window must be convex: the stages of an L-shaped window keep only the
//     intersection of its half-planes (blue); the red part of the L is lost.
// Prints what each stage of panel 1's pipeline emitted. Writes sutherland-hodgman.png, or
// the path given as the first argument.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/sutherland_hodgman.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"

using namespace rastrum;
namespace g = rastrum::geometry;

namespace {

constexpr int kPanel = 256;
constexpr Rgba8 kBackground{16, 20, 30, 255};
constexpr Rgba8 kSubject{120, 120, 130, 255};
constexpr Rgba8 kWindow{240, 180, 60, 255};
constexpr Rgba8 kResult{46, 150, 200, 255};
constexpr Rgba8 kResultEdge{170, 230, 255, 255};
constexpr Rgba8 kBridge{255, 60, 60, 255};

Point2i rounded(Point2d p, int panel) {
  return {std::int64_t(std::floor(p.x + 0.5)) + panel * kPanel,
          std::int64_t(std::floor(p.y + 0.5))};
}

bool outline(Image& image, const g::Ring& ring, int panel, Rgba8 color) {
  std::vector<Point2i> points;
  for (Point2d p : ring)
    points.push_back(rounded(p, panel));
  return raster::draw_polyline(image, points, true, color).ok();
}

bool fill(Image& image, const g::MultiPolygon& polygons, int panel, Rgba8 color) {
  for (const g::Polygon& polygon : polygons) {
    std::vector<std::vector<Point2d>> rings{polygon.shell};
    for (const g::Ring& hole : polygon.holes)
      rings.push_back(hole);
    std::vector<raster::Contour> contours;
    for (auto& ring : rings) {
      for (Point2d& p : ring)
        p.x += panel * kPanel;
      contours.push_back(ring);
    }
    if (!raster::fill_polygon(image, contours, color)) return false;
  }
  return true;
}

// Whether output edge k of `ring` runs back over another window edge of the same ring:
// the zero-width edges that join the pieces of a concave subject.
bool is_bridge(const g::Ring& ring, const std::vector<g::EdgeOrigin>& origins, std::size_t k) {
  if (!origins[k].on_window) return false;
  const std::size_t n = ring.size();
  const Point2d a = ring[k], b = ring[(k + 1) % n];
  for (std::size_t j = 0; j < n; ++j) {
    if (j == k || !origins[j].on_window || origins[j].edge != origins[k].edge) continue;
    const Point2d c = ring[j], d = ring[(j + 1) % n];
    // Opposite directions along one line, with overlapping extents.
    const double t0 = dot(b - a, c - a), t1 = dot(b - a, d - a), len = dot(b - a, b - a);
    if (t1 < t0 && std::max(t0, t1) > 0 && std::min(t0, t1) < len) return true;
  }
  return false;
}

bool comb_panel(Image& image) {
  const g::Ring window{{40, 60}, {216, 60}, {216, 170}, {40, 170}};
  const g::Ring comb{{50, 10},  {210, 10}, {210, 30},  {200, 30},  {200, 230}, {170, 230},
                     {170, 30}, {145, 30}, {145, 230}, {115, 230}, {115, 30},  {90, 30},
                     {90, 230}, {60, 230}, {60, 30},   {50, 30}};
  g::ClipOrigins origins;
  auto clipped = g::clip_sutherland_hodgman({{comb, {}}}, window, &origins);
  if (!clipped || clipped->size() != 1) return false;
  if (!fill(image, *clipped, 0, kResult)) return false;
  if (!outline(image, comb, 0, kSubject) || !outline(image, window, 0, kWindow)) return false;
  const g::Ring& ring = (*clipped)[0].shell;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const bool bridge = is_bridge(ring, origins[0][0], k);
    const Point2i a = rounded(ring[k], 0), b = rounded(ring[(k + 1) % ring.size()], 0);
    // Bridges are drawn a pixel below and above the window edge so that they show.
    for (int dy : bridge ? std::vector<int>{-1, 0, 1} : std::vector<int>{0})
      if (!raster::draw_line(image, {a.x, a.y + dy}, {b.x, b.y + dy},
                             bridge ? kBridge : kResultEdge))
        return false;
  }

  auto convex = g::ConvexWindow::create(window);
  if (!convex) return false;
  g::SutherlandHodgmanPipeline pipeline(*convex, true);
  for (Point2d p : comb)
    pipeline.push(p);
  const auto out = pipeline.finish();
  std::printf("comb (%zu vertices) by a rectangle, stage by stage:\n", comb.size());
  for (std::size_t k = 0; k < pipeline.stage_outputs().size(); ++k) {
    std::printf("  stage %zu emitted %zu:", k, pipeline.stage_outputs()[k].size());
    for (Point2d p : pipeline.stage_outputs()[k])
      std::printf(" (%g %g)", p.x, p.y);
    std::printf("\n");
  }
  std::printf("  result: one ring of %zu vertices, area %g\n", ring.size(), g::area(*clipped));
  return out.size() >= ring.size();
}

bool hexagon_panel(Image& image) {
  g::Ring hexagon, star;
  for (int k = 0; k < 6; ++k) {
    const double a = std::numbers::pi / 6 + k * std::numbers::pi / 3;
    hexagon.push_back({128 + 95 * std::cos(a), 128 + 95 * std::sin(a)});
  }
  for (int k = 0; k < 16; ++k) {
    const double a = k * std::numbers::pi / 8, r = k % 2 == 0 ? 120 : 45;
    star.push_back({150 + r * std::cos(a), 110 + r * std::sin(a)});
  }
  auto clipped = g::clip_sutherland_hodgman({{star, {}}}, hexagon);
  if (!clipped) return false;
  std::printf("star (16 vertices) by a hexagon: %zu vertices, area %g\n",
              clipped->empty() ? 0 : (*clipped)[0].shell.size(), g::area(*clipped));
  return fill(image, *clipped, 1, kResult) && outline(image, star, 1, kSubject) &&
         outline(image, hexagon, 1, kWindow) &&
         (clipped->empty() || outline(image, (*clipped)[0].shell, 1, kResultEdge));
}

bool concave_window_panel(Image& image) {
  const g::Ring l_shape{{40, 40}, {216, 40}, {216, 128}, {128, 128}, {128, 216}, {40, 216}};
  const g::Ring square{{30, 30}, {226, 30}, {226, 226}, {30, 226}};
  // The true intersection is the L itself (the square covers it).
  if (!fill(image, {{l_shape, {}}}, 2, {150, 40, 40, 255})) return false;
  g::MultiPolygon current{{square, {}}};
  for (std::size_t k = 0; k < l_shape.size(); ++k) {
    // Stage k keeps the half-plane left of edge k: a large convex window does the same.
    const Point2d a = l_shape[k], b = l_shape[(k + 1) % l_shape.size()];
    const Vec2d u = 10 * (b - a), n = perp(u);
    auto step = g::clip_sutherland_hodgman(current, g::Ring{a - u, b + u, b + u + n, a - u + n});
    if (!step) return false;
    current = *step;
  }
  std::printf("square by the stages of an L window: area %g, the L has %g\n", g::area(current),
              g::area(g::MultiPolygon{{l_shape, {}}}));
  return fill(image, current, 2, kResult) && outline(image, square, 2, kSubject) &&
         outline(image, l_shape, 2, kWindow);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "sutherland-hodgman.png";
  auto image = Image::create(3 * kPanel, kPanel, kBackground);
  if (!image) return 1;
  if (!comb_panel(*image) || !hexagon_panel(*image) || !concave_window_panel(*image)) return 1;
  return io::write_png(*image, path) ? 0 : 1;
}

// The showcase poster. There is no text rendering, so the panels explain themselves by
// layout and colour: cyan is always DDA, amber always midpoint, pink marks where they
// disagree; even-odd sits left of nonzero.
#include "rastrum/scene/showcase.hpp"

#include "rastrum/color/models.hpp"
#include "rastrum/color/perception.hpp"
#include "rastrum/fractal/dimension.hpp"
#include "rastrum/fractal/ifs.hpp"
#include "rastrum/fractal/render.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "scene/showcase_gl_p.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <utility>

namespace rastrum::scene {
namespace {

using raster::Connectivity;

constexpr Rgba8 kBackground{13, 16, 28, 255};
constexpr Rgba8 kCard{22, 27, 45, 255};
constexpr Rgba8 kCardEdge{44, 52, 84, 255};
constexpr Rgba8 kCellOff{31, 37, 61, 255};
constexpr Rgba8 kDda{76, 201, 240, 255};
constexpr Rgba8 kMidpoint{255, 176, 59, 255};
constexpr Rgba8 kDiffer{255, 77, 141, 255};
constexpr Rgba8 kIdeal{255, 255, 255, 190};
constexpr Rgba8 kEvenOdd{114, 239, 221, 255};
constexpr Rgba8 kNonzero{196, 146, 255, 255};
constexpr Rgba8 kRing{92, 104, 150, 255};
constexpr Rgba8 kOutline{235, 238, 255, 110};

// Hue in turns (0..1), full saturation, value v: the fan's and tiling's rainbow.
Rgba8 hsv(double hue, double saturation, double value, std::uint8_t alpha = 255) {
  hue = hue - std::floor(hue);
  const double h = hue * 6.0;
  const int sector = std::min(5, int(h));
  const double f = h - sector;
  const double p = value * (1 - saturation), q = value * (1 - saturation * f),
               t = value * (1 - saturation * (1 - f));
  double r = 0, g = 0, b = 0;
  switch (sector) {
    case 0:
      r = value, g = t, b = p;
      break;
    case 1:
      r = q, g = value, b = p;
      break;
    case 2:
      r = p, g = value, b = t;
      break;
    case 3:
      r = p, g = q, b = value;
      break;
    case 4:
      r = t, g = p, b = value;
      break;
    default:
      r = value, g = p, b = q;
      break;
  }
  auto q8 = [](double x) { return std::uint8_t(std::clamp(std::lround(x * 255.0), 0L, 255L)); };
  return {q8(r), q8(g), q8(b), alpha};
}

void add_polygon(std::vector<Shape>& shapes, std::vector<Point2d> points, Rgba8 color,
                 FillRule rule = FillRule::even_odd) {
  PolygonShape p;
  p.points = std::move(points);
  p.color = color;
  p.fill_rule = rule;
  shapes.emplace_back(std::move(p));
}

// Pixels x0 <= i < x1, y0 <= j < y1 (the fill rule leaves out the top and right edges).
void add_rect(std::vector<Shape>& shapes, double x0, double y0, double x1, double y1, Rgba8 color) {
  add_polygon(shapes, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, color);
}

void add_line(std::vector<Shape>& shapes, Point2i from, Point2i to, Rgba8 color,
              LineAlgorithm algorithm = LineAlgorithm::midpoint) {
  shapes.emplace_back(LineShape{from, to, color, algorithm});
}

void add_polyline(std::vector<Shape>& shapes, std::vector<Point2i> points, bool closed,
                  Rgba8 color) {
  PolylineShape p;
  p.points = std::move(points);
  p.closed = closed;
  p.color = color;
  shapes.emplace_back(std::move(p));
}

std::vector<Point2d> rounded_rect(double x0, double y0, double x1, double y1, double radius) {
  std::vector<Point2d> points;
  constexpr int kSteps = 8;
  const std::array<Point2d, 4> centres = {
      Point2d{x1 - radius, y0 + radius}, Point2d{x1 - radius, y1 - radius},
      Point2d{x0 + radius, y1 - radius}, Point2d{x0 + radius, y0 + radius}};
  for (int corner = 0; corner < 4; ++corner) {
    for (int s = 0; s <= kSteps; ++s) {
      const double a = (corner - 1 + double(s) / kSteps) * std::numbers::pi / 2;
      points.push_back(
          {centres[corner].x + radius * std::cos(a), centres[corner].y + radius * std::sin(a)});
    }
  }
  return points;
}

// A card behind each panel: a rounded rectangle with a one-pixel rim (a closed polyline).
void add_card(std::vector<Shape>& shapes, const PixelRect& r) {
  add_polygon(
      shapes,
      rounded_rect(double(r.xmin), double(r.ymin), double(r.xmax + 1), double(r.ymax + 1), 14),
      kCard);
  std::vector<Point2i> rim;
  for (const Point2d& p :
       rounded_rect(double(r.xmin), double(r.ymin), double(r.xmax), double(r.ymax), 14))
    rim.push_back({std::llround(p.x), std::llround(p.y)});
  rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
  add_polyline(shapes, std::move(rim), true, kCardEdge);
}

// A thin quadrilateral along a segment: the ideal, infinitely precise line made visible.
void add_thin_segment(std::vector<Shape>& shapes, Point2d a, Point2d b, double width, Rgba8 color) {
  const Vec2d d = b - a;
  const double len = length(d);
  if (len == 0) return;
  const Vec2d n = (width / 2 / len) * perp(d);
  add_polygon(shapes, {a - n, b - n, b + n, a + n}, color);
}

// --- (a) DDA next to midpoint on magnified pixel grids ------------------------------------

constexpr int kGridCols = 29, kGridRows = 19, kCell = 15, kCellGap = 2;
// Slope 15/24 puts the ideal line exactly halfway between two pixels at three steps:
// midpoint takes the lower one there, DDA's rounding the upper one.
constexpr Point2i kGridLineFrom{2, 2}, kGridLineTo{26, 17};

std::set<std::pair<std::int64_t, std::int64_t>> grid_pixels(LineAlgorithm algorithm) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  raster::LineOptions options;
  options.algorithm = algorithm;
  auto pixels = raster::line_pixels(kGridLineFrom, kGridLineTo,
                                    PixelRect{0, 0, kGridCols - 1, kGridRows - 1}, options);
  if (pixels)
    for (Point2i p : *pixels)
      out.insert({p.x, p.y});
  return out;
}

// One magnified grid with its origin (bottom-left cell corner) at (ox, oy).
void add_grid(std::vector<Shape>& shapes, int ox, int oy, LineAlgorithm algorithm) {
  const auto mine = grid_pixels(algorithm);
  const auto other =
      grid_pixels(algorithm == LineAlgorithm::dda ? LineAlgorithm::midpoint : LineAlgorithm::dda);
  const Rgba8 lit = algorithm == LineAlgorithm::dda ? kDda : kMidpoint;
  auto cell_x = [&](std::int64_t i) { return double(ox + i * kCell); };
  auto cell_y = [&](std::int64_t j) { return double(oy + j * kCell); };
  const double size = kCell - kCellGap;
  for (int j = 0; j < kGridRows; ++j) {
    for (int i = 0; i < kGridCols; ++i) {
      Rgba8 color = kCellOff;
      if (mine.count({i, j})) color = other.count({i, j}) ? lit : kDiffer;
      add_rect(shapes, cell_x(i), cell_y(j), cell_x(i) + size, cell_y(j) + size, color);
    }
  }
  // Where the other algorithm chose a different pixel, outline its choice.
  for (auto [i, j] : other) {
    if (mine.count({i, j})) continue;
    const auto x0 = std::int64_t(cell_x(i)) - 1, y0 = std::int64_t(cell_y(j)) - 1;
    const auto x1 = x0 + kCell - kCellGap + 1, y1 = y0 + kCell - kCellGap + 1;
    for (int inset = 0; inset < 2; ++inset)
      add_polyline(shapes,
                   {{x0 + inset, y0 + inset},
                    {x1 - inset, y0 + inset},
                    {x1 - inset, y1 - inset},
                    {x0 + inset, y1 - inset}},
                   true, kDiffer);
  }
  // The ideal line through the cell centres (pixel (i, j) is the sample point (i, j)).
  auto centre = [&](Point2i p) { return Point2d{cell_x(p.x) + size / 2, cell_y(p.y) + size / 2}; };
  add_thin_segment(shapes, centre(kGridLineFrom), centre(kGridLineTo), 2.0, kIdeal);
  // A bar under the grid in the algorithm's colour says which grid is which.
  add_rect(shapes, ox, oy - 12, ox + kGridCols * kCell - kCellGap, oy - 6, lit);
}

void panel_line_grids(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const int grid_w = kGridCols * kCell - kCellGap, grid_h = kGridRows * kCell - kCellGap;
  const int width = int(area.xmax - area.xmin + 1), height = int(area.ymax - area.ymin + 1);
  const int gap = (width - 2 * grid_w) / 3;
  const int oy = int(area.ymin) + (height - grid_h) / 2 + 6;
  add_grid(shapes, int(area.xmin) + gap, oy, LineAlgorithm::dda);
  add_grid(shapes, int(area.xmin) + 2 * gap + grid_w, oy, LineAlgorithm::midpoint);
}

// --- (b) a fan of lines in every octant ----------------------------------------------------

void panel_line_fan(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const std::int64_t cx = (area.xmin + area.xmax) / 2, cy = (area.ymin + area.ymax) / 2;
  const double radius = double(std::min(area.xmax - area.xmin, area.ymax - area.ymin)) / 2 - 22;
  constexpr int kSpokes = 72;
  for (int k = 0; k < kSpokes; ++k) {
    const double turn = double(k) / kSpokes;
    const double a = turn * 2 * std::numbers::pi;
    const double r = k % 2 == 0 ? radius : radius * 0.72;
    const Point2i tip{cx + std::llround(r * std::cos(a)), cy + std::llround(r * std::sin(a))};
    // Starting off the centre keeps the hub from becoming a blot of overlapping pixels.
    const Point2i base{cx + std::llround(14 * std::cos(a)), cy + std::llround(14 * std::sin(a))};
    // Alternate the algorithms: both reach every octant.
    add_line(shapes, base, tip, hsv(turn, 0.75, 1.0),
             k % 2 == 0 ? LineAlgorithm::midpoint : LineAlgorithm::dda);
  }
  // A closed polyline ring around the fan.
  std::vector<Point2i> ring;
  constexpr int kRingPoints = 120;
  for (int k = 0; k < kRingPoints; ++k) {
    const double a = double(k) / kRingPoints * 2 * std::numbers::pi;
    ring.push_back({cx + std::llround((radius + 10) * std::cos(a)),
                    cy + std::llround((radius + 10) * std::sin(a))});
  }
  add_polyline(shapes, std::move(ring), true, kRing);
}

// --- (c) fill rules: even-odd left, nonzero right ------------------------------------------

// The star polygon {n/k}: n points on a circle, each joined to the k-th next.
std::vector<Point2d> star(Point2d c, double r, int n, int k, double phase) {
  std::vector<Point2d> points;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * std::numbers::pi * double((i * k) % n) / n;
    points.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return points;
}

// A concave, simple polygon (an arrow with a notch): both rules fill it the same.
std::vector<Point2d> concave(Point2d c, double s) {
  const std::array<Point2d, 9> unit = {Point2d{-1.0, -0.35}, {0.15, -0.35}, {0.15, -0.9},
                                       {1.0, 0.05},          {0.15, 0.9},   {0.15, 0.35},
                                       {-1.0, 0.35},         {-0.55, 0.0},  {-1.0, -0.35}};
  std::vector<Point2d> points;
  for (std::size_t i = 0; i + 1 < unit.size(); ++i)
    points.push_back({c.x + s * unit[i].x, c.y + s * unit[i].y});
  return points;
}

void add_outline(std::vector<Shape>& shapes, const std::vector<Point2d>& polygon) {
  std::vector<Point2i> points;
  for (const Point2d& p : polygon)
    points.push_back({std::llround(p.x), std::llround(p.y)});
  add_polyline(shapes, std::move(points), true, kOutline);
}

void panel_fill_rules(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const double w = double(area.xmax - area.xmin + 1), h = double(area.ymax - area.ymin + 1);
  const double col[2] = {double(area.xmin) + w * 0.27, double(area.xmin) + w * 0.73};
  const double row[3] = {double(area.ymin) + h * 0.82, double(area.ymin) + h * 0.5,
                         double(area.ymin) + h * 0.18};
  const double r = std::min(w * 0.22, h * 0.15);
  const FillRule rules[2] = {FillRule::even_odd, FillRule::nonzero};
  const Rgba8 colors[2] = {kEvenOdd, kNonzero};
  for (int c = 0; c < 2; ++c) {
    const std::vector<Point2d> shapes_in_column[3] = {
        star({col[c], row[0]}, r, 5, 2, std::numbers::pi / 2),
        star({col[c], row[1]}, r, 7, 3, std::numbers::pi / 2), concave({col[c], row[2]}, r)};
    for (const auto& polygon : shapes_in_column) {
      add_polygon(shapes, polygon, colors[c], rules[c]);
      add_outline(shapes, polygon);
    }
  }
  // A divider between the two rules.
  const auto mid = std::int64_t(area.xmin + (area.xmax - area.xmin) / 2);
  add_line(shapes, {mid, area.ymin + 16}, {mid, area.ymax - 16}, kCardEdge);
}

// --- (d) a tiling: triangles that share edges, filled once each ----------------------------

// Small deterministic hash for the jitter (the poster must not depend on a library's RNG).
double jitter(int i, int j, int axis) {
  std::uint32_t h = std::uint32_t(i) * 73856093u ^ std::uint32_t(j) * 19349663u ^
                    std::uint32_t(axis + 1) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return double(h % 1000) / 1000.0 - 0.5;
}

void add_tiling(std::vector<Shape>& shapes, double x0, double y0, double size, bool translucent) {
  constexpr int kN = 6;
  const double step = size / kN;
  auto vertex = [&](int i, int j) {
    // Border vertices stay on the square's sides so that the square itself is tiled.
    const double jx = (i == 0 || i == kN) ? 0 : jitter(i, j, 0) * step * 0.7;
    const double jy = (j == 0 || j == kN) ? 0 : jitter(i, j, 1) * step * 0.7;
    return Point2d{x0 + i * step + jx, y0 + j * step + jy};
  };
  int t = 0;
  for (int j = 0; j < kN; ++j) {
    for (int i = 0; i < kN; ++i) {
      const Point2d a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                    d = vertex(i, j + 1);
      // Alternate the diagonal so that the triangles meet in fans, not only in strips.
      const bool flip = (i + j) % 2 == 1;
      const std::array<std::array<Point2d, 3>, 2> tris =
          flip ? std::array<std::array<Point2d, 3>, 2>{{{a, b, d}, {b, c, d}}}
               : std::array<std::array<Point2d, 3>, 2>{{{a, b, c}, {a, c, d}}};
      for (const auto& tri : tris) {
        const Rgba8 color = translucent ? Rgba8{255, 255, 255, 128}
                                        : hsv(0.53 + 0.47 * jitter(t, 7, 2), 0.55, 0.95);
        add_polygon(shapes, {tri[0], tri[1], tri[2]}, color);
        // The translucent tiling goes through the half-space rasterizer: any pixel it
        // filled twice or missed would show, so the flat grey square shows that both
        // algorithms fill exactly the same pixels.
        if (translucent)
          std::get<PolygonShape>(shapes.back()).algorithm = PolygonAlgorithm::half_space;
        ++t;
      }
    }
  }
}

void panel_tiling(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const double w = double(area.xmax - area.xmin + 1), h = double(area.ymax - area.ymin + 1);
  const double size = std::floor(std::min(w - 48, (h - 60) / 2));
  const double x0 = std::floor(double(area.xmin) + (w - size) / 2);
  const double gap = std::floor((h - 2 * size) / 3);
  // Top: each triangle its own colour. Bottom: every triangle white at 50% alpha, so any
  // pixel filled twice would show brighter and any gap darker; the square is one flat grey.
  add_tiling(shapes, x0, double(area.ymin) + 2 * gap + size, size, false);
  add_tiling(shapes, x0, double(area.ymin) + gap, size, true);
}

// --- (e) fills: 4- and 8-connectivity ---------------------------------------------------

constexpr Rgba8 kFill4{114, 239, 221, 255};
constexpr Rgba8 kFill8{255, 176, 59, 255};
constexpr Rgba8 kCheckerA{58, 68, 110, 255};
constexpr Rgba8 kCheckerB{31, 37, 61, 255};
constexpr Rgba8 kBoundary{235, 238, 255, 255};

// A checkerboard of squares whose same-coloured cells touch only at corners: a 4-connected
// flood fill recolours one cell, an 8-connected one every cell of that colour.
void add_checkerboard(std::vector<Shape>& shapes, int x0, int y0, int cells, int size,
                      Connectivity connectivity, Rgba8 color) {
  for (int r = 0; r < cells; ++r)
    for (int c = 0; c < cells; ++c)
      add_rect(shapes, x0 + c * size, y0 + r * size, x0 + (c + 1) * size, y0 + (r + 1) * size,
               (r + c) % 2 == 0 ? kCheckerA : kCheckerB);
  const std::int64_t mid = cells / 2 * size + size / 2;
  shapes.emplace_back(FloodFillShape{{x0 + mid, y0 + mid}, color, connectivity});
}

// A diamond drawn with 1-pixel lines: its diagonal sides are chains of pixels that touch
// only at corners, a 4-connected boundary. A 4-connected fill stays inside; an 8-connected
// one slips through the diagonal gaps (the notes' caution), here stopped by a clip window.
void add_diamond_fill(std::vector<Shape>& shapes, int cx, int cy, int radius, int box,
                      Connectivity connectivity, Rgba8 color) {
  ClipShape clip;
  clip.xmin = cx - box, clip.ymin = cy - box, clip.xmax = cx + box, clip.ymax = cy + box;
  add_polyline(clip.shapes,
               {{cx, cy - radius}, {cx + radius, cy}, {cx, cy + radius}, {cx - radius, cy}}, true,
               kBoundary);
  clip.shapes.emplace_back(BoundaryFillShape{{cx, cy}, kBoundary, color, connectivity});
  shapes.emplace_back(std::move(clip));
}

void panel_fills(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const int w = int(area.xmax - area.xmin + 1), h = int(area.ymax - area.ymin + 1);
  constexpr int kCells = 5, kSize = 22;
  const int board = kCells * kSize;
  const int gap = (w - 2 * board) / 3;
  const int top = int(area.ymin) + h - 24 - board;
  add_checkerboard(shapes, int(area.xmin) + gap, top, kCells, kSize, Connectivity::four, kFill4);
  add_checkerboard(shapes, int(area.xmin) + 2 * gap + board, top, kCells, kSize,
                   Connectivity::eight, kFill8);
  const int cy = int(area.ymin) + 24 + board / 2;
  add_diamond_fill(shapes, int(area.xmin) + gap + board / 2, cy, 46, board / 2, Connectivity::four,
                   kFill4);
  add_diamond_fill(shapes, int(area.xmin) + 2 * gap + board + board / 2, cy, 46, board / 2,
                   Connectivity::eight, kFill8);
}

// --- (f) clipping: before (faint) and after (bright), the window outlined ----------------

constexpr Rgba8 kFaint{235, 238, 255, 40};
constexpr Rgba8 kWindow{255, 255, 255, 255};
constexpr Rgba8 kClipped{76, 201, 240, 255};
constexpr Rgba8 kClippedWa{196, 146, 255, 255};
constexpr Rgba8 kClippedLine{255, 176, 59, 255};

void add_window_outline(std::vector<Shape>& shapes, double x0, double y0, double x1, double y1) {
  // The pixels just outside the window, so the outline does not hide clipped pixels.
  add_polyline(shapes,
               {{std::int64_t(std::ceil(x0)) - 1, std::int64_t(std::ceil(y0)) - 1},
                {std::int64_t(std::ceil(x1)), std::int64_t(std::ceil(y0)) - 1},
                {std::int64_t(std::ceil(x1)), std::int64_t(std::ceil(y1))},
                {std::int64_t(std::ceil(x0)) - 1, std::int64_t(std::ceil(y1))}},
               true, kWindow);
}

void add_clip_demo(std::vector<Shape>& shapes, double cx, double cy, double scale,
                   PolygonClipAlgorithm polygon_algorithm, raster::LineClipper line_algorithm,
                   Rgba8 color) {
  // A comb: concave, so the window cuts it into several pieces.
  std::vector<Point2d> comb;
  const double teeth = 4;
  comb.push_back({cx - scale, cy - scale});
  comb.push_back({cx + scale, cy - scale});
  for (int t = int(teeth); t > 0; --t) {
    const double x = cx - scale + 2 * scale * t / teeth;
    comb.push_back({x, cy + scale});
    comb.push_back({x - scale / teeth, cy + scale});
    comb.push_back({x - scale / teeth, cy - scale * 0.2});
    comb.push_back({x - 2 * scale / teeth, cy - scale * 0.2});
  }
  comb.pop_back();
  comb.pop_back();
  comb.push_back({cx - scale, cy + scale});
  std::vector<LineShape> lines;
  for (int k = 0; k < 9; ++k) {
    const double a = std::numbers::pi * (0.05 + 0.9 * k / 8.0);
    lines.push_back({{std::llround(cx - 1.3 * scale * std::cos(a)), std::llround(cy - 1.3 * scale)},
                     {std::llround(cx + 1.3 * scale * std::cos(a) * 0.4),
                      std::llround(cy + 1.3 * scale * std::sin(a))},
                     kClippedLine});
  }
  add_polygon(shapes, comb, kFaint);
  for (LineShape l : lines) {
    l.color = kFaint;
    shapes.emplace_back(l);
  }
  ClipShape clip;
  clip.xmin = cx - 0.55 * scale, clip.xmax = cx + 0.75 * scale + 0.5;
  clip.ymin = cy - 0.6 * scale + 0.25, clip.ymax = cy + 0.7 * scale;
  clip.polygon_algorithm = polygon_algorithm;
  clip.line_algorithm = line_algorithm;
  add_polygon(clip.shapes, comb, color);
  for (const LineShape& l : lines)
    clip.shapes.emplace_back(l);
  add_window_outline(shapes, clip.xmin, clip.ymin, clip.xmax, clip.ymax);
  shapes.emplace_back(std::move(clip));
}

void panel_clipping(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const double w = double(area.xmax - area.xmin + 1), h = double(area.ymax - area.ymin + 1);
  const double scale = std::min(w / 4.6, h / 5.2);
  add_clip_demo(shapes, double(area.xmin) + w * 0.5, double(area.ymin) + h * 0.74, scale,
                PolygonClipAlgorithm::sutherland_hodgman, raster::LineClipper::cohen_sutherland,
                kClipped);
  add_clip_demo(shapes, double(area.xmin) + w * 0.5, double(area.ymin) + h * 0.26, scale,
                PolygonClipAlgorithm::weiler_atherton, raster::LineClipper::liang_barsky,
                kClippedWa);
}

// --- (g) transformations of one shape ----------------------------------------------------

// A flag: asymmetric, so reflections and rotations are plain to see.
std::vector<Point2d> flag_shape(double x, double y, double s) {
  return {{x, y},
          {x + 0.22 * s, y},
          {x + 0.22 * s, y + 0.55 * s},
          {x + s, y + 0.78 * s},
          {x + 0.22 * s, y + s},
          {x, y + s}};
}

void add_transformed(std::vector<Shape>& shapes, const std::vector<Point2d>& shape, Mat3 m,
                     Rgba8 color) {
  add_polygon(shapes, shape, kFaint);
  GroupShape group;
  group.transform = m;
  add_polygon(group.shapes, shape, color);
  shapes.emplace_back(std::move(group));
}

void panel_transformations(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const double w = double(area.xmax - area.xmin + 1), h = double(area.ymax - area.ymin + 1);
  const double cell_w = w / 2, cell_h = h / 3, s = std::min(cell_w, cell_h) * 0.42;
  auto cell = [&](int c, int r) {
    return Point2d{double(area.xmin) + cell_w * (c + 0.5), double(area.ymin) + cell_h * (r + 0.5)};
  };
  auto at = [&](Point2d centre) { return flag_shape(centre.x - s / 2, centre.y - s / 2, s); };
  const double kPi = std::numbers::pi;
  // Rotations about the flag's foot by 0, 60, ..., 300 degrees.
  {
    const Point2d c = cell(0, 2);
    const std::vector<Point2d> flag = flag_shape(c.x, c.y, s * 0.8);
    for (int k = 0; k < 6; ++k) {
      const double a = k * kPi / 3, ca = std::cos(a), sa = std::sin(a);
      const Mat3 m =
          Mat3::affine(ca, -sa, c.x - ca * c.x + sa * c.y, sa, ca, c.y - sa * c.x - ca * c.y);
      GroupShape group;
      group.transform = m;
      add_polygon(group.shapes, flag, hsv(k / 6.0, 0.55, 1.0));
      shapes.emplace_back(std::move(group));
    }
  }
  // Uniform scaling about the flag's centre.
  {
    const Point2d c = cell(1, 2);
    add_transformed(shapes, at(c), Mat3::affine(1.6, 0, -0.6 * c.x, 0, 1.6, -0.6 * c.y),
                    hsv(0.1, 0.7, 1.0, 170));
  }
  // Shear along x about the centre line.
  {
    const Point2d c = cell(0, 1);
    add_transformed(shapes, at(c), Mat3::affine(1, 0.8, -0.8 * c.y, 0, 1, 0),
                    hsv(0.35, 0.6, 1.0, 200));
  }
  // Reflection in the vertical line through the centre.
  {
    const Point2d c = cell(1, 1);
    add_transformed(shapes, at(c), Mat3::affine(-1, 0, 2 * c.x, 0, 1, 0), hsv(0.55, 0.6, 1.0, 200));
    add_line(shapes, {std::llround(c.x), std::llround(c.y - s * 0.75)},
             {std::llround(c.x), std::llround(c.y + s * 0.75)}, kCardEdge);
  }
  // Scaling by 1.8 along the diagonal (1, 1), about the centre.
  {
    const Point2d c = cell(0, 0);
    const double k = 1.8 - 1;  // I + (k - 1) u u^T with u = (1, 1) / sqrt 2
    const double a = 1 + k / 2, b = k / 2;
    add_transformed(shapes, at(c),
                    Mat3::affine(a, b, c.x - a * c.x - b * c.y, b, a, c.y - b * c.x - a * c.y),
                    hsv(0.75, 0.5, 1.0, 200));
  }
  // A general affine map: rotate 30 degrees, then scale (1.3, 0.7), then translate.
  {
    const Point2d c = cell(1, 0);
    const double a = kPi / 6, ca = std::cos(a), sa = std::sin(a);
    const Mat3 m = Mat3::affine(1, 0, c.x, 0, 1, c.y) * Mat3::affine(1.3, 0, 0, 0, 0.7, 0) *
                   Mat3::affine(ca, -sa, 0, sa, ca, 0) * Mat3::affine(1, 0, -c.x, 0, 1, -c.y);
    add_transformed(shapes, at(c), m, hsv(0.92, 0.55, 1.0, 200));
  }
}

// --- (h) limited intensities: one picture, eight ways ------------------------------------

Rgba8 srgb8(const color::Triple& srgb, std::uint8_t alpha = 255) {
  auto q8 = [](double x) { return std::uint8_t(std::clamp(std::lround(x * 255.0), 0L, 255L)); };
  return {q8(srgb[0]), q8(srgb[1]), q8(srgb[2]), alpha};
}

// A continuous-tone tile: a grey ramp along the top and a shaded ball on a sky gradient,
// drawn with 1-pixel strips and nested discs so every level between 0 and 255 occurs.
void add_tone_tile(std::vector<Shape>& shapes, int x0, int y0, int w, int h) {
  const int ramp_h = 34;
  for (int i = 0; i < w; ++i) {
    const auto v = std::uint8_t(std::lround(255.0 * i / (w - 1)));
    add_rect(shapes, x0 + i, y0 + h - ramp_h, x0 + i + 1, y0 + h, {v, v, v, 255});
  }
  const int sky_h = h - ramp_h - 4;
  for (int j = 0; j < sky_h; ++j) {
    const double t = double(j) / (sky_h - 1);
    add_rect(shapes, x0, y0 + j, x0 + w, y0 + j + 1,
             srgb8(color::mix_linear({0.05, 0.08, 0.2}, {0.55, 0.75, 0.95}, t)));
  }
  // The ball: discs shrinking towards a highlight up and to the left of the centre, each
  // a little brighter (Lambert-like shading, no lighting model needed).
  const double cx = x0 + w * 0.5, cy = y0 + sky_h * 0.47, radius = std::min(w, sky_h) * 0.42;
  constexpr int kDiscs = 48;
  for (int k = 0; k < kDiscs; ++k) {
    const double t = double(k) / (kDiscs - 1);
    const double r = radius * (1 - 0.96 * t);
    const double hx = cx - radius * 0.35 * t, hy = cy + radius * 0.35 * t;
    const double shade = 0.06 + 0.94 * std::pow(t, 0.8);
    std::vector<Point2d> disc;
    for (int a = 0; a < 64; ++a) {
      const double phi = 2 * std::numbers::pi * a / 64;
      disc.push_back({hx + r * std::cos(phi), hy + r * std::sin(phi)});
    }
    add_polygon(
        shapes, std::move(disc),
        srgb8(color::linear_rgb_to_srgb({0.95 * shade, 0.42 * shade * shade, 0.12 * shade})));
  }
}

void panel_dithering(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  using halftone::DitherMethod;
  struct Tile {
    std::optional<DitherMethod> method;
    halftone::CellOrder order = halftone::CellOrder::clustered;
  };
  const Tile tiles[] = {{std::nullopt},
                        {DitherMethod::threshold},
                        {DitherMethod::halftone},
                        {DitherMethod::ordered},
                        {DitherMethod::random},
                        {DitherMethod::blue_noise},
                        {DitherMethod::floyd_steinberg},
                        {DitherMethod::jarvis_judice_ninke}};
  constexpr int kTiles = int(std::size(tiles)), kInset = 16, kTileGap = 10;
  const int w = int(area.xmax - area.xmin + 1), h = int(area.ymax - area.ymin + 1);
  const int tile_w = (w - 2 * kInset - (kTiles - 1) * kTileGap) / kTiles;
  const int tile_h = h - 2 * kInset;
  for (int t = 0; t < kTiles; ++t) {
    const int x0 = int(area.xmin) + kInset + t * (tile_w + kTileGap), y0 = int(area.ymin) + kInset;
    add_tone_tile(shapes, x0, y0, tile_w, tile_h);
    if (!tiles[t].method) continue;
    DitherShape dither;
    dither.whole_canvas = false;
    dither.xmin = x0, dither.ymin = y0, dither.xmax = x0 + tile_w, dither.ymax = y0 + tile_h;
    dither.spec.method = *tiles[t].method;
    dither.spec.serpentine = *tiles[t].method == DitherMethod::jarvis_judice_ninke;
    shapes.emplace_back(dither);
  }
}

// --- (i) colour models: the HSV hexcone, the RGB cube, CMYK, intensities, mixing ---------

void panel_color_models(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const double x0 = double(area.xmin), y0 = double(area.ymin);
  const double top = double(area.ymax + 1);
  // HSV at full value: hue around the disc, saturation outwards.
  {
    const double cx = x0 + 128, cy = top - 128, radius = 104;
    constexpr int kHues = 90, kRings = 12;
    for (int k = 0; k < kHues; ++k)
      for (int r = 0; r < kRings; ++r) {
        const double a0 = 2 * std::numbers::pi * k / kHues,
                     a1 = 2 * std::numbers::pi * (k + 1) / kHues;
        const double r0 = radius * r / kRings, r1 = radius * (r + 1) / kRings;
        const color::Triple rgb =
            color::hsv_to_srgb({360.0 * (k + 0.5) / kHues, (r + 0.5) / kRings, 1.0});
        add_polygon(shapes,
                    {{cx + r0 * std::cos(a0), cy + r0 * std::sin(a0)},
                     {cx + r1 * std::cos(a0), cy + r1 * std::sin(a0)},
                     {cx + r1 * std::cos(a1), cy + r1 * std::sin(a1)},
                     {cx + r0 * std::cos(a1), cy + r0 * std::sin(a1)}},
                    srgb8(rgb));
      }
  }
  // The RGB cube seen along its grey diagonal: the faces r = 1, g = 1 and b = 1 meet at white.
  {
    const double cx = x0 + 352, cy = top - 136, edge = 98;
    const double c30 = std::cos(std::numbers::pi / 6), s30 = 0.5;
    auto project = [&](double r, double g, double b) {
      return Point2d{cx + (g - r) * c30 * edge, cy + (b - (r + g) * s30) * edge};
    };
    constexpr int kSteps = 12;
    for (int face = 0; face < 3; ++face)
      for (int u = 0; u < kSteps; ++u)
        for (int v = 0; v < kSteps; ++v) {
          auto corner = [&](double a, double b) {
            const double p = a / kSteps, q = b / kSteps;
            return face == 0 ? project(1, p, q) : face == 1 ? project(p, 1, q) : project(p, q, 1);
          };
          const double p = (u + 0.5) / kSteps, q = (v + 0.5) / kSteps;
          const color::Triple rgb = face == 0   ? color::Triple{1, p, q}
                                    : face == 1 ? color::Triple{p, 1, q}
                                                : color::Triple{p, q, 1};
          add_polygon(shapes,
                      {corner(u, v), corner(u + 1, v), corner(u + 1, v + 1), corner(u, v + 1)},
                      srgb8(rgb));
        }
  }
  // CMYK by the notes' rule: each colour above its four plates (C, M, Y, K amounts).
  {
    const color::Triple samples[] = {
        {0.9, 0.45, 0.1}, {0.2, 0.6, 0.35}, {0.3, 0.35, 0.8}, {0.55, 0.5, 0.5}};
    const Rgba8 plates[] = {
        {0, 174, 239, 255}, {236, 0, 140, 255}, {255, 241, 0, 255}, {20, 20, 20, 255}};
    for (int k = 0; k < 4; ++k) {
      const double sx = x0 + 478 + k * 36, sy = top - 70;
      add_rect(shapes, sx, sy, sx + 28, sy + 40, srgb8(samples[k]));
      const auto cmyk = color::cmy_to_cmyk(color::srgb_to_cmy(samples[k]));
      for (int p = 0; p < 4; ++p) {
        const double py = sy - 12 - p * 34;
        add_rect(shapes, sx, py - 26, sx + 28, py, kCellOff);
        add_rect(shapes, sx, py - 26, sx + 28, py - 26 + 26 * cmyk[std::size_t(p)], plates[p]);
      }
    }
  }
  // Intensities: equal ratios (the notes' I0, r I0, ..., 1) above equal differences, both
  // shown in linear light; the ratios look evenly spaced, the differences crowd the top.
  {
    constexpr int kPatches = 16;
    const double bw = 18, bx = x0 + 24, by = y0 + 64;
    auto series = color::intensity_series(0.01, kPatches - 1);
    for (int k = 0; k < kPatches && series; ++k) {
      const double geometric = (*series)[std::size_t(k)];
      const double linear = double(k) / (kPatches - 1);
      const double g = color::srgb_encode(geometric), l = color::srgb_encode(linear);
      add_rect(shapes, bx + k * bw, by + 26, bx + (k + 1) * bw, by + 50, srgb8({g, g, g}));
      add_rect(shapes, bx + k * bw, by, bx + (k + 1) * bw, by + 24, srgb8({l, l, l}));
    }
  }
  // Mixing red and green: in linear light (above) and on the encoded values (below, darker
  // in the middle: combining colours is not linear in the code values).
  {
    const double bx = x0 + 340, by = y0 + 64, bw = 260;
    for (int i = 0; i < int(bw); ++i) {
      const double t = i / (bw - 1);
      add_rect(shapes, bx + i, by + 26, bx + i + 1, by + 50,
               srgb8(color::mix_linear({1, 0, 0}, {0, 1, 0}, t)));
      add_rect(shapes, bx + i, by, bx + i + 1, by + 24,
               srgb8(color::mix_encoded({1, 0, 0}, {0, 1, 0}, t)));
    }
  }
}

// --- (j) the CIE 1931 chromaticity diagram with three gamuts -----------------------------

void panel_chromaticity(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  ChromaticityDiagramShape diagram;
  constexpr int kInset = 10;
  diagram.xmin = area.xmin + kInset, diagram.ymin = area.ymin + kInset;
  diagram.xmax = area.xmax + 1 - kInset, diagram.ymax = area.ymax + 1 - kInset;
  diagram.gamuts = {"rec2020", "adobe-rgb", "srgb"};
  diagram.background = kCard;
  shapes.emplace_back(std::move(diagram));
}

// --- (k) fractals: six attractors, each over a gauge of its dimension ---------------------

// The similarity dimension where every map is a similarity, else a box-counting estimate
// on the deterministic attractor at 512 x 512; nullopt if neither is available.
std::optional<double> attractor_dimension(const fractal::Ifs& ifs, bool& estimated) {
  std::vector<Mat3> maps;
  for (const fractal::IfsMap& m : ifs.maps)
    maps.push_back(m.transform);
  estimated = false;
  if (auto d = fractal::similarity_dimension(maps)) return *d;
  estimated = true;
  auto bounds = fractal::attractor_bounds(ifs);
  if (!bounds) return std::nullopt;
  auto region = fractal::fit(*bounds, 512, 512, fractal::default_region(512, 512));
  if (!region) return std::nullopt;
  auto set = fractal::deterministic_ifs(ifs, *region, {});
  if (!set) return std::nullopt;
  auto count = fractal::box_count(set->set);
  if (!count) return std::nullopt;
  return count->dimension;
}

void panel_fractals(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  const char* presets[] = {"sierpinski", "koch", "dragon", "levy", "tree", "fern"};
  constexpr int kTiles = 6, kInset = 16, kGapX = 12, kGauge = 34;
  const int w = int(area.xmax - area.xmin + 1), h = int(area.ymax - area.ymin + 1);
  const int tile_w = (w - 2 * kInset - (kTiles - 1) * kGapX) / kTiles;
  const int tile_h = h - 2 * kInset - kGauge;
  for (int t = 0; t < kTiles; ++t) {
    auto ifs = fractal::ifs_preset(presets[t]);
    if (!ifs) continue;
    const double x0 = double(area.xmin) + kInset + t * (tile_w + kGapX);
    const double y0 = double(area.ymin) + kInset + kGauge;
    IfsShape shape;
    shape.ifs = *ifs;
    shape.deterministic = t == 0;  // the gasket by the set map, the others by the chaos game
    shape.points = 400'000;
    shape.color = hsv(t / 6.0 + 0.05, 0.55, 1.0);
    shape.whole_canvas = false;
    shape.region = {x0, y0, x0 + tile_w - 1, y0 + tile_h - 1};
    bool estimated = false;
    const std::optional<double> dimension = attractor_dimension(*ifs, estimated);
    shapes.emplace_back(std::move(shape));
    // The gauge: a track from dimension 1 (left) to 2 (right) with ticks at 1, 1.5 and 2,
    // filled up to the attractor's dimension: cyan where it is exact (a similarity
    // dimension), amber where it is a box-counting estimate.
    const double gx0 = x0 + 6, gx1 = x0 + tile_w - 6, gy = double(area.ymin) + kInset + 8;
    add_rect(shapes, gx0, gy, gx1, gy + 10, kCellOff);
    if (dimension) {
      const double t01 = std::clamp(*dimension - 1.0, 0.0, 1.0);
      add_rect(shapes, gx0, gy, gx0 + t01 * (gx1 - gx0), gy + 10, estimated ? kMidpoint : kDda);
    }
    for (double tick : {0.0, 0.5, 1.0}) {
      const auto tx = std::int64_t(std::lround(gx0 + tick * (gx1 - gx0 - 1)));
      add_line(shapes, {tx, std::int64_t(gy) - 4}, {tx, std::int64_t(gy) + 13}, kOutline);
    }
  }
}

// --- (l) 3D: the fixed-function pipeline, lit ------------------------------------------

render3d::Material material(RgbaF ambient, RgbaF diffuse, RgbaF specular, double shininess) {
  render3d::Material m;
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = specular;
  m.shininess = shininess;
  return m;
}

Node3d mesh_node(MeshSpec mesh, const Mat4& transform, const render3d::Material& front) {
  Node3d n;
  n.mesh = std::move(mesh);
  n.transform = transform;
  n.front = front;
  n.back = front;
  return n;
}

// A white key light from the upper left and a warm spot light from the upper right.
std::vector<Light3d> showcase_lights() {
  Light3d key;
  key.direction = {0.5, -0.6, -0.6};
  key.diffuse = {0.8f, 0.8f, 0.8f, 1};
  key.specular = {1, 1, 1, 1};
  Light3d spot;
  spot.type = LightType::spot;
  spot.position = {2.2, 2.6, 2.4};
  spot.spot_direction = {-2.2, -2.8, -2.4};
  spot.spot_cutoff = 16;
  spot.spot_exponent = 10;
  spot.diffuse = {1.0f, 0.6f, 0.25f, 1};
  spot.specular = {1.0f, 0.7f, 0.4f, 1};
  return {key, spot};
}

Scene3dShape scene3d_cell(double x0, double y0, double x1, double y1) {
  Scene3dShape s;
  s.whole_canvas = false;
  s.xmin = std::int64_t(x0);
  s.ymin = std::int64_t(y0);
  s.xmax = std::int64_t(x1);
  s.ymax = std::int64_t(y1);
  s.background = Rgba8{28, 30, 40, 255};
  s.camera.fovy_deg = 32;
  s.camera.eye = {0, 1.4, 5.2};
  s.camera.center = {0, 0, 0};
  s.lights = showcase_lights();
  return s;
}

void panel_3d(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  constexpr int kInset = 16, kGapX = 12, kCells = 4;
  const int w = int(area.xmax - area.xmin + 1), h = int(area.ymax - area.ymin + 1);
  const int cell_w = (w - 2 * kInset - (kCells - 1) * kGapX) / kCells;
  const double y0 = double(area.ymin) + kInset, y1 = double(area.ymin) + h - kInset;
  auto x0 = [&](int k) { return double(area.xmin) + kInset + k * (cell_w + kGapX); };
  const Mat4 poles_up = *render3d::gl_rotate(-90, 1, 0, 0);
  // Flat, Gouraud and Phong shading of one coarse sphere.
  const render3d::ShadeModel models[] = {render3d::ShadeModel::flat, render3d::ShadeModel::smooth,
                                         render3d::ShadeModel::phong};
  for (int k = 0; k < 3; ++k) {
    Scene3dShape s = scene3d_cell(x0(k), y0, x0(k) + cell_w, y1);
    s.shading = models[k];
    s.nodes.push_back(mesh_node(
        SphereMesh{1.05, 14, 9}, poles_up,
        material({0.2f, 0.2f, 0.25f, 1}, {0.3f, 0.45f, 0.85f, 1}, {0.8f, 0.8f, 0.8f, 1}, 40)));
    shapes.emplace_back(std::move(s));
  }
  // Materials and two-sided lighting: a brass teapot, a ruby sphere and an open tube whose
  // inside shows the back material.
  Scene3dShape s = scene3d_cell(x0(3), y0, x0(3) + cell_w, y1);
  s.shading = render3d::ShadeModel::phong;
  s.light_model.two_side = true;
  s.camera.eye = {0, 1.6, 7.0};
  s.nodes.push_back(mesh_node(
      TeapotMesh{0.7, 8}, render3d::gl_translate(-0.15, 0.6, 0),
      material({0.33f, 0.22f, 0.03f, 1}, {0.78f, 0.57f, 0.11f, 1}, {0.99f, 0.94f, 0.81f, 1}, 28)));
  s.nodes.push_back(mesh_node(
      SphereMesh{0.45, 32, 16}, render3d::gl_translate(0.85, -0.8, 0.3),
      material({0.17f, 0.01f, 0.01f, 1}, {0.61f, 0.04f, 0.04f, 1}, {0.73f, 0.63f, 0.63f, 1}, 77)));
  Node3d tube = mesh_node(
      CylinderMesh{0.38, 0.38, 0.9, 32, 1},
      render3d::gl_translate(-0.8, -1.15, 0.3) * *render3d::gl_rotate(-60, 1, 0, 0),
      material({0.1f, 0.1f, 0.1f, 1}, {0.75f, 0.75f, 0.78f, 1}, {0.9f, 0.9f, 0.9f, 1}, 60));
  tube.back = material({0.05f, 0.15f, 0.08f, 1}, {0.2f, 0.7f, 0.35f, 1}, {0.3f, 0.3f, 0.3f, 1}, 20);
  s.nodes.push_back(std::move(tube));
  shapes.emplace_back(std::move(s));
}

// --- Animation: a filmstrip of a skinned arm bending at the elbow ----------------------

// A tube along +y, radius r and length 2 * half, skinned to two joints: "upper" at the
// origin and "lower" at y = half; the weights cross over smoothly near the elbow.
DataMesh skinned_tube(double r, double half, int sides, int rings) {
  auto mesh = std::make_shared<render3d::Mesh>();
  auto weights = std::make_shared<anim::SkinWeights>();
  for (int k = 0; k <= rings; ++k) {
    const double y = 2 * half * k / rings;
    const double u = std::clamp((y - 0.8 * half) / (0.4 * half), 0.0, 1.0);
    const float lower = float(u * u * (3 - 2 * u));
    for (int a = 0; a < sides; ++a) {
      const double angle = 2 * std::numbers::pi * a / sides;
      const double x = std::cos(angle), z = std::sin(angle);
      mesh->positions.insert(mesh->positions.end(), {float(r * x), float(y), float(r * z)});
      mesh->normals.insert(mesh->normals.end(), {float(x), 0.0f, float(z)});
      weights->joints.push_back({0, 1, 0, 0});
      weights->weights.push_back({1 - lower, lower, 0, 0});
    }
  }
  for (int k = 0; k < rings; ++k)
    for (int a = 0; a < sides; ++a) {
      const auto v = [&](int ring, int side) { return std::uint32_t(ring * sides + side % sides); };
      mesh->indices.insert(mesh->indices.end(), {v(k, a), v(k + 1, a + 1), v(k + 1, a)});
      mesh->indices.insert(mesh->indices.end(), {v(k, a), v(k, a + 1), v(k + 1, a + 1)});
    }
  return {mesh, weights};
}

anim::Track turn_about_z(int node, std::initializer_list<std::pair<double, double>> keys) {
  anim::Track track;
  track.node = node;
  track.path = anim::TrackPath::rotation;
  track.interpolation = anim::Interpolation::cubic;
  for (auto [time, degrees] : keys) {
    const anim::Quat q = anim::from_axis_angle(degrees, {0, 0, 1});
    anim::Key key;
    key.time = time;
    key.value = {q.x, q.y, q.z, q.w};
    track.keys.push_back(key);
  }
  anim::set_catmull_rom_tangents(track);
  return track;
}

void panel_animation(std::vector<Shape>& shapes, const PixelRect& area) {
  add_card(shapes, area);
  constexpr int kFrames = 7, kInset = 14, kHole = 8, kHoleGap = 10;
  const Rgba8 film{8, 9, 14, 255}, hole{44, 52, 84, 255};
  const double x0 = double(area.xmin) + kInset, x1 = double(area.xmax + 1) - kInset;
  const double y0 = double(area.ymin) + kInset, y1 = double(area.ymax + 1) - kInset;
  add_rect(shapes, x0, y0, x1, y1, film);
  // Sprocket holes along both edges of the film.
  for (double x = x0 + 6; x + kHole < x1 - 4; x += kHole + kHoleGap) {
    add_polygon(shapes, rounded_rect(x, y0 + 5, x + kHole, y0 + 5 + kHole, 2), hole);
    add_polygon(shapes, rounded_rect(x, y1 - 5 - kHole, x + kHole, y1 - 5, 2), hole);
  }
  const double band = 5 + kHole + 5;
  const double cell_gap = 6;
  const double cell_w = (x1 - x0 - 2 * cell_gap - (kFrames - 1) * cell_gap) / kFrames;
  const DataMesh tube = skinned_tube(0.26, 1.0, 32, 40);
  for (int f = 0; f < kFrames; ++f) {
    const double cx0 = x0 + cell_gap + f * (cell_w + cell_gap);
    Scene3dShape s = scene3d_cell(cx0, y0 + band, cx0 + cell_w, y1 - band);
    s.shading = render3d::ShadeModel::phong;
    s.skinning = anim::SkinningMethod::dual_quaternion;
    s.camera.fovy_deg = 30;
    s.camera.eye = {-0.1, 1.3, 5.6};
    s.camera.center = {-0.1, 1.05, 0};
    Node3d shoulder;  // node 0: the upper joint, slightly raised
    shoulder.name = "upper";
    shoulder.transform = render3d::gl_translate(-0.3, 0.05, 0) * *render3d::gl_rotate(-10, 0, 0, 1);
    Node3d elbow;  // node 1: the lower joint, at the end of the upper bone
    elbow.name = "lower";
    elbow.parent = 0;
    elbow.transform = render3d::gl_translate(0, 1.0, 0);
    s.nodes.push_back(std::move(shoulder));
    s.nodes.push_back(std::move(elbow));
    Node3d arm = mesh_node(
        tube, Mat4::identity(),
        material({0.12f, 0.18f, 0.25f, 1}, {0.30f, 0.72f, 0.86f, 1}, {0.9f, 0.9f, 0.9f, 1}, 50));
    arm.skin = 0;
    s.nodes.push_back(std::move(arm));
    // The tube is modelled with the upper joint at the origin and the lower one a unit up:
    // the inverse bind matrices undo just that, so the shoulder's placement moves it.
    Skin3d skin;
    skin.joints = {0, 1};
    skin.inverse_bind = {Mat4::identity(), render3d::gl_translate(0, -1, 0)};
    s.skins.push_back(std::move(skin));
    // One second of motion; each frame of the strip shows it a sixth of a second later,
    // by starting its copy of the clip that much earlier.
    anim::Clip clip;
    clip.duration = 1;
    clip.start = -double(f) / (kFrames - 1);
    clip.tracks.push_back(turn_about_z(1, {{0, 0}, {0.5, 50}, {1, 95}}));
    clip.tracks.push_back(turn_about_z(0, {{0, 0}, {0.5, -12}, {1, -20}}));
    s.clips.push_back(std::move(clip));
    shapes.emplace_back(std::move(s));
  }
}

constexpr int kMargin = 24;
constexpr int kGap = 20;
constexpr int kTopHeight = 360;
constexpr int kRowHeight = 336;
// Rows from the top of the poster: the line grids, two rows of three panels, the dithering
// strip, then colour.
constexpr int kTopRowBottom = kShowcaseHeight - kMargin - kTopHeight;
constexpr int kRow2Top = kTopRowBottom - kGap - 1;
constexpr int kRow2Bottom = kRow2Top - kRowHeight + 1;
constexpr int kRow3Top = kRow2Bottom - kGap - 1;
constexpr int kRow3Bottom = kRow3Top - kRowHeight + 1;
constexpr int kDitherHeight = 220;
constexpr int kRow4Top = kRow3Bottom - kGap - 1;
constexpr int kRow4Bottom = kRow4Top - kDitherHeight + 1;
constexpr int kRow5Top = kRow4Bottom - kGap - 1;
constexpr int kRow5Bottom = kRow5Top - 360 + 1;
constexpr int kFractalHeight = 300;
constexpr int kRow6Top = kRow5Bottom - kGap - 1;
constexpr int kRow6Bottom = kRow6Top - kFractalHeight + 1;
constexpr int k3dHeight = 300;
constexpr int kRow7Top = kRow6Bottom - kGap - 1;
constexpr int kRow7Bottom = kRow7Top - k3dHeight + 1;
constexpr int kGlHeight = 300;
constexpr int kRow8Top = kRow7Bottom - kGap - 1;
constexpr int kRow8Bottom = kRow8Top - kGlHeight + 1;
constexpr int kAnimHeight = 200;
constexpr int kRow9Top = kRow8Bottom - kGap - 1;
constexpr int kRow9Bottom = kMargin;
static_assert(kRow9Top - kRow9Bottom + 1 == kAnimHeight);
constexpr int kCol1 = kMargin, kCol2 = kMargin + 320 + kGap, kCol3 = kCol2 + 300 + kGap;

const ShowcasePanel kPanels[] = {
    {"lines: DDA and midpoint on a magnified grid",
     {kMargin, kTopRowBottom, kShowcaseWidth - kMargin - 1, kShowcaseHeight - kMargin - 1},
     panel_line_grids},
    {"lines: a fan in every octant", {kCol1, kRow2Bottom, kCol1 + 319, kRow2Top}, panel_line_fan},
    {"polygons: even-odd and nonzero",
     {kCol2, kRow2Bottom, kCol2 + 299, kRow2Top},
     panel_fill_rules},
    {"polygons: a tiling without gaps or overlaps (scanline above, half-space below)",
     {kCol3, kRow2Bottom, kShowcaseWidth - kMargin - 1, kRow2Top},
     panel_tiling},
    {"fills: flood fill and boundary fill, 4- and 8-connected",
     {kCol1, kRow3Bottom, kCol1 + 319, kRow3Top},
     panel_fills},
    {"clipping: Sutherland-Hodgman and Cohen-Sutherland above, Weiler-Atherton and "
     "Liang-Barsky below",
     {kCol2, kRow3Bottom, kCol2 + 299, kRow3Top},
     panel_clipping},
    {"transformations: rotation, scaling, shear, reflection, scaling along a vector, "
     "composition",
     {kCol3, kRow3Bottom, kShowcaseWidth - kMargin - 1, kRow3Top},
     panel_transformations},
    {"limited intensities: the original, then threshold, halftone cells, Bayer 8x8, random, "
     "blue noise, Floyd-Steinberg and serpentine Jarvis-Judice-Ninke, at 2 levels per channel",
     {kMargin, kRow4Bottom, kShowcaseWidth - kMargin - 1, kRow4Top},
     panel_dithering},
    {"colour: the CIE 1931 chromaticity diagram with the Rec. 2020, Adobe RGB and sRGB gamuts",
     {kCol1, kRow5Bottom, kCol1 + 319, kRow5Top},
     panel_chromaticity},
    {"fractals: Sierpinski (deterministic), Koch, Heighway dragon, Levy C curve, tree and fern "
     "(chaos game), each over its dimension from 1 to 2 (cyan exact, amber box-counted)",
     {kMargin, kRow6Bottom, kShowcaseWidth - kMargin - 1, kRow6Top},
     panel_fractals},
    {"3D: flat, Gouraud and Phong shading of one sphere under a key light and a spot light; "
     "brass, ruby and a two-sided open tube (its inside lit with the back material)",
     {kMargin, kRow7Bottom, kShowcaseWidth - kMargin - 1, kRow7Top},
     panel_3d},
    {"colour models: HSV, the RGB cube, CMYK plates, equal-ratio and equal-step intensities, "
     "mixing in linear light and in code values",
     {kCol2, kRow5Bottom, kShowcaseWidth - kMargin - 1, kRow5Top},
     panel_color_models},
    {"animation: a filmstrip of an arm skinned to two joints (dual quaternions), bending at "
     "the elbow along cubic keyframes, a sixth of a second a frame",
     {kMargin, kRow9Bottom, kShowcaseWidth - kMargin - 1, kRow9Top},
     panel_animation},
    {"OpenGL 1.x: a robot arm on the matrix stack in linear fog; antialiased lines and smooth "
     "points blended over a stippled polygon; a lit torus with polygon-offset outlines; a "
     "sphere-mapped torus over a mipmapped floor that mirrors it through the stencil",
     {kMargin, kRow8Bottom, kShowcaseWidth - kMargin - 1, kRow8Top},
     add_card},
};

const PixelRect& gl_panel_area() {
  return kPanels[std::size(kPanels) - 1].area;
}

}  // namespace

std::span<const ShowcasePanel> showcase_panels() {
  return kPanels;
}

Result<Image> render_showcase(const RenderOptions& options) {
  auto image = render_scene(showcase_scene(), options);
  if (!image) return image;
  if (Status s = detail::draw_gl_panel(*image, gl_panel_area()); !s) return make_error(s.message());
  return image;
}

Scene showcase_scene() {
  Scene scene;
  scene.canvas = {kShowcaseWidth, kShowcaseHeight, kBackground};
  for (const ShowcasePanel& panel : kPanels)
    panel.build(scene.shapes, panel.area);
  return scene;
}

}  // namespace rastrum::scene

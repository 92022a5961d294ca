// The showcase poster. There is no text rendering, so the panels explain themselves by
// layout and colour: cyan is always DDA, amber always midpoint, pink marks where they
// disagree; even-odd sits left of nonzero.
#include "rastrum/scene/showcase.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <utility>

namespace rastrum::scene {
namespace {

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

constexpr int kMargin = 24;
constexpr int kTopHeight = 360;
constexpr int kBottomTop = kShowcaseHeight - kMargin - kTopHeight - kMargin - 1;

const ShowcasePanel kPanels[] = {
    {"lines: DDA and midpoint on a magnified grid",
     {kMargin, kShowcaseHeight - kMargin - kTopHeight, kShowcaseWidth - kMargin - 1,
      kShowcaseHeight - kMargin - 1},
     panel_line_grids},
    {"lines: a fan in every octant", {kMargin, kMargin, kMargin + 319, kBottomTop}, panel_line_fan},
    {"polygons: even-odd and nonzero",
     {kMargin + 320 + 20, kMargin, kMargin + 320 + 20 + 299, kBottomTop},
     panel_fill_rules},
    {"polygons: a tiling without gaps or overlaps",
     {kMargin + 320 + 20 + 300 + 20, kMargin, kShowcaseWidth - kMargin - 1, kBottomTop},
     panel_tiling},
};

}  // namespace

std::span<const ShowcasePanel> showcase_panels() {
  return kPanels;
}

Scene showcase_scene() {
  Scene scene;
  scene.canvas = {kShowcaseWidth, kShowcaseHeight, kBackground};
  for (const ShowcasePanel& panel : kPanels)
    panel.build(scene.shapes, panel.area);
  return scene;
}

}  // namespace rastrum::scene

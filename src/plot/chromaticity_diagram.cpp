#include "rastrum/plot/chromaticity_diagram.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "rastrum/color/lab8.hpp"
#include "rastrum/color/models.hpp"
#include "rastrum/core/predicates.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"

namespace rastrum::plot {
namespace {

struct Edge {
  Point2d a, b;
};

constexpr Rgba8 kGridColour{78, 78, 78, 255};
constexpr Rgba8 kAxisColour{150, 150, 150, 255};
// Grid lines over the fill: darkening, so they read on every hue.
constexpr Rgba8 kGridOverFill{0, 0, 0, 48};
constexpr Rgba8 kOutlineColour{235, 235, 235, 255};
constexpr Rgba8 kTickColour{235, 235, 235, 255};
constexpr int kMinorTickPixels = 7, kMajorTickPixels = 15;

Point2i round_pixel(Point2d p) {
  return {static_cast<std::int64_t>(std::lround(p.x)), static_cast<std::int64_t>(std::lround(p.y))};
}

bool on_segment(Point2d a, Point2d b, Point2d p) {
  return orient2d(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// color::inside_horseshoe's rule (closed: on an edge is inside; otherwise the crossing
// number with exact orientations) over the edges whose closed y-range holds p.y, which are
// the only edges that can decide it: the same answer at a few edges per row.
bool inside_row(const std::vector<Edge>& edges, Point2d p) {
  for (const Edge& e : edges)
    if (on_segment(e.a, e.b, p)) return true;
  bool inside = false;
  for (const Edge& e : edges) {
    if ((e.a.y > p.y) == (e.b.y > p.y)) continue;
    const int side = e.a.y < e.b.y ? orient2d(e.a, e.b, p) : orient2d(e.b, e.a, p);
    if (side > 0) inside = !inside;
  }
  return inside;
}

void fill_horseshoe(Image& image, const DiagramFrame& frame) {
  const auto v = color::horseshoe_boundary();
  std::vector<Edge> all;
  for (std::size_t k = 0; k < v.size(); ++k)
    all.push_back({v[k], v[(k + 1) % v.size()]});
  std::vector<Edge> row;
  for (int j = 0; j < image.height(); ++j) {
    const double y = frame.to_xy(0, j).y;
    row.clear();
    for (const Edge& e : all)
      if (std::min(e.a.y, e.b.y) <= y && y <= std::max(e.a.y, e.b.y)) row.push_back(e);
    if (row.empty()) continue;
    for (int i = 0; i < image.width(); ++i) {
      const Point2d xy = frame.to_xy(i, j);
      if (inside_row(row, xy)) image.at(i, j) = displayable_colour(xy);
    }
  }
}

void draw_grid(Image& image, const DiagramFrame& frame, bool over_fill) {
  for (int k = 0; k <= 8; ++k) {
    const double x = k / 10.0;
    const Rgba8 c = over_fill ? kGridOverFill : k == 0 ? kAxisColour : kGridColour;
    (void)raster::draw_line(image, round_pixel(frame.to_pixel({x, 0})),
                            round_pixel(frame.to_pixel({x, 0.9})), c);
  }
  for (int k = 0; k <= 9; ++k) {
    const double y = k / 10.0;
    const Rgba8 c = over_fill ? kGridOverFill : k == 0 ? kAxisColour : kGridColour;
    (void)raster::draw_line(image, round_pixel(frame.to_pixel({0, y})),
                            round_pixel(frame.to_pixel({0.8, y})), c);
  }
}

void draw_outline(Image& image, const DiagramFrame& frame) {
  std::vector<Point2i> points;
  for (const Point2d p : color::horseshoe_boundary())
    points.push_back(round_pixel(frame.to_pixel(p)));
  (void)raster::draw_polyline(image, points, true, kOutlineColour);
}

Point2d locus_pixel(const DiagramFrame& frame, double nm) {
  return frame.to_pixel(*color::spectral_locus_xy(nm));
}

// Ticks every 10 nm from 380 to 700 nm along the outward normal, longer every 50 nm.
void draw_ticks(Image& image, const DiagramFrame& frame, Point2d white) {
  const Point2d w = frame.to_pixel(white);
  for (int nm = 380; nm <= 700; nm += 10) {
    const Point2d p = locus_pixel(frame, nm);
    const double lo = std::max(360.0, nm - 3.0),
                 hi = std::min<double>(color::kLocusRedEndNm, nm + 3.0);
    const Vec2d tangent = locus_pixel(frame, hi) - locus_pixel(frame, lo);
    const Vec2d radial = p - w;
    Vec2d n = std::hypot(tangent.x, tangent.y) > 1.0 ? perp(tangent) : radial;
    if (dot(n, radial) < 0) n = -n;
    const double length = std::hypot(n.x, n.y);
    if (!(length > 0)) continue;
    const double pixels = nm % 50 == 0 ? kMajorTickPixels : kMinorTickPixels;
    const Point2d end = p + (pixels / length) * n;
    (void)raster::draw_line(image, round_pixel(p), round_pixel(end), kTickColour);
  }
}

// A line two pixels wide with a one-pixel border on each side in a contrasting shade, so
// that it reads over every hue of the fill.
void draw_bordered_line(Image& image, Point2d a, Point2d b, Rgba8 colour) {
  const Point2i p = round_pixel(a), q = round_pixel(b);
  const bool shallow = std::llabs(q.x - p.x) >= std::llabs(q.y - p.y);
  const Point2i step = shallow ? Point2i{0, 1} : Point2i{1, 0};
  const bool light = colour.r + colour.g + colour.b > 3 * 128;
  const Rgba8 border = light ? Rgba8{0, 0, 0, 255} : Rgba8{255, 255, 255, 255};
  auto shifted = [&](int k, Rgba8 c) {
    (void)raster::draw_line(image, {p.x + k * step.x, p.y + k * step.y},
                            {q.x + k * step.x, q.y + k * step.y}, c);
  };
  shifted(-1, border);
  shifted(2, border);
  shifted(0, colour);
  shifted(1, colour);
}

void draw_gamut(Image& image, const DiagramFrame& frame, const color::Gamut& g, Rgba8 colour) {
  const Point2d corners[3] = {frame.to_pixel(g.red), frame.to_pixel(g.green),
                              frame.to_pixel(g.blue)};
  for (int k = 0; k < 3; ++k)
    draw_bordered_line(image, corners[k], corners[(k + 1) % 3], colour);
}

void fill_disc(Image& image, Point2d centre, double radius, Rgba8 colour) {
  constexpr int kSides = 24;
  std::array<Point2d, kSides> ring;
  for (int k = 0; k < kSides; ++k) {
    const double a = 2 * std::numbers::pi * k / kSides;
    ring[static_cast<std::size_t>(k)] = {centre.x + radius * std::cos(a),
                                         centre.y + radius * std::sin(a)};
  }
  (void)raster::fill_polygon(image, std::span<const Point2d>(ring), colour);
}

bool finite(Point2d p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

}  // namespace

Result<DiagramFrame> diagram_frame(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    return make_error("diagram size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside 1.." + std::to_string(kMaxImageSide));
  const double view_w = kViewXMax - kViewXMin, view_h = kViewYMax - kViewYMin;
  DiagramFrame f;
  f.scale = std::min(width / view_w, height / view_h);
  // Centre the view; pixel centres span 0..width-1.
  f.origin_i = (width - 1) / 2.0 - f.scale * (kViewXMin + kViewXMax) / 2;
  f.origin_j = (height - 1) / 2.0 - f.scale * (kViewYMin + kViewYMax) / 2;
  return f;
}

Rgba8 displayable_colour(Point2d xy) {
  if (!(xy.y > 0) || !finite(xy)) return {0, 0, 0, 255};
  const color::Triple xyz{xy.x / xy.y, 1.0, (1 - xy.x - xy.y) / xy.y};
  color::Triple rgb = color::xyz_to_linear_rgb(xyz);
  for (double& c : rgb)
    c = std::max(c, 0.0);
  const double peak = std::max({rgb[0], rgb[1], rgb[2]});
  if (!(peak > 0) || !std::isfinite(peak)) return {0, 0, 0, 255};
  return {color::srgb8_encode(rgb[0] / peak), color::srgb8_encode(rgb[1] / peak),
          color::srgb8_encode(rgb[2] / peak), 255};
}

Rgba8 gamut_outline_colour(std::size_t k) {
  static constexpr std::array<Rgba8, 6> kPalette = {{{0, 0, 0, 255},
                                                     {255, 255, 255, 255},
                                                     {255, 40, 200, 255},
                                                     {0, 90, 255, 255},
                                                     {255, 150, 0, 255},
                                                     {0, 170, 90, 255}}};
  return kPalette[k % kPalette.size()];
}

Result<Image> chromaticity_diagram(const DiagramOptions& options) {
  auto frame = diagram_frame(options.width, options.height);
  if (!frame) return frame.error();
  if (!finite(options.white)) return make_error("the white point is not finite");
  for (const color::Gamut& g : options.gamuts)
    if (!finite(g.red) || !finite(g.green) || !finite(g.blue))
      return make_error("gamut " + g.name + " has a non-finite primary");
  auto image = Image::create(options.width, options.height, options.background);
  if (!image) return image.error();
  draw_grid(*image, *frame, false);
  fill_horseshoe(*image, *frame);
  draw_grid(*image, *frame, true);
  draw_outline(*image, *frame);
  draw_ticks(*image, *frame, options.white);
  for (std::size_t k = 0; k < options.gamuts.size(); ++k)
    draw_gamut(*image, *frame, options.gamuts[k], gamut_outline_colour(k));
  const Point2d w = frame->to_pixel(options.white);
  fill_disc(*image, w, 6.5, {0, 0, 0, 255});
  fill_disc(*image, w, 3.0, {255, 255, 255, 255});
  fill_disc(*image, w, 1.0, {0, 0, 0, 255});
  return image;
}

}  // namespace rastrum::plot

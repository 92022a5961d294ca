// Rendering a validated scene with the raster and geometry modules.
//
// "group" and "clip" are walked with an explicit stack of frames, each holding the
// transform and clip window that its shapes are drawn under, so nesting never recurses.
#include "rastrum/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "rastrum/color/cie.hpp"
#include "rastrum/fractal/render.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/transform2d.hpp"
#include "rastrum/plot/chromaticity_diagram.hpp"
#include "scene/scene3d_p.hpp"

namespace rastrum::scene {
namespace {

// What the shapes of a frame are drawn under.
struct Context {
  Mat3 transform = Mat3::identity();
  bool transformed = false;
  bool clipped = false;
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;  // the window, nested windows intersected
  raster::LineClipper line_clipper = raster::LineClipper::cohen_sutherland;
  PolygonClipAlgorithm polygon_clipper = PolygonClipAlgorithm::sutherland_hodgman;
};

std::string format_point(double x, double y) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", x, y);
  return buf;
}

// An integer point under the context's transform, rounded halves upward (the scene
// format's rule for line end points), and checked against the range lines accept.
Result<Point2i> transform_integer(const Context& c, Point2i p, std::string_view what) {
  if (!c.transformed) return p;
  const Point2d q = geometry::apply(c.transform, Point2d{double(p.x), double(p.y)});
  const double x = std::floor(q.x + 0.5), y = std::floor(q.y + 0.5);
  constexpr double kMax = double(raster::kMaxLineCoordinate);
  if (!(std::fabs(x) <= kMax && std::fabs(y) <= kMax))
    return make_error(std::string(what) + " " + format_point(double(p.x), double(p.y)) +
                      " moves to " + format_point(q.x, q.y) + ", outside [-2^31, 2^31]");
  return Point2i{std::int64_t(x), std::int64_t(y)};
}

// Pixels i with lo <= i <= hi (lines) or lo <= i < hi (areas), as a closed integer range
// clamped to [0, size - 1]; empty when first > last.
struct PixelRange {
  int first, last;
};
PixelRange line_range(double lo, double hi, int size) {
  const double first = std::max(std::ceil(lo), 0.0), last = std::min(std::floor(hi), size - 1.0);
  if (first > last) return {1, 0};
  return {int(first), int(last)};
}
PixelRange area_range(double lo, double hi, int size) {
  const double first = std::max(std::ceil(lo), 0.0), last = std::min(std::ceil(hi) - 1, size - 1.0);
  if (first > last) return {1, 0};
  return {int(first), int(last)};
}

// The pixels a clipped line may draw, or the whole image.
PixelRect line_clip(const Image& image, const Context& c) {
  if (!c.clipped) return image.bounds();
  const PixelRange x = line_range(c.xmin, c.xmax, image.width());
  const PixelRange y = line_range(c.ymin, c.ymax, image.height());
  return {x.first, y.first, x.last, y.last};
}
// The pixels a clipped area (polygon, fill) may cover, or the whole image.
PixelRect area_clip(const Image& image, const Context& c) {
  if (!c.clipped) return image.bounds();
  const PixelRange x = area_range(c.xmin, c.xmax, image.width());
  const PixelRange y = area_range(c.ymin, c.ymax, image.height());
  return {x.first, y.first, x.last, y.last};
}

Status draw_line_shape(Image& image, const LineShape& s, const Context& c) {
  auto from = transform_integer(c, s.from, "end point");
  if (!from) return from.error();
  auto to = transform_integer(c, s.to, "end point");
  if (!to) return to.error();
  raster::LineOptions options;
  options.algorithm = s.algorithm;
  options.clipper = c.line_clipper;
  const PixelRect clip = line_clip(image, c);
  if (clip.empty()) return {};
  return raster::draw_line(image, *from, *to, s.color, options, clip);
}

Status draw_polyline_shape(Image& image, const PolylineShape& s, const Context& c) {
  std::vector<Point2i> points;
  points.reserve(s.points.size());
  for (Point2i p : s.points) {
    auto q = transform_integer(c, p, "point");
    if (!q) return q.error();
    points.push_back(*q);
  }
  const PixelRect clip = line_clip(image, c);
  if (clip.empty()) return {};
  raster::LineOptions options;
  options.algorithm = s.algorithm;
  options.clipper = c.line_clipper;
  return raster::draw_polyline(image, points, s.closed, s.color, options, clip);
}

// A clipped polygon is cut by the chosen clipper to the window widened to pixel borders
// (half-integers: no sample point lies on a cut), then filled from edge pieces whose
// supports are the original edges, so rounded intersection points move no crossing and
// the pixels are exactly the unclipped polygon's inside the window.
Status draw_polygon_shape(Image& image, const PolygonShape& s, const Context& c) {
  std::vector<Point2d> points = s.points;
  if (c.transformed) {
    for (Point2d& p : points) {
      const Point2d q = geometry::apply(c.transform, p);
      if (!std::isfinite(q.x) || !std::isfinite(q.y))
        return make_error("point " + format_point(p.x, p.y) +
                          " moves to a non-finite position under the transform");
      p = q;
    }
  }
  raster::PolygonOptions options;
  options.rule = s.fill_rule;
  options.algorithm = s.algorithm;
  if (!c.clipped)
    return raster::fill_polygon(image, std::span<const Point2d>(points), s.color, options);

  const PixelRect pixels = area_clip(image, c);
  if (pixels.empty()) return {};
  const double x0 = pixels.xmin - 0.5, y0 = pixels.ymin - 0.5;
  const double x1 = pixels.xmax + 0.5, y1 = pixels.ymax + 0.5;
  const std::vector<Point2d> window = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  const geometry::MultiPolygon subject = {{points, {}}};
  geometry::ClipOrigins origins;
  Result<geometry::MultiPolygon> clipped = make_error("");
  if (c.polygon_clipper == PolygonClipAlgorithm::weiler_atherton) {
    clipped = geometry::clip_weiler_atherton(subject, {{window, {}}}, &origins);
  }
  // Weiler-Atherton takes simple polygons only; any other polygon (self-intersecting,
  // with repeated points) is clipped by Sutherland-Hodgman, which keeps its winding
  // numbers inside the (convex) window and so its pixels under either fill rule.
  if (!clipped) {
    origins.clear();
    clipped = geometry::clip_sutherland_hodgman(subject, window, &origins);
    if (!clipped) return make_error("cannot clip the polygon: " + clipped.error().message);
  }

  std::vector<raster::EdgePiece> pieces;
  const std::size_t n = points.size();
  for (std::size_t p = 0; p < clipped->size(); ++p) {
    const geometry::Polygon& polygon = (*clipped)[p];
    for (std::size_t r = 0; r <= polygon.holes.size(); ++r) {
      const geometry::Ring& ring = r == 0 ? polygon.shell : polygon.holes[r - 1];
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const geometry::EdgeOrigin o = origins[p][r][k];
        const std::vector<Point2d>& source = o.on_window ? window : points;
        const std::size_t m = o.on_window ? window.size() : n;
        pieces.push_back(
            {ring[k], ring[(k + 1) % ring.size()], source[o.edge % m], source[(o.edge + 1) % m]});
      }
    }
  }
  const Rgba8 color = s.color;
  Rgba8* const base = image.pixels().data();
  const std::size_t stride = std::size_t(image.stride());
  return raster::scan_edges(pieces, pixels, options, [&](raster::Span span) {
    Rgba8* row = base + std::size_t(span.y) * stride;
    for (int i = span.x0; i < span.x1; ++i)
      put_pixel(row[i], color);
  });
}

// The seed under the context, checked against the canvas; false when a clip window
// leaves it out (the fill then draws nothing).
Result<bool> place_seed(const Image& image, const Context& c, Point2i& seed, PixelRect& limit) {
  auto moved = transform_integer(c, seed, "seed");
  if (!moved) return moved.error();
  seed = *moved;
  if (!image.bounds().contains(seed.x, seed.y))
    return make_error("seed [" + std::to_string(seed.x) + ", " + std::to_string(seed.y) +
                      "] is outside the canvas (" + std::to_string(image.width()) + " x " +
                      std::to_string(image.height()) + ")");
  limit = area_clip(image, c);
  return limit.contains(seed.x, seed.y);
}

Status draw_flood_fill(Image& image, const FloodFillShape& s, const Context& c) {
  Point2i seed = s.seed;
  PixelRect limit;
  auto inside = place_seed(image, c, seed, limit);
  if (!inside) return inside.error();
  if (!*inside) return {};
  return raster::flood_fill(image, seed, s.color, s.connectivity, limit);
}

Status draw_boundary_fill(Image& image, const BoundaryFillShape& s, const Context& c) {
  Point2i seed = s.seed;
  PixelRect limit;
  auto inside = place_seed(image, c, seed, limit);
  if (!inside) return inside.error();
  if (!*inside) return {};
  return raster::boundary_fill(image, seed, s.boundary, s.color, s.connectivity, limit);
}

// The region's pixels (and the clip window's, when inside a clip) are copied out, reduced
// and copied back, so the method sees the region as an image of its own: error diffusion
// starts at its top row, ordered dithering's tiles start at its corner.
Status draw_dither(Image& image, const DitherShape& s, const Context& c) {
  PixelRect r = area_clip(image, c);
  if (!s.whole_canvas) {
    const PixelRange x = area_range(s.xmin, s.xmax, image.width());
    const PixelRange y = area_range(s.ymin, s.ymax, image.height());
    r.xmin = std::max<std::int64_t>(r.xmin, x.first),
    r.xmax = std::min<std::int64_t>(r.xmax, x.last);
    r.ymin = std::max<std::int64_t>(r.ymin, y.first),
    r.ymax = std::min<std::int64_t>(r.ymax, y.last);
  }
  if (r.empty()) return halftone::check_spec(s.spec);
  const int w = int(r.xmax - r.xmin + 1), h = int(r.ymax - r.ymin + 1);
  auto region = Image::create(w, h);
  if (!region) return region.error();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      region->at(i, j) = image.at(int(r.xmin) + i, int(r.ymin) + j);
  if (Status status = halftone::dither(*region, s.spec); !status) return status;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      image.at(int(r.xmin) + i, int(r.ymin) + j) = region->at(i, j);
  return {};
}

// The diagram is drawn at the region's full size and copied in, so a clip window crops it
// rather than squeezing it.
Status draw_chromaticity_diagram(Image& image, const ChromaticityDiagramShape& s,
                                 const Context& c) {
  // The picture is made whole before it is cropped, so its size is bounded by the canvas's
  // rather than left to the region (a huge region on a small canvas would cost gigabytes).
  if (s.xmax - s.xmin > 2 * std::int64_t(image.width()) ||
      s.ymax - s.ymin > 2 * std::int64_t(image.height()))
    return make_error("the diagram's region is more than twice the canvas's size");
  plot::DiagramOptions options;
  options.width = int(s.xmax - s.xmin);
  options.height = int(s.ymax - s.ymin);
  options.background = s.background;
  for (const std::string& name : s.gamuts)
    options.gamuts.push_back(*color::find_gamut(name));
  PixelRect r = area_clip(image, c);
  r.xmin = std::max(r.xmin, s.xmin), r.xmax = std::min(r.xmax, s.xmax - 1);
  r.ymin = std::max(r.ymin, s.ymin), r.ymax = std::min(r.ymax, s.ymax - 1);
  if (r.empty()) return {};
  auto diagram = plot::chromaticity_diagram(options);
  if (!diagram) return diagram.error();
  for (std::int64_t j = r.ymin; j <= r.ymax; ++j)
    for (std::int64_t i = r.xmin; i <= r.xmax; ++i)
      put_pixel(image.at(int(i), int(j)), diagram->at(int(i - s.xmin), int(j - s.ymin)));
  return {};
}

// The attractor is fitted to the region in canvas pixels, drawn into a canvas-sized
// picture and put over the canvas where the clip allows.
Status draw_ifs(Image& image, const IfsShape& s, const Context& c) {
  auto bounds = fractal::attractor_bounds(s.ifs);
  if (!bounds) return bounds.error();
  const std::array<double, 4> region =
      s.whole_canvas ? fractal::default_region(image.width(), image.height()) : s.region;
  auto fitted = fractal::fit(*bounds, image.width(), image.height(), region);
  if (!fitted) return fitted.error();
  fractal::ColorOptions colors;
  colors.color = s.color;
  Result<Image> picture = make_error("");
  if (s.deterministic) {
    fractal::DeterministicOptions options;
    options.iterations = s.iterations;
    auto set = fractal::deterministic_ifs(s.ifs, *fitted, options);
    if (!set) return set.error();
    picture = fractal::colorize(set->set, colors);
  } else {
    fractal::ChaosOptions options;
    options.points = s.points;
    options.warmup = s.warmup;
    options.seed = s.seed;
    options.weights = s.weights;
    auto density = fractal::chaos_game(s.ifs, *fitted, options);
    if (!density) return density.error();
    picture = fractal::colorize(*density, colors);
  }
  if (!picture) return picture.error();
  const PixelRect r = area_clip(image, c);
  for (std::int64_t j = r.ymin; j <= r.ymax; ++j)
    for (std::int64_t i = r.xmin; i <= r.xmax; ++i) {
      const Rgba8 p = picture->at(int(i), int(j));
      if (p.a != 0) put_pixel(image.at(int(i), int(j)), p);
    }
  return {};
}

struct Frame {
  std::span<const Shape> shapes;
  std::size_t next;
  Context context;
};

// Draws `root` and everything nested in it, children in order, depth first. Errors name
// the nested place below `prefix`, e.g. "shapes[2].shapes[0]: ...".
// `threads` goes to the 3D renderer; `time` is the scene time of animated shapes.
Status draw_tree(Image& image, const Shape& root, const std::string& prefix, int threads,
                 double time) {
  std::vector<Frame> stack;
  stack.push_back({std::span<const Shape>(&root, 1), 0, Context{}});
  while (!stack.empty()) {
    Frame& frame = stack.back();
    if (frame.next == frame.shapes.size()) {
      stack.pop_back();
      continue;
    }
    const Shape& shape = frame.shapes[frame.next++];
    const Context context = frame.context;  // copied: push_back below may move the frame
    Status status = std::visit(
        [&](const auto& s) -> Status {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, LineShape>) {
            return draw_line_shape(image, s, context);
          } else if constexpr (std::is_same_v<T, PolylineShape>) {
            return draw_polyline_shape(image, s, context);
          } else if constexpr (std::is_same_v<T, PolygonShape>) {
            return draw_polygon_shape(image, s, context);
          } else if constexpr (std::is_same_v<T, FloodFillShape>) {
            return draw_flood_fill(image, s, context);
          } else if constexpr (std::is_same_v<T, BoundaryFillShape>) {
            return draw_boundary_fill(image, s, context);
          } else if constexpr (std::is_same_v<T, DitherShape>) {
            return draw_dither(image, s, context);
          } else if constexpr (std::is_same_v<T, ChromaticityDiagramShape>) {
            return draw_chromaticity_diagram(image, s, context);
          } else if constexpr (std::is_same_v<T, IfsShape>) {
            return draw_ifs(image, s, context);
          } else if constexpr (std::is_same_v<T, Scene3dShape>) {
            // Like a dither region, groups do not move it; clips narrow it.
            return draw_scene3d(image, s, area_clip(image, context), threads, time);
          } else if constexpr (std::is_same_v<T, ClipShape>) {
            Context inner = context;
            inner.line_clipper = s.line_algorithm;
            inner.polygon_clipper = s.polygon_algorithm;
            if (inner.clipped) {
              inner.xmin = std::max(inner.xmin, s.xmin), inner.ymin = std::max(inner.ymin, s.ymin);
              inner.xmax = std::min(inner.xmax, s.xmax), inner.ymax = std::min(inner.ymax, s.ymax);
            } else {
              inner.clipped = true;
              inner.xmin = s.xmin, inner.ymin = s.ymin, inner.xmax = s.xmax, inner.ymax = s.ymax;
            }
            stack.push_back({s.shapes, 0, inner});
            return {};
          } else {
            static_assert(std::is_same_v<T, GroupShape>);
            Context inner = context;
            // Inside a group a point p goes to M p first; enclosing transforms act after.
            inner.transform = context.transform * s.transform;
            inner.transformed = true;
            stack.push_back({s.shapes, 0, inner});
            return {};
          }
        },
        shape);
    if (!status) {
      std::string path = prefix;
      for (std::size_t level = 1; level < stack.size(); ++level) {
        // A frame past the failing one (pushed by it) cannot exist: failures push nothing.
        if (!path.empty()) path.push_back('.');
        path.append("shapes[").append(std::to_string(stack[level].next - 1)).push_back(']');
      }
      if (path.empty()) return status;
      return make_error(path + ": " + status.message());
    }
  }
  return {};
}

}  // namespace

bool operator==(const ClipShape& a, const ClipShape& b) {
  return a.xmin == b.xmin && a.ymin == b.ymin && a.xmax == b.xmax && a.ymax == b.ymax &&
         a.line_algorithm == b.line_algorithm && a.polygon_algorithm == b.polygon_algorithm &&
         a.shapes == b.shapes;
}

bool operator==(const IfsShape& a, const IfsShape& b) {
  auto same_maps = [](const fractal::Ifs& x, const fractal::Ifs& y) {
    if (x.maps.size() != y.maps.size() || x.condensation != y.condensation) return false;
    for (std::size_t k = 0; k < x.maps.size(); ++k)
      if (!(x.maps[k].transform == y.maps[k].transform) ||
          x.maps[k].probability != y.maps[k].probability)
        return false;
    return true;
  };
  return same_maps(a.ifs, b.ifs) && a.deterministic == b.deterministic && a.points == b.points &&
         a.iterations == b.iterations && a.warmup == b.warmup && a.seed == b.seed &&
         a.weights == b.weights && a.color == b.color && a.whole_canvas == b.whole_canvas &&
         a.region == b.region;
}

bool operator==(const GroupShape& a, const GroupShape& b) {
  return a.transform == b.transform && a.shapes == b.shapes;
}

Status draw_shape(Image& image, const Shape& shape) {
  return draw_tree(image, shape, "", 0, 0);
}

namespace {

double shapes_end(const std::vector<Shape>& shapes) {
  double end = 0;
  std::vector<const std::vector<Shape>*> pending = {&shapes};
  while (!pending.empty()) {
    const std::vector<Shape>* list = pending.back();
    pending.pop_back();
    for (const Shape& shape : *list) {
      if (const auto* clip = std::get_if<ClipShape>(&shape)) pending.push_back(&clip->shapes);
      if (const auto* group = std::get_if<GroupShape>(&shape)) pending.push_back(&group->shapes);
      if (const auto* s3 = std::get_if<Scene3dShape>(&shape))
        end = std::max(end, animation_end(*s3));
    }
  }
  return end;
}

}  // namespace

double scene_duration(const Scene& scene) {
  if (scene.animation.duration) return *scene.animation.duration;
  return shapes_end(scene.shapes);
}

std::int64_t frame_count(const Scene& scene) {
  const double frames = std::round(scene_duration(scene) * scene.animation.fps);
  if (!(frames >= 1)) return 1;
  return frames >= double(kMaxFrames) ? kMaxFrames : std::int64_t(frames);
}

double frame_time(const Scene& scene, std::int64_t frame) {
  return double(frame) / scene.animation.fps;
}

Result<Image> render_scene(const Scene& scene, const RenderOptions& options) {
  auto image = Image::create(scene.canvas.width, scene.canvas.height, scene.canvas.background);
  if (!image) return make_error("canvas: " + image.error().message);
  const std::size_t total = scene.shapes.size();
  for (std::size_t i = 0; i < total; ++i) {
    if (auto status = draw_tree(*image, scene.shapes[i], "shapes[" + std::to_string(i) + "]",
                                options.threads, options.time);
        !status)
      return status.error();
    if (options.progress) options.progress(i + 1, total);
  }
  return image;
}

}  // namespace rastrum::scene

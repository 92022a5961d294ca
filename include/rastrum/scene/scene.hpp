// The scene model of the scene format (version 1) and its JSON loader and renderer.
//
// A scene is a canvas and a list of shapes drawn in order, later over earlier. The loader
// checks everything a renderer relies on, so a Scene that parse_scene returns renders
// without surprises; errors name the file and the place in it, e.g.
//   scene.json: shapes[3].points[2]: expected [x, y], got "12"
// The JSON library is a private dependency of this module: nothing here exposes it.
//
// Decisions the format leaves open, as the loader implements them:
// - "canvas" with "width" and "height" is required; "background" defaults to "#000000".
//   "shapes" may be left out (an empty canvas).
// - Defaults: "color" "#ffffff"; line/polyline "algorithm" "midpoint"; polyline "closed"
//   false; polygon "fill_rule" "even-odd" and "algorithm" "scanline"; fill "connectivity"
//   4; clip "line_algorithm" "cohen-sutherland" and "polygon_algorithm"
//   "sutherland-hodgman"; a group's "transform" the identity.
// - "clip" and "group" nest up to kMaxNesting levels (deeper is an error, not a stack
//   overflow). A clip window is in canvas coordinates: groups around it do not move it,
//   and nested windows intersect.
// - A fill's seed is a pixel [i, j]; under a group it is transformed and rounded like a
//   line end point. A seed outside the canvas is an error; one outside an enclosing clip
//   window fills nothing. Inside a clip, a fill reads and writes only the window's pixels
//   (xmin <= i < xmax, ymin <= j < ymax, as for polygons).
// - Integers (sizes, line coordinates, colour channels) may be written as reals when their
//   value is whole (3.0, 1e3): JSON does not tell the two apart.
// - Unknown keys and duplicate keys are errors (both would otherwise be silently ignored).
// - Numbers beyond the range of a double (1e999) are errors, reported at their place.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/fractal/ifs.hpp"
#include "rastrum/halftone/method.hpp"
#include "rastrum/raster/fill.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"
#include "rastrum/scene/scene3d.hpp"

namespace rastrum::scene {

using raster::FillRule;
using raster::LineAlgorithm;

using raster::PolygonAlgorithm;

inline constexpr Rgba8 kDefaultBackground{0, 0, 0, 255};
inline constexpr Rgba8 kDefaultColor{255, 255, 255, 255};

struct Canvas {
  int width = 256;
  int height = 256;
  Rgba8 background = kDefaultBackground;
  friend bool operator==(const Canvas&, const Canvas&) = default;
};

// "type": "line". End points are integers in [-2^31, 2^31].
struct LineShape {
  Point2i from, to;
  Rgba8 color = kDefaultColor;
  LineAlgorithm algorithm = LineAlgorithm::midpoint;
  friend bool operator==(const LineShape&, const LineShape&) = default;
};

// "type": "polyline": consecutive lines, each shared vertex drawn once; `closed` adds the
// line from the last point back to the first. At least one point.
struct PolylineShape {
  std::vector<Point2i> points;
  bool closed = false;
  Rgba8 color = kDefaultColor;
  LineAlgorithm algorithm = LineAlgorithm::midpoint;
  friend bool operator==(const PolylineShape&, const PolylineShape&) = default;
};

// "type": "polygon": one closed contour of at least 3 finite points, filled.
struct PolygonShape {
  std::vector<Point2d> points;
  Rgba8 color = kDefaultColor;
  FillRule fill_rule = FillRule::even_odd;
  PolygonAlgorithm algorithm = PolygonAlgorithm::scanline;
  friend bool operator==(const PolygonShape&, const PolygonShape&) = default;
};

// "type": "flood_fill": recolours the connected region of the seed pixel's colour.
struct FloodFillShape {
  Point2i seed;
  Rgba8 color = kDefaultColor;
  raster::Connectivity connectivity = raster::Connectivity::four;
  friend bool operator==(const FloodFillShape&, const FloodFillShape&) = default;
};

// "type": "boundary_fill": fills from the seed up to pixels of the boundary colour.
struct BoundaryFillShape {
  Point2i seed;
  Rgba8 boundary = kDefaultColor;
  Rgba8 color = kDefaultColor;
  raster::Connectivity connectivity = raster::Connectivity::four;
  friend bool operator==(const BoundaryFillShape&, const BoundaryFillShape&) = default;
};

// "type": "dither": reduces the pixels already drawn in a region of the canvas to a few
// intensities with any method of the halftone module (the keys are the command line's
// options: "method", "levels", "cell", "cell_order", "diffuse_cells", "matrix",
// "noise_size", "seed", "serpentine", "linear"). The region [xmin, ymin, xmax, ymax] is in
// canvas pixels, xmin <= i < xmax and ymin <= j < ymax as for a clip window; groups do not
// move it, clips narrow it; by default it is the whole canvas.
struct DitherShape {
  bool whole_canvas = true;
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  halftone::DitherSpec spec;
  friend bool operator==(const DitherShape&, const DitherShape&) = default;
};

// "type": "chromaticity_diagram": the CIE 1931 xy diagram (docs/cie.md) drawn into the
// pixels xmin <= i < xmax, ymin <= j < ymax of "region" (integers; groups do not move it,
// clips narrow it), with the named "gamuts" ("srgb", "adobe-rgb", "rec2020"; default
// ["srgb"]) and a "background" colour (default "#282828") around the horseshoe.
struct ChromaticityDiagramShape {
  std::int64_t xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  std::vector<std::string> gamuts = {"srgb"};
  Rgba8 background = {40, 40, 40, 255};
  friend bool operator==(const ChromaticityDiagramShape&,
                         const ChromaticityDiagramShape&) = default;
};

// "type": "ifs": an iterated function system's attractor (docs/fractals.md), a preset or
// maps, drawn by the chaos game (default) or deterministic iteration in `color`, its
// bounding box fitted into `region` (canvas pixels; default the canvas with a margin).
// Like a clip window, the region is not moved by groups; clips narrow what is drawn. The
// same scene and seed give the same pixels for any thread count.
struct IfsShape {
  fractal::Ifs ifs;
  bool deterministic = false;
  std::uint64_t points = 1'000'000;
  int iterations = 64;
  int warmup = 100;
  std::uint64_t seed = 1;
  fractal::MapWeights weights = fractal::MapWeights::area;
  Rgba8 color = kDefaultColor;
  bool whole_canvas = true;
  std::array<double, 4> region{};
  friend bool operator==(const IfsShape& a, const IfsShape& b);
};

enum class PolygonClipAlgorithm { sutherland_hodgman, weiler_atherton };

struct ClipShape;
struct GroupShape;
using Shape = std::variant<LineShape, PolylineShape, PolygonShape, FloodFillShape,
                           BoundaryFillShape, DitherShape, ChromaticityDiagramShape, IfsShape,
                           Scene3dShape, ClipShape, GroupShape>;

// Nesting limit of "clip" and "group".
inline constexpr int kMaxNesting = 32;

// "type": "clip": its shapes clipped to the window [xmin, ymin, xmax, ymax] (canvas
// coordinates, xmin <= xmax and ymin <= ymax).
struct ClipShape {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  raster::LineClipper line_algorithm = raster::LineClipper::cohen_sutherland;
  PolygonClipAlgorithm polygon_algorithm = PolygonClipAlgorithm::sutherland_hodgman;
  std::vector<Shape> shapes;
  // Defined where Shape is complete (comparing shapes needs GroupShape too).
  friend bool operator==(const ClipShape&, const ClipShape&);
};

// "type": "group": its shapes under the transform, the OPs composed in list order (the
// first OP acts first) into one matrix.
struct GroupShape {
  Mat3 transform = Mat3::identity();
  std::vector<Shape> shapes;
  friend bool operator==(const GroupShape&, const GroupShape&);
};

// How the document's time maps to frames: frame k shows time k / fps.
struct AnimationSettings {
  double fps = 24;                 // (0, 1000]
  std::optional<double> duration;  // seconds; by default the latest end of the clips
  friend bool operator==(const AnimationSettings&, const AnimationSettings&) = default;
};
inline constexpr std::int64_t kMaxFrames = 10'000'000;

struct Scene {
  Canvas canvas;
  AnimationSettings animation;
  std::vector<Shape> shapes;
  friend bool operator==(const Scene&, const Scene&) = default;
};

// Parses and validates a scene document. `source_name` (a file name, or e.g. "<stdin>")
// starts every error message. Never throws, never prints.
Result<Scene> parse_scene(std::string_view json, std::string_view source_name);

struct RenderOptions {
  // Called after each shape with (shapes done, shapes in all), e.g. for a progress bar.
  std::function<void(std::size_t, std::size_t)> progress;
  // Threads of the 3D renderer ("scene3d" shapes); 0: one per hardware thread. The pixels
  // do not depend on it.
  int threads = 0;
  // The scene time, in seconds, at which animated shapes are drawn.
  double time = 0;
};

// The animation's length: `animation.duration` when given, else the latest end of the
// scene3d shapes' clips (0 for a still scene).
double scene_duration(const Scene& scene);
// round(duration * fps), at least 1: frames 0 .. n-1 cover [0, duration) and a looping
// animation repeats without a doubled frame. At most kMaxFrames.
std::int64_t frame_count(const Scene& scene);
// Frame k's time: k / fps, computed the same way for a frame rendered alone or in a range.
double frame_time(const Scene& scene, std::int64_t frame);

// Draws one shape into an image (clipped to it); "clip" and "group" draw their shapes.
Status draw_shape(Image& image, const Shape& shape);

// Renders the scene onto a new canvas-sized image. Errors name the shape ("shapes[2]: ...").
Result<Image> render_scene(const Scene& scene, const RenderOptions& options = {});

}  // namespace rastrum::scene

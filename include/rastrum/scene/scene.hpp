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
//   false; polygon "fill_rule" "even-odd" and "algorithm" "scanline".
// - Integers (sizes, line coordinates, colour channels) may be written as reals when their
//   value is whole (3.0, 1e3): JSON does not tell the two apart.
// - Unknown keys and duplicate keys are errors (both would otherwise be silently ignored).
// - Numbers beyond the range of a double (1e999) are errors, reported at their place.
#pragma once

#include <cstddef>
#include <functional>
#include <string_view>
#include <variant>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"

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

using Shape = std::variant<LineShape, PolylineShape, PolygonShape>;

struct Scene {
  Canvas canvas;
  std::vector<Shape> shapes;
  friend bool operator==(const Scene&, const Scene&) = default;
};

// Parses and validates a scene document. `source_name` (a file name, or e.g. "<stdin>")
// starts every error message. Never throws, never prints.
Result<Scene> parse_scene(std::string_view json, std::string_view source_name);

struct RenderOptions {
  // Called after each shape with (shapes done, shapes in all), e.g. for a progress bar.
  std::function<void(std::size_t, std::size_t)> progress;
};

// Draws one shape into an image (clipped to it).
Status draw_shape(Image& image, const Shape& shape);

// Renders the scene onto a new canvas-sized image. Errors name the shape ("shapes[2]: ...").
Result<Image> render_scene(const Scene& scene, const RenderOptions& options = {});

}  // namespace rastrum::scene

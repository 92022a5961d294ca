// Iterated function systems: a finite set of contractive affine maps of the plane. Their
// attractor is the one compact set A with A = C u W1(A) u ... u Wn(A), where C is the
// (possibly empty) condensation set; it exists and is unique when every map shrinks
// distances by a factor below 1 (Hutchinson). This header holds the model, the classic
// presets, the contractivity check, the map weights of the chaos game, the attractor's
// bounding box and the JSON form.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::fractal {

struct IfsMap {
  Mat3 transform;                     // affine: the bottom row is (0, 0, 1)
  std::optional<double> probability;  // chaos-game weight; overrides MapWeights when given
};

struct Ifs {
  std::vector<IfsMap> maps;
  // Condensation set: polygons (attractor coordinates) added at every iteration.
  std::vector<std::vector<Point2d>> condensation;
};

// Most maps accepted in one system: the chaos game keeps them in a small table.
inline constexpr std::size_t kMaxMaps = 64;

// sierpinski, fern, koch, dragon, levy, tree.
std::vector<std::string> ifs_preset_names();
Result<Ifs> ifs_preset(std::string_view name);

// The largest factor by which the linear part of `transform` stretches a vector: its
// largest singular value, sqrt of the largest eigenvalue of A^T A (closed form for 2x2).
double contraction_factor(const Mat3& transform);

// Checks that the system is usable: at least one map and at most kMaxMaps, finite affine
// entries, every contraction factor below 1, probabilities finite, non-negative and not
// all zero, condensation polygons of >= 3 finite points. The message names the map.
Status check_contractive(const Ifs& ifs);

enum class MapWeights {
  area,  // |det| of the linear part (the factor by which the map scales areas)
  equal  // every map alike
};

// Each map's chance in the chaos game. Explicit probabilities win when every map has one;
// a map without one gets the chosen weight, rescaled so that the maps with probabilities
// keep their share. Area weights are max(|det|, kAreaWeightFloor * mean |det|), so a map
// that flattens the plane onto a line (det = 0, like the fern's stem) is still visited;
// when every det is 0 the weights are equal. The result sums to 1.
inline constexpr double kAreaWeightFloor = 0.01;
Result<std::vector<double>> map_probabilities(const Ifs& ifs, MapWeights weights);

// The selection table of the chaos game: map k is chosen for a uniform 32-bit number r
// when thresholds[k-1] <= r < thresholds[k] (thresholds[-1] = 0). Thresholds are
// round(2^32 * cumulative probability), the last is exactly 2^32, so every r picks exactly
// one map, and a map's chance is (its interval's length) / 2^32.
struct MapSelector {
  std::vector<std::uint64_t> thresholds;
  std::size_t select(std::uint32_t r) const {
    std::size_t k = 0;
    // Counting thresholds below or at r is branch-free and the table is short.
    for (std::size_t t = 0; t + 1 < thresholds.size(); ++t)
      k += std::uint64_t(r) >= thresholds[t] ? 1 : 0;
    return k;
  }
};
Result<MapSelector> make_selector(std::span<const double> probabilities);

// The fixed point of an affine contraction: the x with transform(x) = x.
Point2d fixed_point(const Mat3& transform);

struct Box {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

// A box that contains the attractor, close to its bounding box. A disc around the mean
// fixed point that every map takes into itself (radius max |Wk(z) - z| / (1 - ck)) holds
// the attractor; from a 16-gon around it, H <- hull(C u W1(H) u ... u Wn(H)) keeps holding
// it (affine maps take convex hulls to convex hulls) and converges to the attractor's
// hull at the rate of the largest contraction factor. Stops when the box of H moves by at
// most 1e-13 of its size, after 400 rounds, or when H has more than 4096 vertices.
Result<Box> attractor_bounds(const Ifs& ifs);

// The bounding box of a point sample, grown by `margin` times its size on every side.
Box sample_bounds(std::span<const Point2d> points, double margin);

// Where the attractor goes on a pixel grid: `to_pixel` takes attractor coordinates to
// pixel coordinates (pixel (i, j) is the sample point (i, j), so a point lands in pixel
// (round(x), round(y))).
struct RenderRegion {
  int width = 0, height = 0;
  Mat3 to_pixel;
};

// Scales `bounds` uniformly (keeping the aspect ratio) to the largest size that fits the
// pixel-coordinate rectangle `region` = [xmin, ymin, xmax, ymax] and centres it there.
// Fails when a size is out of range or the region or box is empty or not finite.
Result<RenderRegion> fit(const Box& bounds, int width, int height,
                         const std::array<double, 4>& region);
// The default region: the canvas with a margin of 2 pixels plus 3 percent of its side.
std::array<double, 4> default_region(int width, int height);

// The JSON form of scene-format.md's `ifs` shape. Keys: "preset" or "maps"
// ([{"matrix": [a, b, c, d, e, f], "probability": p}, ...]), "condensation"
// ([{"type": "polygon", "points": [[x, y], ...]}, ...]), and the rendering keys "method",
// "points", "iterations", "warmup", "seed", "weights", "color", "region". Unknown keys are
// errors; messages name the place, e.g. "maps[2].matrix: expected 6 numbers, got 5".
struct IfsSpec {
  Ifs ifs;
  std::optional<std::string> preset;
  std::optional<std::string> method;  // "chaos" or "deterministic"
  std::optional<std::uint64_t> points;
  std::optional<int> iterations;
  std::optional<int> warmup;
  std::optional<std::uint64_t> seed;
  std::optional<MapWeights> weights;
  std::optional<std::array<std::uint8_t, 4>> color;  // RGBA
  std::optional<std::array<double, 4>> region;
};
Result<IfsSpec> parse_ifs_spec(std::string_view text);
// The system alone (the rendering keys are accepted and dropped). Checked with
// check_contractive.
Result<Ifs> parse_ifs_json(std::string_view text);

}  // namespace rastrum::fractal

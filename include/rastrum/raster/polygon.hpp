// Polygon scan conversion with an edge table and an active edge list (course notes, "scan
// conversion of polygons"), for any polygon: concave, self-intersecting, several contours.
//
// Pixel rule (scene format, "do not draw the top and right"): on scanline y = j every
// non-horizontal edge with ymin <= j < ymax crosses at some real x; pixel (i, j) is inside
// when the crossings with x <= i are odd in number (even-odd) or have a non-zero sum of
// +1 (upward edge) / -1 (downward edge) (nonzero). Polygons that tile a region cover each
// of its pixels exactly once.
//
// Exactness: vertex coordinates are used as the doubles they are. Each active edge steps
// its crossing x incrementally in 32.32 fixed point and carries a proven bound on the
// accumulated error; only when an integer lies within that bound is the decision
// "x <= i" settled by an exact predicate (exact double arithmetic where it can be proven
// exact, otherwise GMP rationals). docs/polygons.md derives the bound.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::raster {

enum class FillRule { even_odd, nonzero };

// How the pixels are found; both fill exactly the same pixels.
enum class PolygonAlgorithm {
  scanline,   // edge table and active edge list, incremental along each edge
  half_space  // edge functions evaluated over the bounding box in blocks, as a GPU does
};

// A closed contour: the edge from the last point back to the first is implied.
using Contour = std::span<const Point2d>;

struct PolygonOptions {
  FillRule rule = FillRule::even_odd;
  // Reference path for testing: decide every crossing with the exact predicate instead of
  // the fixed-point fast path. Same spans, much slower.
  bool exact_only = false;
  PolygonAlgorithm algorithm = PolygonAlgorithm::scanline;
};

// Counters from one scan conversion, for tests and benchmarks.
struct ScanStats {
  std::uint64_t crossings = 0;       // edge/scanline crossings evaluated
  std::uint64_t exact_calls = 0;     // calls of the exact predicate
  std::uint64_t rational_calls = 0;  // of those, settled with GMP rationals
};

// Horizontal run of pixels y = j, x0 <= i < x1 (x1 > x0).
struct Span {
  int y, x0, x1;
  friend constexpr bool operator==(Span, Span) = default;
};

// An edge given as a piece of a supporting segment that it lies on: the piece (from -> to)
// says which scanlines the edge crosses (ymin <= j < ymax of the piece) and in which
// direction, the supporting segment says where it crosses them. A clipped polygon's edges
// are pieces of the original edges whose end points were rounded; filling them with the
// original edges as supports keeps every crossing where the original polygon has it.
// A set of pieces must form closed loops, as a polygon's edges do. A plain edge is its own
// support: {a, b, a, b}.
struct EdgePiece {
  Point2d from, to;
  Point2d line_from, line_to;
  friend constexpr bool operator==(const EdgePiece&, const EdgePiece&) = default;
};

// Fails when a coordinate is not finite or a contour has fewer than 3 points.
Status check_polygon(std::span<const Contour> contours);
// Fails when a coordinate is not finite or a sloped piece has a horizontal support.
Status check_edge_pieces(std::span<const EdgePiece> pieces);

// Calls `emit` for each span of the polygon inside `clip`: rows bottom to top, spans left
// to right within a row, and maximal (spans that touch are reported as one), so the list
// is a function of the pixel set alone.
Status scan_polygon(std::span<const Contour> contours, PixelRect clip,
                    const PolygonOptions& options, const std::function<void(Span)>& emit,
                    ScanStats* stats = nullptr);

// The same for edge pieces.
Status scan_edges(std::span<const EdgePiece> pieces, PixelRect clip, const PolygonOptions& options,
                  const std::function<void(Span)>& emit, ScanStats* stats = nullptr);

// Fills the polygon into the image (opaque colours replace, others blend "source over").
Status fill_polygon(Image& image, std::span<const Contour> contours, Rgba8 color,
                    const PolygonOptions& options = {}, ScanStats* stats = nullptr);
Status fill_edges(Image& image, std::span<const EdgePiece> pieces, Rgba8 color,
                  const PolygonOptions& options = {}, ScanStats* stats = nullptr);
inline Status fill_polygon(Image& image, std::span<const Point2d> points, Rgba8 color,
                           const PolygonOptions& options = {}, ScanStats* stats = nullptr) {
  Contour contour = points;
  return fill_polygon(image, std::span<const Contour>(&contour, 1), color, options, stats);
}

}  // namespace rastrum::raster

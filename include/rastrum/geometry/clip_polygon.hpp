// Polygon clipping on the plane (course notes, "clipping polygons").
//
// - Sutherland-Hodgman clips against a convex window, one window edge at a time, each
//   edge a stage of a pipeline that vertices stream through. A concave subject that the
//   window cuts into several pieces comes out as one ring whose pieces are joined by
//   zero-width edges along the window's boundary (the notes' caveat).
// - Weiler-Atherton clips any simple subject (concave, with holes) against any simple
//   window, and returns each piece as a polygon of its own.
//
// Both return shells counter-clockwise and holes clockwise (see polygon2.hpp), and
// optionally where each output edge came from, which lets a rasterizer fill a clipped
// polygon with the original polygon's exact edges (raster::EdgePiece).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/geometry/polygon2.hpp"

namespace rastrum::geometry {

// The edge of an input ring that an output edge lies on.
struct EdgeOrigin {
  bool on_window = false;  // an edge of the window rather than of the subject
  // Rings are counted through the input polygon by polygon, each shell then its holes:
  // polygon 0's shell is ring 0, its first hole ring 1, and so on.
  std::uint32_t ring = 0;
  std::uint32_t edge = 0;  // edge k runs from vertex k to vertex k + 1 (mod the ring's size)
  friend constexpr bool operator==(EdgeOrigin, EdgeOrigin) = default;
};

// origins[p][r][k] is the origin of edge k of ring r (0: the shell, 1 and on: the holes)
// of output polygon p.
using ClipOrigins = std::vector<std::vector<std::vector<EdgeOrigin>>>;

// Fails when a coordinate is not finite, or the window is not convex or has no area.
// The window may run either way round.
Result<MultiPolygon> clip_sutherland_hodgman(const MultiPolygon& subject,
                                             std::span<const Point2d> convex_window,
                                             ClipOrigins* origins = nullptr);

// The intersection of subject and window. Fails when a coordinate is not finite or either
// input is not a valid polygon (rings must be simple; holes inside their shells).
Result<MultiPolygon> clip_weiler_atherton(const MultiPolygon& subject, const MultiPolygon& window,
                                          ClipOrigins* origins = nullptr);

}  // namespace rastrum::geometry

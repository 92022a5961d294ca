// Clipping line segments to an axis-aligned window on the plane (course notes, "clipping
// lines"), by the notes' two algorithms.
//
// - Cohen-Sutherland: a 4-bit outcode per end point; trivial accept when both are 0,
//   trivial reject when they share a bit, otherwise the outside end point moves to the
//   boundary its outcode names (the first set bit in `order`) and the test repeats.
// - Liang-Barsky: the segment as a(1 - t) + b t, 0 <= t <= 1; each boundary the segment
//   crosses gives one parameter (one division), entering or leaving by the direction of
//   travel; the visible part runs from the largest entering t to the smallest leaving t.
//
// Both are exact in their decisions and careful in their arithmetic:
// - every accept or reject, and every comparison of two boundary crossings, is decided
//   exactly (a crossing's side of a window corner is orient2d of the original segment and
//   the corner), so near-corner and along-edge cases come out as exact arithmetic would;
// - every computed point is an intersection of the original segment with a boundary line
//   (repeated splitting never compounds rounding), has the boundary coordinate exactly,
//   and has the other one rounded and clamped into the window;
// - an end point that is inside is returned unchanged, and the output runs from a to b.
// So the two algorithms give the same answer up to a few units in the last place of the
// largest input coordinate, and the same accept or reject always.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::geometry {

// The closed rectangle xmin <= x <= xmax, ymin <= y <= ymax. A window with xmin == xmax
// (or ymin == ymax) is a segment; one with xmin > xmax is invalid.
struct Window {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
};

struct Segment {
  Point2d a, b;
  friend constexpr bool operator==(Segment, Segment) = default;
};

// What a call did, for tests and for the documentation's comparisons (counts add up over
// calls that share one stats object).
struct ClipLineStats {
  std::uint64_t outcodes = 0;   // end point classifications (Cohen-Sutherland)
  std::uint64_t splits = 0;     // moves of an end point to a boundary (Cohen-Sutherland)
  std::uint64_t divisions = 0;  // floating-point divisions (both)
};

// The boundaries of a window, and their outcode bits: bit k is set when the point is
// outside boundary k (left: x < xmin, right: x > xmax, bottom: y < ymin, top: y > ymax).
enum class Boundary : std::uint8_t { left, right, bottom, top };
// The order in which Cohen-Sutherland picks which outside boundary to split at.
using BoundaryOrder = std::array<Boundary, 4>;
// The notes' bit layout "top | bottom | right | left", lowest bit first.
inline constexpr BoundaryOrder kNotesBoundaryOrder = {Boundary::left, Boundary::right,
                                                      Boundary::bottom, Boundary::top};

// The outcode of p: the bits of the boundaries p is outside of (1 << int(Boundary)).
unsigned outcode(Point2d p, const Window& window);

// The visible part of `segment` (nullopt when none), keeping its direction; a segment that
// touches the window in one point returns that point twice. Fails when a coordinate is
// not finite, the window has xmin > xmax or ymin > ymax, or `order` is not a permutation.
Result<std::optional<Segment>> clip_line_cohen_sutherland(
    Segment segment, const Window& window, ClipLineStats* stats = nullptr,
    const BoundaryOrder& order = kNotesBoundaryOrder);
Result<std::optional<Segment>> clip_line_liang_barsky(Segment segment, const Window& window,
                                                      ClipLineStats* stats = nullptr);

}  // namespace rastrum::geometry

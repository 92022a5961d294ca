// Scan conversion of lines with integer end points (course notes, "scan conversion of
// lines"), in every octant.
//
// Pixel rule (scene format): one pixel per step along the major axis (x when |dx| >= |dy|,
// else y), both end points included. `midpoint` takes the integer nearest to the ideal line
// at each step, and at an exact tie the smaller minor coordinate, so the pixel set is a
// function of the segment alone and the same in either direction. `dda` is the notes'
// floating-point algorithm (y += m, then round); it differs from `midpoint` by at most one
// pixel in the minor coordinate at a step.
//
// A line is clipped to the clip rectangle before it is walked, exactly (128-bit integer
// arithmetic on the midpoint decision variable), so its cost is proportional to its visible
// pixels and the visible pixels are exactly those of the unclipped line.
#pragma once

#include <cstdint>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::raster {

enum class LineAlgorithm { midpoint, dda };

// End points may lie anywhere in [-2^31, 2^31] on each axis.
inline constexpr std::int64_t kMaxLineCoordinate = std::int64_t(1) << 31;

struct LineOptions {
  LineAlgorithm algorithm = LineAlgorithm::midpoint;
  // Whether the pixels of the end points `from` and `to` are drawn (a polyline leaves out
  // the first pixel of each later segment so that shared vertices are drawn once). A
  // zero-length line is drawn only when both are set.
  bool draw_from = true;
  bool draw_to = true;
};

// Fails when an end point is outside [-2^31, 2^31].
Status check_line(Point2i from, Point2i to);

// The pixels of the line inside `clip`, in order along the line from the end point with the
// smaller major coordinate (the canonical direction; the set does not depend on it).
Result<std::vector<Point2i>> line_pixels(Point2i from, Point2i to, PixelRect clip,
                                         const LineOptions& options = {});

// Draws the line into the image (opaque colours replace, others blend "source over").
Status draw_line(Image& image, Point2i from, Point2i to, Rgba8 color,
                 const LineOptions& options = {});

// Consecutive lines through the points; each shared vertex is drawn once. `closed` adds the
// line from the last point back to the first.
Status draw_polyline(Image& image, const std::vector<Point2i>& points, bool closed, Rgba8 color,
                     LineAlgorithm algorithm = LineAlgorithm::midpoint);

}  // namespace rastrum::raster

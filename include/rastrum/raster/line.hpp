// Scan conversion of lines with integer end points (course notes, "scan conversion of
// lines"), in every octant.
//
// Pixel rule (scene format): one pixel per step along the major axis (x when |dx| >= |dy|,
// else y), both end points included. `midpoint` takes the integer nearest to the ideal line
// at each step, and at an exact tie the smaller minor coordinate, so the pixel set is a
// function of the segment alone and the same in either direction. `dda` is the notes'
// floating-point algorithm (y += m, then round); it differs from `midpoint` by at most one
// pixel in the minor coordinate at a step. On lines longer than kDdaRestartSteps the sum
// restarts from the closed form y0 + k m every kDdaRestartSteps steps, which bounds the
// accumulated rounding (below 1/16 pixel for any end points in range) and makes each
// pixel a function of its step alone.
//
// A line is clipped to the clip rectangle before it is walked, in step space: the first and
// last visible steps are found exactly (128-bit integer arithmetic on the midpoint decision
// variable; an exact fast-forward of the DDA's floating-point sum), so its cost is
// proportional to its visible pixels, and the visible pixels are exactly those of the
// unclipped line inside the rectangle, for either clipper.
#pragma once

#include <cstdint>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::raster {

enum class LineAlgorithm { midpoint, dda };

// How the visible step range of a clipped line is found (both give the same pixels).
// cohen_sutherland: outcodes of the two end pixels, trivial accept and reject, else the
// outside end moves to the boundary its outcode names, until a trivial case.
// liang_barsky: the entering and leaving step of each boundary; the largest entering and
// the smallest leaving step bound the visible range.
enum class LineClipper { cohen_sutherland, liang_barsky };

inline constexpr std::int64_t kDdaRestartSteps = std::int64_t(1) << 16;

// End points may lie anywhere in [-2^31, 2^31] on each axis.
inline constexpr std::int64_t kMaxLineCoordinate = std::int64_t(1) << 31;

struct LineOptions {
  LineAlgorithm algorithm = LineAlgorithm::midpoint;
  // Whether the pixels of the end points `from` and `to` are drawn (a polyline leaves out
  // the first pixel of each later segment so that shared vertices are drawn once). A
  // zero-length line is drawn only when both are set.
  bool draw_from = true;
  bool draw_to = true;
  LineClipper clipper = LineClipper::cohen_sutherland;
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

// The same, clipped to `clip` as well as to the image: exactly the pixels of the unclipped
// line inside both.
Status draw_line(Image& image, Point2i from, Point2i to, Rgba8 color, const LineOptions& options,
                 PixelRect clip);

// Consecutive lines through the points; each shared vertex is drawn once. `closed` adds the
// line from the last point back to the first.
Status draw_polyline(Image& image, const std::vector<Point2i>& points, bool closed, Rgba8 color,
                     LineAlgorithm algorithm = LineAlgorithm::midpoint);
// The same with a clipper choice and a clip rectangle (options.draw_from and draw_to are
// set per segment).
Status draw_polyline(Image& image, const std::vector<Point2i>& points, bool closed, Rgba8 color,
                     const LineOptions& options, PixelRect clip);

// The pixels (i, j) of a real window: xmin <= i <= xmax and ymin <= j <= ymax, an empty
// rectangle when there are none. Infinite and huge bounds saturate far outside the range
// of line end points; NaN is an error.
Result<PixelRect> window_pixels(double xmin, double ymin, double xmax, double ymax);

}  // namespace rastrum::raster

// The Sutherland-Hodgman pipeline itself: one stage per window edge, vertices streaming
// through (course notes, "clipping polygons"). clip_sutherland_hodgman (clip_polygon.hpp)
// runs every ring of a multipolygon through it; this header lets a caller watch the stream.
//
// Each stage keeps the half-plane on the left of its (counter-clockwise) window edge, the
// edge itself included, and applies the notes' four cases to the edge from the previous
// vertex S to the new one E:
//   S in,  E in:  emit E
//   S in,  E out: emit the crossing
//   S out, E out: emit nothing
//   S out, E in:  emit the crossing, then E
// A crossing is emitted only when S and E lie strictly on opposite sides (decided exactly
// with orient2d); a vertex on the line is its own crossing and is emitted once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/geometry/clip_polygon.hpp"

namespace rastrum::geometry {

// A convex window ready for clipping: counter-clockwise, no repeated or collinear
// vertices. `edge_origin(k)` is the edge of the ring given to create() that edge k (from
// vertex k to vertex k + 1) lies on.
class ConvexWindow {
 public:
  // Fails when a coordinate is not finite, the ring has no area, or it is not convex
  // (a reflex turn, a spike, or a ring that winds round more than once).
  static Result<ConvexWindow> create(std::span<const Point2d> ring);

  std::span<const Point2d> vertices() const { return vertices_; }
  std::uint32_t edge_origin(std::size_t k) const { return origins_[k]; }
  std::size_t size() const { return vertices_.size(); }

 private:
  std::vector<Point2d> vertices_;
  std::vector<std::uint32_t> origins_;
};

// A vertex in the stream with the origin of the edge that ends at it (the edge from the
// vertex before it, cyclically).
struct StreamVertex {
  Point2d point;
  EdgeOrigin incoming;
  friend bool operator==(const StreamVertex&, const StreamVertex&) = default;
};

// Clips one ring at a time: push its vertices in order, then finish() to close it.
// Nothing is buffered beyond a stage's first and previous vertex, so each stage could run
// on its own processor (the notes' pipeline); here they run in turn on each pushed vertex.
class SutherlandHodgmanPipeline {
 public:
  // The window must outlive the pipeline. With `record_stages`, stage_outputs() keeps what
  // each stage emitted for the last ring (for showing the stream).
  explicit SutherlandHodgmanPipeline(const ConvexWindow& window, bool record_stages = false);

  // `incoming` is the origin of the input edge that ends at `point`.
  void push(Point2d point, EdgeOrigin incoming = {});
  // Closes the ring (the end-of-polygon marker: each stage handles its closing edge, from
  // its last vertex back to its first) and returns the clipped ring, possibly with
  // zero-width edges along the window and repeated points; the pipeline is then ready for
  // the next ring.
  std::vector<StreamVertex> finish();

  // stage_outputs()[k]: the points stage k emitted for the last finished ring, in order.
  const std::vector<std::vector<Point2d>>& stage_outputs() const { return recorded_; }

 private:
  struct Stage {
    Point2d a, b;                // the window edge, counter-clockwise
    std::uint32_t window_edge;   // its origin in the window's input ring
    bool axis_vertical = false;  // a.x == b.x: crossings get x = a.x exactly
    bool axis_horizontal = false;
    bool has_first = false;
    StreamVertex first{}, previous{};
    int previous_side = 0;  // orient2d(a, b, previous)
  };

  // Runs `input` (the emissions reaching stage `from`) through stages from.. and appends
  // what leaves the last stage to output_.
  void run_from(std::size_t from, std::vector<StreamVertex>& input);
  // One stage's four cases for the edge previous -> v.
  void step(std::size_t k, const StreamVertex& v, std::vector<StreamVertex>& emitted);
  void emit(std::size_t k, const StreamVertex& v, std::vector<StreamVertex>& emitted);

  std::vector<Stage> stages_;
  bool record_ = false;
  std::vector<std::vector<Point2d>> recorded_, recording_;
  std::vector<StreamVertex> output_, batch_, scratch_;
};

// The point where segment s -> e crosses the line a -> b, for s and e strictly on
// opposite sides of it. The result lies within the segment's bounding box; on a vertical
// or horizontal line it has that line's coordinate exactly. Accurate to a few ulps of the
// coordinates, for any finite inputs (no overflow or underflow).
Point2d line_crossing(Point2d a, Point2d b, Point2d s, Point2d e);

}  // namespace rastrum::geometry

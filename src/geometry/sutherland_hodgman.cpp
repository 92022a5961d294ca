// Sutherland-Hodgman polygon clipping against a convex window (sutherland_hodgman.hpp has
// the pipeline; docs/sutherland-hodgman.md the algorithm, its zero-width edges and bounds).
#include "rastrum/geometry/sutherland_hodgman.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "rastrum/core/predicates.hpp"
#include "rastrum/geometry/clip_polygon.hpp"

namespace rastrum::geometry {
namespace {

bool finite(Point2d p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

int sign_of_difference(double a, double b) {
  return (a > b) - (a < b);
}

// For collinear p, q, r with q distinct from both: whether the path p -> q -> r turns back.
bool turns_back(Point2d p, Point2d q, Point2d r) {
  return sign_of_difference(q.x, p.x) * sign_of_difference(r.x, q.x) < 0 ||
         sign_of_difference(q.y, p.y) * sign_of_difference(r.y, q.y) < 0;
}

// 0 for directions in [0, pi) (counter-clockwise from +x), 1 for [pi, 2 pi). Exact: the
// sign of a difference of doubles is always right.
int half_turn(Point2d from, Point2d to) {
  return (to.y > from.y || (to.y == from.y && to.x > from.x)) ? 0 : 1;
}

struct IndexedPoint {
  Point2d p;
  std::uint32_t origin;  // the input edge that starts here
};

Error window_error(const std::string& what) {
  return make_error("window: " + what);
}

// The distances of s and e from the line a -> b, up to a common positive factor, in F.
template <class F>
void line_distances(Point2d a, Point2d b, Point2d s, Point2d e, F& ds, F& de) {
  if (a.x == b.x) {
    ds = std::abs(F(s.x) - F(a.x));
    de = std::abs(F(e.x) - F(a.x));
  } else if (a.y == b.y) {
    ds = std::abs(F(s.y) - F(a.y));
    de = std::abs(F(e.y) - F(a.y));
  } else {
    const F ux = F(b.x) - F(a.x), uy = F(b.y) - F(a.y);
    ds = std::abs(ux * (F(s.y) - F(a.y)) - uy * (F(s.x) - F(a.x)));
    de = std::abs(ux * (F(e.y) - F(a.y)) - uy * (F(e.x) - F(a.x)));
  }
}

}  // namespace

Point2d line_crossing(Point2d a, Point2d b, Point2d s, Point2d e) {
  // The fraction of the way from s to e, from the two distances; both are positive and
  // added, so nothing cancels. Doubles first; long double when they overflow or underflow.
  double ds = 0, de = 0;
  line_distances(a, b, s, e, ds, de);
  double t = 0.5;
  const double sum = ds + de;
  if (std::isfinite(sum) && sum >= 0x1p-960) {
    t = ds / sum;
  } else {
    long double lds = 0, lde = 0;
    line_distances(a, b, s, e, lds, lde);
    if (lds + lde > 0) t = double(lds / (lds + lde));
  }
  t = std::clamp(t, 0.0, 1.0);
  Point2d p{std::lerp(s.x, e.x, t), std::lerp(s.y, e.y, t)};
  p.x = std::clamp(p.x, std::min(s.x, e.x), std::max(s.x, e.x));
  p.y = std::clamp(p.y, std::min(s.y, e.y), std::max(s.y, e.y));
  if (a.x == b.x) p.x = a.x;
  if (a.y == b.y) p.y = a.y;
  return p;
}

Result<ConvexWindow> ConvexWindow::create(std::span<const Point2d> ring) {
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k)
    if (!finite(ring[k]))
      return window_error("vertex " + std::to_string(k) + " has a coordinate that is not finite");

  // Repeated points: keep the last of each run, so that the kept vertex starts a real edge.
  std::vector<IndexedPoint> points;
  for (std::size_t k = 0; k < n; ++k)
    if (ring[k] != ring[(k + 1) % n]) points.push_back({ring[k], std::uint32_t(k)});

  // Collinear vertices: drop the middle one (its two edges lie on one line, and the first
  // of them names it). Turning back along the line is a spike, not a convex window.
  const Error spike = window_error("not convex (it doubles back along a line)");
  std::vector<IndexedPoint> kept;
  for (const IndexedPoint& q : points) {
    while (kept.size() >= 2 && orient2d(kept[kept.size() - 2].p, kept.back().p, q.p) == 0) {
      if (turns_back(kept[kept.size() - 2].p, kept.back().p, q.p)) return spike;
      kept.pop_back();
    }
    kept.push_back(q);
  }
  // The same across the seam between the last vertex and the first.
  std::size_t head = 0;
  for (bool changed = true; changed && kept.size() - head >= 3;) {
    changed = false;
    const std::size_t tail = kept.size();
    if (orient2d(kept[tail - 2].p, kept[tail - 1].p, kept[head].p) == 0) {
      if (turns_back(kept[tail - 2].p, kept[tail - 1].p, kept[head].p)) return spike;
      kept.pop_back();
      changed = true;
    } else if (orient2d(kept[tail - 1].p, kept[head].p, kept[head + 1].p) == 0) {
      if (turns_back(kept[tail - 1].p, kept[head].p, kept[head + 1].p)) return spike;
      ++head;
      changed = true;
    }
  }
  std::vector<IndexedPoint> cleaned(kept.begin() + std::ptrdiff_t(head), kept.end());
  const std::size_t m = cleaned.size();
  if (m < 3) return window_error("has no area (fewer than 3 vertices off one line)");

  int turn = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const int here = orient2d(cleaned[(k + m - 1) % m].p, cleaned[k].p, cleaned[(k + 1) % m].p);
    if (turn == 0) turn = here;
    if (here != turn)
      return window_error("not convex (it turns the other way at its vertex " +
                          std::to_string(cleaned[k].origin) + ")");
  }

  ConvexWindow window;
  window.vertices_.resize(m);
  window.origins_.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    if (turn > 0) {
      window.vertices_[j] = cleaned[j].p;
      window.origins_[j] = cleaned[j].origin;
    } else {
      // Reversed: edge j runs along cleaned edge m - 2 - j the other way.
      window.vertices_[j] = cleaned[m - 1 - j].p;
      window.origins_[j] = cleaned[(2 * m - 2 - j) % m].origin;
    }
  }
  // All turns are left turns of less than a half turn, so the edge directions sweep round
  // monotonically; a convex ring passes the +x direction exactly once.
  std::size_t passes = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const Point2d p = window.vertices_[k], q = window.vertices_[(k + 1) % m],
                  r = window.vertices_[(k + 2) % m];
    passes += half_turn(p, q) == 1 && half_turn(q, r) == 0;
  }
  if (passes != 1) return window_error("not convex (it winds round more than once)");
  return window;
}

SutherlandHodgmanPipeline::SutherlandHodgmanPipeline(const ConvexWindow& window, bool record_stages)
    : record_(record_stages) {
  const auto vertices = window.vertices();
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    Stage stage;
    stage.a = vertices[k];
    stage.b = vertices[(k + 1) % vertices.size()];
    stage.window_edge = window.edge_origin(k);
    stage.axis_vertical = stage.a.x == stage.b.x;
    stage.axis_horizontal = stage.a.y == stage.b.y;
    stages_.push_back(stage);
  }
  if (record_) recording_.assign(stages_.size(), {});
}

void SutherlandHodgmanPipeline::emit(std::size_t k, const StreamVertex& v,
                                     std::vector<StreamVertex>& emitted) {
  emitted.push_back(v);
  if (record_) recording_[k].push_back(v.point);
}

void SutherlandHodgmanPipeline::step(std::size_t k, const StreamVertex& v,
                                     std::vector<StreamVertex>& emitted) {
  Stage& stage = stages_[k];
  const int side = orient2d(stage.a, stage.b, v.point);
  if (!stage.has_first) {
    stage.has_first = true;
    stage.first = v;
    stage.previous = v;
    stage.previous_side = side;
    return;
  }
  const EdgeOrigin along_window{true, 0, stage.window_edge};
  const int previous_side = stage.previous_side;
  if (previous_side >= 0 && side >= 0) {
    emit(k, v, emitted);  // in -> in
  } else if (previous_side >= 0) {
    // in -> out; a start on the line is its own crossing and was emitted already.
    if (previous_side > 0)
      emit(k, {line_crossing(stage.a, stage.b, stage.previous.point, v.point), v.incoming},
           emitted);
  } else if (side >= 0) {
    // out -> in: the crossing is reached along the window's edge.
    if (side > 0) {
      emit(k, {line_crossing(stage.a, stage.b, stage.previous.point, v.point), along_window},
           emitted);
      emit(k, v, emitted);
    } else {
      emit(k, {v.point, along_window}, emitted);
    }
  }
  stage.previous = v;
  stage.previous_side = side;
}

void SutherlandHodgmanPipeline::run_from(std::size_t from, std::vector<StreamVertex>& input) {
  std::vector<StreamVertex>& current = input;
  for (std::size_t k = from; k < stages_.size() && !current.empty(); ++k) {
    scratch_.clear();
    for (const StreamVertex& v : current)
      step(k, v, scratch_);
    current.swap(scratch_);
  }
  output_.insert(output_.end(), current.begin(), current.end());
}

void SutherlandHodgmanPipeline::push(Point2d point, EdgeOrigin incoming) {
  batch_.clear();
  batch_.push_back({point, incoming});
  run_from(0, batch_);
}

std::vector<StreamVertex> SutherlandHodgmanPipeline::finish() {
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    Stage& stage = stages_[k];
    if (!stage.has_first) continue;
    batch_.clear();
    step(k, stage.first, batch_);  // the closing edge, back to the stage's first vertex
    stage.has_first = false;
    run_from(k + 1, batch_);
  }
  if (record_) {
    recorded_ = std::move(recording_);
    recording_.assign(stages_.size(), {});
  }
  std::vector<StreamVertex> ring = std::move(output_);
  output_.clear();
  return ring;
}

namespace {

// Twice the shoelace area in long double, whose range holds the product of any two
// differences of doubles: the sign is right for huge and tiny rings alike.
long double wide_signed_area(const Ring& ring) {
  long double twice = 0;
  const Point2d o = ring[0];
  for (std::size_t k = 1; k + 1 < ring.size(); ++k) {
    const long double ax = (long double)ring[k].x - o.x, ay = (long double)ring[k].y - o.y;
    const long double bx = (long double)ring[k + 1].x - o.x, by = (long double)ring[k + 1].y - o.y;
    twice += ax * by - ay * bx;
  }
  return twice;
}

// A finished ring as the clipper returns it: repeated points removed, none when fewer than
// 3 points remain or all lie on one line, turned to the wanted orientation; `edges` gets the origin
// of each edge.
Ring finish_ring(std::vector<StreamVertex> stream, bool counter_clockwise,
                 std::vector<EdgeOrigin>& edges) {
  // A repeated point ends a zero-length edge: drop it, and its incoming origin with it.
  std::vector<StreamVertex> ring;
  for (const StreamVertex& v : stream)
    if (ring.empty() || ring.back().point != v.point) ring.push_back(v);
  while (ring.size() > 1 && ring.back().point == ring.front().point) {
    ring.front().incoming = ring.back().incoming;
    ring.pop_back();
  }
  edges.clear();
  if (ring.size() < 3) return {};
  const Point2d p0 = ring[0].point, p1 = ring[1].point;
  const bool collinear = std::all_of(ring.begin(), ring.end(), [&](const StreamVertex& v) {
    return orient2d(p0, p1, v.point) == 0;
  });
  if (collinear) return {};
  Ring points;
  for (const StreamVertex& v : ring)
    points.push_back(v.point);
  // A ring that is not on one line is kept even when its signed area is zero: a
  // self-intersecting ring such as a figure eight has lobes of opposite signs that cover
  // pixels (and keeps its orientation, there being none to correct).
  const long double area = wide_signed_area(points);
  const std::size_t n = ring.size();
  edges.resize(n);
  if (area == 0 || (area > 0) == counter_clockwise) {
    for (std::size_t k = 0; k < n; ++k)
      edges[k] = ring[(k + 1) % n].incoming;
    return points;
  }
  // Reversed: edge j runs along edge n - 2 - j the other way, which ends at vertex n - 1 - j.
  std::reverse(points.begin(), points.end());
  for (std::size_t j = 0; j < n; ++j)
    edges[j] = ring[n - 1 - j].incoming;
  return points;
}

}  // namespace

Result<MultiPolygon> clip_sutherland_hodgman(const MultiPolygon& subject,
                                             std::span<const Point2d> convex_window,
                                             ClipOrigins* origins) {
  for (std::size_t p = 0; p < subject.size(); ++p) {
    for (std::size_t r = 0; r <= subject[p].holes.size(); ++r) {
      const Ring& ring = r == 0 ? subject[p].shell : subject[p].holes[r - 1];
      for (std::size_t k = 0; k < ring.size(); ++k)
        if (!finite(ring[k]))
          return make_error("subject: polygon " + std::to_string(p) + " ring " + std::to_string(r) +
                            " vertex " + std::to_string(k) +
                            " has a coordinate that is not finite");
    }
  }
  auto window = ConvexWindow::create(convex_window);
  if (!window) return window.error();

  SutherlandHodgmanPipeline pipeline(*window);
  auto clip_ring = [&pipeline](const Ring& ring, std::uint32_t ring_index) {
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k)
      pipeline.push(ring[k], {false, ring_index, std::uint32_t((k + n - 1) % n)});
    return pipeline.finish();
  };

  MultiPolygon result;
  if (origins) origins->clear();
  std::uint32_t ring_index = 0;
  std::vector<EdgeOrigin> edges;
  for (const Polygon& polygon : subject) {
    const std::uint32_t shell_index = ring_index;
    ring_index += std::uint32_t(1 + polygon.holes.size());
    Polygon clipped;
    clipped.shell = finish_ring(clip_ring(polygon.shell, shell_index), true, edges);
    if (clipped.shell.empty()) continue;
    std::vector<std::vector<EdgeOrigin>> polygon_origins{edges};
    for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
      Ring hole = finish_ring(clip_ring(polygon.holes[h], shell_index + 1 + std::uint32_t(h)),
                              false, edges);
      if (hole.empty()) continue;
      clipped.holes.push_back(std::move(hole));
      polygon_origins.push_back(edges);
    }
    result.push_back(std::move(clipped));
    if (origins) origins->push_back(std::move(polygon_origins));
  }
  return result;
}

}  // namespace rastrum::geometry

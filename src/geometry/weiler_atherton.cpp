// Weiler-Atherton polygon clipping in its graph form (docs/weiler-atherton.md).
//
// 1. Both inputs become directed edges (shells counter-clockwise, holes clockwise, so the
//    polygon lies on the left of every edge) and are validated.
// 2. One sweep over the edges of both inputs, sorted by x, finds every pair whose boxes
//    meet: a pair of one input must only share the vertex of two consecutive edges; a
//    pair of subject and window edges gives split points (proper crossings, a vertex on
//    the other's edge, the ends of a collinear overlap). Every decision is an exact
//    orient2d; only the position of a proper crossing is rounded.
// 3. Each edge is cut at its split points into pieces, and each piece is classified as
//    inside or outside the other input, or shared with it (collinear overlap). The class
//    flips at a proper crossing and is kept at an untouched vertex; elsewhere an exact
//    point-in-polygon test decides, on an input vertex where one is at hand.
// 4. The pieces that bound the intersection (subject inside the window, window inside
//    the subject, shared pieces running the same way) are traced into closed walks; at a
//    vertex with several choices the walk takes the sharpest left turn. Walks are split
//    where they revisit a vertex, so every ring is simple.
// 5. Rings are cleaned (collinear pieces of one input edge merged, spikes removed),
//    counter-clockwise rings become shells and clockwise ones holes of the smallest shell
//    that contains them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "rastrum/core/predicates.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/weiler_atherton.hpp"

namespace rastrum::geometry {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

enum class Side : std::uint8_t { outside, inside, boundary };

struct Edge {
  Point2d a, b;
  double xmin, xmax, ymin, ymax;
  std::uint32_t next;    // the following edge of the same ring
  std::uint32_t prev;    // the preceding one
  std::uint32_t origin;  // index of the input edge
  std::uint32_t ring;    // the input ring, numbered as EdgeOrigin::ring
  std::uint8_t input;    // 0: subject, 1: window
};

struct RingRange {
  std::uint32_t first, count;  // edges [first, first + count)
  std::uint32_t polygon;
  bool hole;
};

// Where a point lies on the other input's boundary: on edge `edge`, at its first vertex
// or inside it. Lets the side of a piece that starts there be decided locally and exactly.
struct Contact {
  std::uint32_t edge = kNone;
  bool at_vertex = false;
};

struct Event {
  std::uint32_t edge;
  double key;  // position along the edge
  Point2d p;
  bool crossing;
  Contact contact;  // for a touch: the other input's vertex that lies here
};

struct Piece {
  Point2d from, to;
  std::uint32_t edge;
  bool at_vertex;    // `from` is the input vertex where the edge begins
  bool on_boundary;  // `from` lies on the other input's boundary
  // Proper crossings (with edges of the other input) whose rounded points fell on `from`:
  // all of them, and those of this piece's own edge, which lie after `from`.
  std::uint8_t flips, flips_after;
  bool to_clean;      // `to` is an input vertex strictly off the other boundary
  bool overlap_edge;  // its edge overlaps an edge of the other input somewhere
  Contact contact;    // where `from` lies on the other boundary, when known
};

struct Kept {
  Point2d from, to;
  EdgeOrigin origin;
};

struct Segment {
  Point2d from, to;
};

bool point_less(Point2d p, Point2d q) {
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}
bool segment_less(const Segment& s, const Segment& t) {
  if (s.from != t.from) return point_less(s.from, t.from);
  return point_less(s.to, t.to);
}

// Position of p along e (p on or near e): the coordinate along e's dominant axis,
// increasing from a to b.
double key_along(const Edge& e, Point2d p) {
  const double dx = e.b.x - e.a.x, dy = e.b.y - e.a.y;
  if (std::fabs(dx) >= std::fabs(dy)) return dx > 0 ? p.x - e.a.x : e.a.x - p.x;
  return dy > 0 ? p.y - e.a.y : e.a.y - p.y;
}

// The point where e and f cross (they are known to cross properly), interpolated along
// the shorter edge, whose parameter error costs the least distance, then clamped into
// both edges' boxes so that it lies on both pieces' spans.
Point2d crossing_point(const Edge& e, const Edge& f) {
  const Vec2d de = e.b - e.a, df = f.b - f.a;
  const bool e_shorter = dot(de, de) <= dot(df, df);
  const Edge& s = e_shorter ? e : f;
  const Edge& o = e_shorter ? f : e;
  const Vec2d od = o.b - o.a;
  const double da = cross(od, s.a - o.a), db = cross(od, s.b - o.a);
  const double ratio = da / (da - db);
  // 0 / 0 when both distances underflow: any point of the short edge is then as good.
  const double t = std::isfinite(ratio) ? std::clamp(ratio, 0.0, 1.0) : 0.5;
  Point2d p = s.a + t * (s.b - s.a);
  p.x = std::clamp(p.x, std::max(e.xmin, f.xmin), std::min(e.xmax, f.xmax));
  p.y = std::clamp(p.y, std::max(e.ymin, f.ymin), std::min(e.ymax, f.ymax));
  return p;
}

// Whether the closed segments ab and cd have a point in common (exact).
bool segments_meet(Point2d a, Point2d b, Point2d c, Point2d d) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  if (o1 == o2 && o1 != 0) return false;
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o3 == o4 && o3 != 0) return false;
  if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0) return true;
  // Collinear: overlap of the projections on the dominant axis.
  const bool use_x = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
  const double a0 = use_x ? a.x : a.y, a1 = use_x ? b.x : b.y;
  const double c0 = use_x ? c.x : c.y, c1 = use_x ? d.x : d.y;
  return std::max(std::min(a0, a1), std::min(c0, c1)) <=
         std::min(std::max(a0, a1), std::max(c0, c1));
}

std::string format_point(Point2d p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", p.x, p.y);
  return buf;
}

const char* input_name(std::uint8_t input) {
  return input == 0 ? "subject" : "window";
}

}  // namespace

struct WeilerAthertonClipper::Scratch {
  std::vector<Edge> edges;
  std::vector<RingRange> rings[2];
  std::uint32_t edge_end[2] = {0, 0};  // input i owns edges [edge_begin(i), edge_end[i])
  double box[2][4] = {};               // xmin, xmax, ymin, ymax of each input
  std::vector<std::pair<double, std::uint32_t>> order;
  std::vector<std::uint32_t> active;
  std::vector<Event> events;
  std::vector<std::uint8_t> degenerate_start;        // per edge: its first vertex is degenerate
  std::vector<Contact> start_contact;                // per edge: where that vertex lies
  std::vector<std::uint8_t> start_flips, end_flips;  // crossings rounded onto its ends
  std::vector<std::uint8_t> overlapping;  // per edge: overlaps an edge of the other input
  std::vector<Piece> pieces[2];
  std::vector<std::uint32_t> ring_piece_first[2];  // per ring, its first piece; one extra at end
  std::vector<Segment> overlap_pieces[2];          // sorted
  std::vector<Kept> kept;
  // Tracing.
  std::vector<std::uint32_t> by_from;  // kept pieces sorted by `from`
  std::vector<std::uint32_t> from_node, to_node, node_first;
  std::vector<std::uint8_t> used;
  std::vector<std::uint32_t> walk, stack, node_position;
  // Ring cleaning.
  std::vector<Point2d> loop_points;
  std::vector<EdgeOrigin> loop_origins;
  std::vector<std::uint32_t> link_next, link_prev, work;
  std::vector<std::uint8_t> removed;

  std::uint32_t edge_begin(int input) const { return input == 0 ? 0 : edge_end[0]; }

  Status load(const MultiPolygon& polygons, std::uint8_t input);
  Status validate_nesting(std::uint8_t input);
  void orient_rings(std::uint8_t input);
  Status sweep();
  Status check_same_input(std::uint32_t i, std::uint32_t j);
  void split_pair(std::uint32_t i, std::uint32_t j);
  void mark_start(std::uint32_t e, Contact c = {}) {
    degenerate_start[e] = 1;
    if (start_contact[e].edge == kNone) start_contact[e] = c;
  }
  void mark_end(std::uint32_t e, Contact c = {}) { mark_start(edges[e].next, c); }
  // p (on the closed edge f) as a contact with f.
  Contact contact_on(Point2d p, std::uint32_t f) const {
    if (p == edges[f].a) return {f, true};
    if (p == edges[f].b) return {edges[f].next, true};
    return {f, false};
  }
  void add_touch(std::uint32_t e, Point2d p, Contact c) {
    events.push_back({e, key_along(edges[e], p), p, false, c});
  }
  Side local_side(const Piece& piece) const;
  void make_pieces(std::uint8_t input);
  Side point_side(Point2d p, std::uint8_t input) const;
  Side ring_side(Point2d p, const RingRange& ring) const;
  Side classify(const Piece& piece, std::uint8_t other) const;
  void classify_pieces(std::uint8_t input);
  Status trace(MultiPolygon& out, ClipOrigins* origins);
  void emit_loop(std::size_t begin, std::vector<Ring>& rings,
                 std::vector<std::vector<EdgeOrigin>>& ring_origins);
};

WeilerAthertonClipper::WeilerAthertonClipper() : scratch_(std::make_unique<Scratch>()) {}
WeilerAthertonClipper::~WeilerAthertonClipper() = default;
WeilerAthertonClipper::WeilerAthertonClipper(WeilerAthertonClipper&&) noexcept = default;
WeilerAthertonClipper& WeilerAthertonClipper::operator=(WeilerAthertonClipper&&) noexcept = default;

Status WeilerAthertonClipper::Scratch::load(const MultiPolygon& polygons, std::uint8_t input) {
  const char* name = input_name(input);
  std::uint32_t ring_index = 0;
  double* bx = box[input];
  bx[0] = bx[2] = INFINITY;
  bx[1] = bx[3] = -INFINITY;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const Polygon& polygon = polygons[p];
    for (std::size_t r = 0; r <= polygon.holes.size(); ++r, ++ring_index) {
      const Ring& ring = r == 0 ? polygon.shell : polygon.holes[r - 1];
      const std::size_t n = ring.size();
      const std::string where = std::string(name) + " polygon " + std::to_string(p) +
                                (r == 0 ? " shell" : " hole " + std::to_string(r - 1));
      for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(ring[k].x) || !std::isfinite(ring[k].y)) {
          return make_error(where + ": vertex " + std::to_string(k) + " is not finite");
        }
        if (std::fabs(ring[k].x) > kMaxClipCoordinate ||
            std::fabs(ring[k].y) > kMaxClipCoordinate) {
          return make_error(where + ": vertex " + std::to_string(k) +
                            " lies farther than 1e150 from the origin");
        }
      }
      if (edges.size() + n > kMaxClipVertices) {
        return make_error("the subject and window have more than " +
                          std::to_string(kMaxClipVertices) + " vertices together");
      }
      const auto first = static_cast<std::uint32_t>(edges.size());
      for (std::size_t k = 0; k < n; ++k) {
        const Point2d a = ring[k], b = ring[(k + 1) % n];
        if (a == b) continue;  // a repeated vertex: its zero-length edge is no edge
        Edge e;
        e.a = a;
        e.b = b;
        e.xmin = std::min(a.x, b.x);
        e.xmax = std::max(a.x, b.x);
        e.ymin = std::min(a.y, b.y);
        e.ymax = std::max(a.y, b.y);
        e.next = static_cast<std::uint32_t>(edges.size() + 1);
        e.origin = static_cast<std::uint32_t>(k);
        e.ring = ring_index;
        e.input = input;
        edges.push_back(e);
      }
      const auto count = static_cast<std::uint32_t>(edges.size()) - first;
      if (count < 3) {
        return make_error(where + " has fewer than 3 distinct vertices");
      }
      edges.back().next = first;
      rings[input].push_back({first, count, static_cast<std::uint32_t>(p), r != 0});
      for (std::uint32_t k = first; k < first + count; ++k) {
        bx[0] = std::min(bx[0], edges[k].xmin);
        bx[1] = std::max(bx[1], edges[k].xmax);
        bx[2] = std::min(bx[2], edges[k].ymin);
        bx[3] = std::max(bx[3], edges[k].ymax);
      }
    }
  }
  edge_end[input] = static_cast<std::uint32_t>(edges.size());
  return {};
}

// Side of p relative to one ring (even-odd crossing count, exact).
Side WeilerAthertonClipper::Scratch::ring_side(Point2d p, const RingRange& ring) const {
  bool inside = false;
  for (std::uint32_t k = ring.first; k < ring.first + ring.count; ++k) {
    const Edge& e = edges[k];
    if (e.a == p) return Side::boundary;
    if ((e.a.y > p.y) != (e.b.y > p.y)) {
      const int o = orient2d(e.a, e.b, p);
      if (o == 0) return Side::boundary;
      // The edge crosses the horizontal line through p; count it when it does so to the
      // right of p.
      if ((o > 0) == (e.b.y > e.a.y)) inside = !inside;
    } else if (e.a.y == p.y && e.b.y == p.y && p.x >= e.xmin && p.x <= e.xmax) {
      return Side::boundary;
    }
  }
  return inside ? Side::inside : Side::outside;
}

// Side of p relative to a whole input (even-odd over all its rings: valid nesting makes
// that the polygon's interior).
Side WeilerAthertonClipper::Scratch::point_side(Point2d p, std::uint8_t input) const {
  const double* bx = box[input];
  if (p.x < bx[0] || p.x > bx[1] || p.y < bx[2] || p.y > bx[3]) return Side::outside;
  bool inside = false;
  for (std::uint32_t k = edge_begin(input); k < edge_end[input]; ++k) {
    const Edge& e = edges[k];
    if ((e.a.y > p.y) != (e.b.y > p.y)) {
      if (e.xmax < p.x) continue;  // wholly to the left
      const int o = orient2d(e.a, e.b, p);
      if (o == 0) return Side::boundary;
      if ((o > 0) == (e.b.y > e.a.y)) inside = !inside;
    } else if (e.a == p) {
      return Side::boundary;
    } else if (e.a.y == p.y && e.b.y == p.y && p.x >= e.xmin && p.x <= e.xmax) {
      return Side::boundary;
    }
  }
  return inside ? Side::inside : Side::outside;
}

// With no two rings meeting (checked by the sweep), the nesting is valid when every hole
// lies inside its own shell and in no other hole of its polygon, and no shell lies in
// another polygon's interior. One vertex of a ring decides each containment.
Status WeilerAthertonClipper::Scratch::validate_nesting(std::uint8_t input) {
  const std::vector<RingRange>& rs = rings[input];
  if (rs.size() < 2) return {};
  const char* name = input_name(input);
  std::vector<std::uint32_t> shell_of(rs.size());
  std::uint32_t shell = 0;
  for (std::uint32_t r = 0; r < rs.size(); ++r) {
    if (!rs[r].hole) shell = r;
    shell_of[r] = shell;
  }
  for (std::uint32_t r = 0; r < rs.size(); ++r) {
    const Point2d p = edges[rs[r].first].a;
    const std::uint32_t polygon = rs[r].polygon;
    if (rs[r].hole) {
      if (ring_side(p, rs[shell_of[r]]) != Side::inside) {
        return make_error(std::string(name) + " polygon " + std::to_string(polygon) +
                          ": a hole lies outside its shell");
      }
      for (std::uint32_t h = shell_of[r] + 1; h < rs.size() && rs[h].polygon == polygon; ++h) {
        if (h != r && ring_side(p, rs[h]) == Side::inside) {
          return make_error(std::string(name) + " polygon " + std::to_string(polygon) +
                            ": a hole lies inside another hole");
        }
      }
      continue;
    }
    for (std::uint32_t s = 0; s < rs.size(); ++s) {
      if (rs[s].hole || s == r || ring_side(p, rs[s]) != Side::inside) continue;
      bool in_hole = false;
      for (std::uint32_t h = s + 1; h < rs.size() && rs[h].hole; ++h)
        in_hole |= ring_side(p, rs[h]) == Side::inside;
      if (!in_hole) {
        return make_error(std::string(name) + " polygons " + std::to_string(rs[s].polygon) +
                          " and " + std::to_string(polygon) + " overlap");
      }
    }
  }
  return {};
}

// Shells counter-clockwise, holes clockwise. A simple ring's orientation is the turn at
// its lowest (then leftmost) vertex, which is never a straight or reflex vertex.
void WeilerAthertonClipper::Scratch::orient_rings(std::uint8_t input) {
  for (const RingRange& r : rings[input]) {
    std::uint32_t low = r.first, before = r.first + r.count - 1;
    for (std::uint32_t k = r.first + 1, prev = r.first; k < r.first + r.count; prev = k, ++k) {
      const Point2d p = edges[k].a, q = edges[low].a;
      if (p.y < q.y || (p.y == q.y && p.x < q.x)) {
        low = k;
        before = prev;
      }
    }
    const bool ccw = orient2d(edges[before].a, edges[low].a, edges[low].b) > 0;
    if (ccw != r.hole) continue;
    // Reverse: the edges in reverse order, each running the other way.
    const std::uint32_t end = r.first + r.count;
    std::reverse(edges.begin() + r.first, edges.begin() + end);
    for (std::uint32_t k = r.first; k < end; ++k) {
      std::swap(edges[k].a, edges[k].b);
      edges[k].next = k + 1 == end ? r.first : k + 1;
    }
  }
}

Status WeilerAthertonClipper::Scratch::check_same_input(std::uint32_t i, std::uint32_t j) {
  const Edge& e = edges[i];
  const Edge& f = edges[j];
  const char* name = input_name(e.input);
  if (e.next == j || f.next == i) {
    // Consecutive edges share one vertex; they must not fold back over each other.
    const Edge& first = e.next == j ? e : f;
    const Edge& second = e.next == j ? f : e;
    if (orient2d(first.a, first.b, second.b) == 0 &&
        dot(first.a - first.b, second.b - first.b) > 0) {
      return make_error(std::string(name) + " ring " + std::to_string(e.ring) +
                        " folds back on itself at " + format_point(first.b));
    }
    return {};
  }
  if (!segments_meet(e.a, e.b, f.a, f.b)) return {};
  if (e.ring == f.ring) {
    return make_error(std::string(name) + " ring " + std::to_string(e.ring) +
                      " is not simple: its edges " + std::to_string(e.origin) + " and " +
                      std::to_string(f.origin) + " meet");
  }
  return make_error(std::string(name) + " rings " + std::to_string(std::min(e.ring, f.ring)) +
                    " and " + std::to_string(std::max(e.ring, f.ring)) + " meet (edges " +
                    std::to_string(e.ring < f.ring ? e.origin : f.origin) + " and " +
                    std::to_string(e.ring < f.ring ? f.origin : e.origin) + ")");
}

// Split points of a subject edge and a window edge, and the flags that the classification
// needs (vertices on the other boundary, overlaps).
void WeilerAthertonClipper::Scratch::split_pair(std::uint32_t i, std::uint32_t j) {
  const Edge& e = edges[i];
  const Edge& f = edges[j];
  const Point2d a = e.a, b = e.b, c = f.a, d = f.b;
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  if (o1 == o2 && o1 != 0) return;
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o3 == o4 && o3 != 0) return;
  if (o1 == 0 && o2 == 0) {
    // Collinear (then o3 = o4 = 0 too): compare positions on e's dominant axis, which
    // orders both segments since they lie on one line.
    const bool use_x = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
    auto at = [use_x](Point2d p) { return use_x ? p.x : p.y; };
    const double e_lo = std::min(at(a), at(b)), e_hi = std::max(at(a), at(b));
    const double f_lo = std::min(at(c), at(d)), f_hi = std::max(at(c), at(d));
    auto place = [&](Point2d q, double lo, double hi, std::uint32_t onto, bool is_start,
                     std::uint32_t owner) {
      if (at(q) < lo || at(q) > hi) return;
      const Contact on = contact_on(q, onto);
      if (is_start) {
        mark_start(owner, on);
      } else {
        mark_end(owner, on);
      }
      if (at(q) > lo && at(q) < hi)
        add_touch(onto, q, {is_start ? owner : edges[owner].next, true});
    };
    place(c, e_lo, e_hi, i, true, j);
    place(d, e_lo, e_hi, i, false, j);
    place(a, f_lo, f_hi, j, true, i);
    place(b, f_lo, f_hi, j, false, i);
    if (std::max(e_lo, f_lo) < std::min(e_hi, f_hi)) overlapping[i] = overlapping[j] = 1;
    return;
  }
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) {
    // A vertex of one lies on the other (closed) segment.
    if (o1 == 0) {
      if (c != a && c != b) add_touch(i, c, {j, true});
      mark_start(j, contact_on(c, i));
    }
    if (o2 == 0) {
      if (d != a && d != b) add_touch(i, d, {f.next, true});
      mark_end(j, contact_on(d, i));
    }
    if (o3 == 0) {
      if (a != c && a != d) add_touch(j, a, {i, true});
      mark_start(i, contact_on(a, j));
    }
    if (o4 == 0) {
      if (b != c && b != d) add_touch(j, b, {e.next, true});
      mark_end(i, contact_on(b, j));
    }
    return;
  }
  const Point2d p = crossing_point(e, f);
  events.push_back({i, key_along(e, p), p, true, {}});
  events.push_back({j, key_along(f, p), p, true, {}});
}

Status WeilerAthertonClipper::Scratch::sweep() {
  order.clear();
  for (std::uint32_t k = 0; k < edges.size(); ++k)
    order.push_back({edges[k].xmin, k});
  std::sort(order.begin(), order.end());
  // Only edges that reach into both inputs' boxes can meet an edge of the other input.
  const double ox0 = std::max(box[0][0], box[1][0]), ox1 = std::min(box[0][1], box[1][1]);
  const double oy0 = std::max(box[0][2], box[1][2]), oy1 = std::min(box[0][3], box[1][3]);
  active.clear();
  for (const auto& [xmin, k] : order) {
    const Edge& e = edges[k];
    const bool e_in_overlap = e.xmax >= ox0 && e.xmin <= ox1 && e.ymax >= oy0 && e.ymin <= oy1;
    std::size_t kept_active = 0;
    for (const std::uint32_t j : active) {
      const Edge& f = edges[j];
      if (f.xmax < xmin) continue;  // ends before e begins: leaves the active list
      active[kept_active++] = j;
      if (f.ymax < e.ymin || f.ymin > e.ymax) continue;
      if (f.input == e.input) {
        if (Status s = check_same_input(j, k); !s.ok()) return s;
      } else if (e_in_overlap) {
        if (e.input == 0) {
          split_pair(k, j);
        } else {
          split_pair(j, k);
        }
      }
    }
    active.resize(kept_active);
    active.push_back(k);
  }
  return {};
}

void WeilerAthertonClipper::Scratch::make_pieces(std::uint8_t input) {
  std::vector<Piece>& out = pieces[input];
  std::vector<std::uint32_t>& firsts = ring_piece_first[input];
  out.clear();
  firsts.clear();
  // Events are sorted by edge; find this input's first.
  auto ev = std::lower_bound(events.begin(), events.end(), edge_begin(input),
                             [](const Event& x, std::uint32_t e) { return x.edge < e; });
  for (const RingRange& r : rings[input]) {
    firsts.push_back(static_cast<std::uint32_t>(out.size()));
    for (std::uint32_t k = r.first; k < r.first + r.count; ++k) {
      const Edge& e = edges[k];
      Piece piece{e.a,
                  e.b,
                  k,
                  true,
                  degenerate_start[k] != 0,
                  static_cast<std::uint8_t>(end_flips[e.prev] + start_flips[k]),
                  start_flips[k],
                  false,
                  overlapping[k] != 0,
                  start_contact[k]};
      for (; ev != events.end() && ev->edge == k; ++ev) {
        if (ev->p == e.a || ev->p == e.b) continue;  // counted on the vertex already
        if (ev->p == piece.from) {
          // Several events at one point.
          if (ev->crossing) {
            ++piece.flips;
            ++piece.flips_after;
          } else {
            piece.on_boundary = true;
            if (piece.contact.edge == kNone) piece.contact = ev->contact;
          }
          continue;
        }
        piece.to = ev->p;
        out.push_back(piece);
        piece.from = ev->p;
        piece.at_vertex = false;
        piece.on_boundary = !ev->crossing;
        piece.flips = piece.flips_after = ev->crossing ? 1 : 0;
        piece.contact = ev->contact;
      }
      piece.to = e.b;
      piece.to_clean = degenerate_start[e.next] == 0 && end_flips[k] == 0;
      out.push_back(piece);
    }
  }
  firsts.push_back(static_cast<std::uint32_t>(out.size()));
}

// The side of a piece that starts on the other boundary, from the other input's edge or
// corner there and the piece's direction (towards its edge's exact end), all exact.
Side WeilerAthertonClipper::Scratch::local_side(const Piece& piece) const {
  if (piece.contact.edge == kNone) return Side::boundary;
  const Edge& f = edges[piece.contact.edge];
  const Point2d q = edges[piece.edge].b;
  auto side_of = [](bool inside) { return inside ? Side::inside : Side::outside; };
  if (!piece.contact.at_vertex) {
    const int o = orient2d(f.a, f.b, q);
    return o == 0 ? Side::boundary : side_of(o > 0);
  }
  // At a corner v of the other input, whose interior is on the left of p -> v -> n.
  const Point2d p = edges[f.prev].a, v = f.a, n = f.b;
  const int after = orient2d(v, n, q), before = orient2d(p, v, q);
  if ((after == 0 && dot(n - v, q - v) > 0) || (before == 0 && dot(p - v, q - v) > 0)) {
    return Side::boundary;  // along one of the corner's edges
  }
  const int turn = orient2d(p, v, n);
  if (turn > 0) return side_of(before > 0 && after > 0);
  if (turn < 0) return side_of(before > 0 || after > 0);
  return side_of(after > 0);
}

Side WeilerAthertonClipper::Scratch::classify(const Piece& piece, std::uint8_t other) const {
  auto flipped = [&piece](Side s) {
    if (piece.flips_after % 2 == 0 || s == Side::boundary) return s;
    return s == Side::inside ? Side::outside : Side::inside;
  };
  if (piece.at_vertex && !piece.on_boundary) return flipped(point_side(piece.from, other));
  if (const Side s = local_side(piece); s != Side::boundary) return flipped(s);
  if (piece.to_clean) return point_side(piece.to, other);
  // Between two computed points: a point inside the piece, off the other boundary (the
  // piece crosses it nowhere, so only rounding can put a sample on it).
  for (const double t : {0.5, 0.25, 0.75, 0.125, 0.875}) {
    const Point2d q = piece.from + t * (piece.to - piece.from);
    const Side s = point_side(q, other);
    if (s != Side::boundary) return s;
  }
  return Side::boundary;
}

void WeilerAthertonClipper::Scratch::classify_pieces(std::uint8_t input) {
  const std::uint8_t other = 1 - input;
  const std::vector<Piece>& ps = pieces[input];
  const std::vector<Segment>& shared = overlap_pieces[other];
  const std::vector<std::uint32_t>& firsts = ring_piece_first[input];
  for (std::size_t r = 0; r + 1 < firsts.size(); ++r) {
    bool known = false;
    Side side = Side::outside;
    for (std::uint32_t k = firsts[r]; k < firsts[r + 1]; ++k) {
      const Piece& piece = ps[k];
      if (piece.overlap_edge) {
        const bool same = std::binary_search(shared.begin(), shared.end(),
                                             Segment{piece.from, piece.to}, segment_less);
        const bool reversed =
            !same && std::binary_search(shared.begin(), shared.end(), Segment{piece.to, piece.from},
                                        segment_less);
        if (same || reversed) {
          // Both inputs lie on the same side of a piece that runs the same way in both:
          // it bounds the intersection, once (taken from the subject).
          if (same && input == 0) {
            const Edge& e = edges[piece.edge];
            kept.push_back({piece.from, piece.to, {false, e.ring, e.origin}});
          }
          known = false;
          continue;
        }
      }
      if (known && !piece.on_boundary) {
        // The side changes at each proper crossing and nowhere else.
        if (piece.flips % 2) side = side == Side::inside ? Side::outside : Side::inside;
      } else {
        side = classify(piece, other);
        known = side != Side::boundary;
      }
      if (side == Side::inside) {
        const Edge& e = edges[piece.edge];
        kept.push_back({piece.from, piece.to, {input == 1, e.ring, e.origin}});
      }
    }
  }
}

// One closed loop of kept pieces (stack[begin..]) becomes a cleaned ring, or nothing when
// it has no area.
void WeilerAthertonClipper::Scratch::emit_loop(std::size_t begin, std::vector<Ring>& out_rings,
                                               std::vector<std::vector<EdgeOrigin>>& out_origins) {
  const std::size_t n = stack.size() - begin;
  loop_points.clear();
  loop_origins.clear();
  for (std::size_t k = begin; k < stack.size(); ++k) {
    loop_points.push_back(kept[stack[k]].from);
    loop_origins.push_back(kept[stack[k]].origin);
  }
  // A circular linked list; a vertex leaves it when it joins two pieces of one input edge,
  // starts a zero-length edge, or is the tip of a spike. Each removal rechecks the two
  // neighbours, so the work is linear.
  link_next.resize(n);
  link_prev.resize(n);
  removed.assign(n, 0);
  work.clear();
  for (std::uint32_t k = 0; k < n; ++k) {
    link_next[k] = k + 1 == n ? 0 : k + 1;
    link_prev[k] = k == 0 ? static_cast<std::uint32_t>(n - 1) : k - 1;
    work.push_back(k);
  }
  std::size_t alive = n;
  while (!work.empty() && alive >= 3) {
    const std::uint32_t v = work.back();
    work.pop_back();
    if (removed[v]) continue;
    const std::uint32_t p = link_prev[v], q = link_next[v];
    const Point2d pv = loop_points[p], vv = loop_points[v], qv = loop_points[q];
    bool remove = false;
    EdgeOrigin joined = loop_origins[p];
    if (loop_origins[p] == loop_origins[v]) {
      remove = true;
    } else if (vv == qv) {
      remove = true;
    } else if (pv == vv) {
      remove = true;
      joined = loop_origins[v];
    } else if (orient2d(pv, vv, qv) == 0 && dot(pv - vv, qv - vv) > 0) {
      remove = true;
      const Vec2d to_p = pv - vv, to_q = qv - vv;
      joined = dot(to_q, to_q) >= dot(to_p, to_p) ? loop_origins[v] : loop_origins[p];
    }
    if (!remove) continue;
    removed[v] = 1;
    --alive;
    loop_origins[p] = joined;
    link_next[p] = q;
    link_prev[q] = p;
    work.push_back(p);
    work.push_back(q);
  }
  if (alive < 3) return;
  std::uint32_t start = 0;
  while (removed[start])
    ++start;
  Ring ring;
  std::vector<EdgeOrigin> origin;
  ring.reserve(alive);
  origin.reserve(alive);
  std::uint32_t low = start;
  for (std::uint32_t v = start;;) {
    ring.push_back(loop_points[v]);
    origin.push_back(loop_origins[v]);
    const Point2d pv = loop_points[v], lv = loop_points[low];
    if (pv.y < lv.y || (pv.y == lv.y && pv.x < lv.x)) low = v;
    v = link_next[v];
    if (v == start) break;
  }
  if (orient2d(loop_points[link_prev[low]], loop_points[low], loop_points[link_next[low]]) == 0) {
    return;  // no turn at the extreme vertex: a degenerate loop, no area
  }
  out_rings.push_back(std::move(ring));
  out_origins.push_back(std::move(origin));
}

Status WeilerAthertonClipper::Scratch::trace(MultiPolygon& out, ClipOrigins* origins) {
  const auto m = static_cast<std::uint32_t>(kept.size());
  if (m == 0) return {};
  by_from.resize(m);
  for (std::uint32_t k = 0; k < m; ++k)
    by_from[k] = k;
  std::sort(by_from.begin(), by_from.end(), [this](std::uint32_t x, std::uint32_t y) {
    return point_less(kept[x].from, kept[y].from);
  });
  // Nodes: runs of equal `from` in by_from; node_first[n] is the run's start.
  from_node.resize(m);
  to_node.resize(m);
  node_first.clear();
  for (std::uint32_t k = 0; k < m; ++k) {
    if (k == 0 || kept[by_from[k]].from != kept[by_from[k - 1]].from) node_first.push_back(k);
    from_node[by_from[k]] = static_cast<std::uint32_t>(node_first.size() - 1);
  }
  const auto nodes = static_cast<std::uint32_t>(node_first.size());
  node_first.push_back(m);
  for (std::uint32_t k = 0; k < m; ++k) {
    const Point2d to = kept[k].to;
    auto it = std::lower_bound(
        by_from.begin(), by_from.end(), to,
        [this](std::uint32_t x, Point2d p) { return point_less(kept[x].from, p); });
    to_node[k] = it != by_from.end() && kept[*it].from == to
                     ? from_node[*it]
                     : kNone;  // no piece leaves there: a dead end
  }

  used.assign(m, 0);
  node_position.assign(nodes, kNone);
  std::vector<Ring> rings;
  std::vector<std::vector<EdgeOrigin>> ring_origins;
  for (const std::uint32_t first : by_from) {
    if (used[first]) continue;
    // Walk from `first` until it closes.
    walk.clear();
    walk.push_back(first);
    used[first] = 1;
    bool closed = false;
    for (std::uint32_t current = first;;) {
      const std::uint32_t node = to_node[current];
      if (node == kNone) break;
      const Point2d v = kept[current].to, back = kept[current].from;
      std::uint32_t best = kNone;
      int best_half = 0;
      for (std::uint32_t s = node_first[node]; s < node_first[node + 1]; ++s) {
        const std::uint32_t cand = by_from[s];
        if (used[cand] && cand != first) continue;
        // Clockwise angle from the way back (v -> back) to the candidate: half 0 holds
        // (0, pi], half 1 holds (pi, 2 pi]; the smallest angle is the sharpest left turn.
        const Point2d q = kept[cand].to;
        const int o = orient2d(v, back, q);
        const int half = o < 0 || (o == 0 && dot(q - v, back - v) < 0) ? 0 : 1;
        if (best == kNone || half < best_half ||
            (half == best_half && orient2d(v, kept[best].to, q) > 0)) {
          best = cand;
          best_half = half;
        }
      }
      if (best == kNone) break;
      if (best == first) {
        closed = true;
        break;
      }
      used[best] = 1;
      walk.push_back(best);
      current = best;
    }
    if (!closed) continue;  // an inconsistent graph (rounding): the open chain is dropped
    // Split the walk where it revisits a vertex: each loop is then a simple ring.
    stack.clear();
    for (const std::uint32_t piece : walk) {
      const std::uint32_t node = from_node[piece];
      if (node_position[node] != kNone) {
        const std::size_t begin = node_position[node];
        for (std::size_t k = begin; k < stack.size(); ++k)
          node_position[from_node[stack[k]]] = kNone;
        emit_loop(begin, rings, ring_origins);
        stack.resize(begin);
      }
      node_position[node] = static_cast<std::uint32_t>(stack.size());
      stack.push_back(piece);
    }
    for (const std::uint32_t piece : stack)
      node_position[from_node[piece]] = kNone;
    emit_loop(0, rings, ring_origins);
  }

  // Shells (counter-clockwise) and holes (clockwise); each hole goes to the smallest shell
  // that contains it.
  std::vector<std::uint32_t> shells, holes;
  std::vector<double> areas(rings.size());
  for (std::uint32_t k = 0; k < rings.size(); ++k) {
    areas[k] = signed_area(rings[k]);
    (areas[k] > 0 ? shells : holes).push_back(k);
  }
  // The exact orientation decided by emit_loop agrees with the sign of the area except
  // for slivers far below rounding; the area sign is what every consumer reads.
  std::vector<std::uint32_t> polygon_of(rings.size(), kNone);
  for (std::uint32_t s = 0; s < shells.size(); ++s) {
    polygon_of[shells[s]] = s;
    out.push_back({std::move(rings[shells[s]]), {}});
    if (origins) origins->push_back({std::move(ring_origins[shells[s]])});
  }
  for (const std::uint32_t h : holes) {
    std::uint32_t best = kNone;
    for (std::uint32_t s = 0; s < shells.size(); ++s) {
      const Ring& shell = out[s].shell;
      if (best != kNone && areas[shells[s]] >= areas[shells[best]]) continue;
      Side side = Side::boundary;
      for (std::size_t k = 0; k < rings[h].size() && side == Side::boundary; ++k) {
        // Point in the shell ring, exact: crossing count over its edges.
        const Point2d p = rings[h][k];
        bool inside = false;
        side = Side::outside;
        for (std::size_t i = 0, n = shell.size(); i < n; ++i) {
          const Point2d a = shell[i], b = shell[(i + 1) % n];
          if (a == p) {
            side = Side::boundary;
            break;
          }
          if ((a.y > p.y) != (b.y > p.y)) {
            const int o = orient2d(a, b, p);
            if (o == 0) {
              side = Side::boundary;
              break;
            }
            if ((o > 0) == (b.y > a.y)) inside = !inside;
          } else if (a.y == p.y && b.y == p.y && p.x >= std::min(a.x, b.x) &&
                     p.x <= std::max(a.x, b.x)) {
            side = Side::boundary;
            break;
          }
        }
        if (side != Side::boundary) side = inside ? Side::inside : Side::outside;
      }
      if (side == Side::inside) best = s;
    }
    if (best == kNone) {
      return make_error(
          "Weiler-Atherton: a hole of the result lies in no shell (the inputs are too close "
          "to degenerate for double precision)");
    }
    out[best].holes.push_back(std::move(rings[h]));
    if (origins) (*origins)[best].push_back(std::move(ring_origins[h]));
  }
  return {};
}

Result<MultiPolygon> WeilerAthertonClipper::intersect(const MultiPolygon& subject,
                                                      const MultiPolygon& window,
                                                      ClipOrigins* origins) {
  Scratch& s = *scratch_;
  s.edges.clear();
  s.rings[0].clear();
  s.rings[1].clear();
  s.events.clear();
  s.kept.clear();
  if (origins) origins->clear();
  if (Status st = s.load(subject, 0); !st.ok()) return st.error();
  if (Status st = s.load(window, 1); !st.ok()) return st.error();
  s.orient_rings(0);
  s.orient_rings(1);
  for (std::uint32_t k = 0; k < s.edges.size(); ++k)
    s.edges[s.edges[k].next].prev = k;
  s.degenerate_start.assign(s.edges.size(), 0);
  s.start_contact.assign(s.edges.size(), Contact{});
  s.overlapping.assign(s.edges.size(), 0);
  if (Status st = s.sweep(); !st.ok()) return st.error();
  for (std::uint8_t input = 0; input < 2; ++input) {
    if (Status st = s.validate_nesting(input); !st.ok()) return st.error();
  }
  std::sort(s.events.begin(), s.events.end(), [](const Event& x, const Event& y) {
    return x.edge < y.edge || (x.edge == y.edge && x.key < y.key);
  });
  // Events on an end of their edge: a touch puts that vertex on the other boundary; a
  // crossing whose rounded point fell there is counted on the vertex.
  s.start_flips.assign(s.edges.size(), 0);
  s.end_flips.assign(s.edges.size(), 0);
  for (const Event& ev : s.events) {
    const Edge& e = s.edges[ev.edge];
    if (ev.crossing) {
      s.start_flips[ev.edge] += ev.p == e.a;
      s.end_flips[ev.edge] += ev.p == e.b;
    } else if (ev.p == e.a) {
      s.mark_start(ev.edge, ev.contact);
    } else if (ev.p == e.b) {
      s.mark_end(ev.edge, ev.contact);
    }
  }
  for (std::uint8_t input = 0; input < 2; ++input)
    s.make_pieces(input);
  for (std::uint8_t input = 0; input < 2; ++input) {
    std::vector<Segment>& shared = s.overlap_pieces[input];
    shared.clear();
    for (const Piece& p : s.pieces[input])
      if (p.overlap_edge) shared.push_back({p.from, p.to});
    std::sort(shared.begin(), shared.end(), segment_less);
  }
  s.classify_pieces(0);
  s.classify_pieces(1);
  MultiPolygon out;
  if (Status st = s.trace(out, origins); !st.ok()) {
    if (origins) origins->clear();
    return st.error();
  }
  return out;
}

Result<MultiPolygon> clip_weiler_atherton(const MultiPolygon& subject, const MultiPolygon& window,
                                          ClipOrigins* origins) {
  thread_local WeilerAthertonClipper clipper;
  return clipper.intersect(subject, window, origins);
}

}  // namespace rastrum::geometry

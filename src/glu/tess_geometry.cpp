// The tessellator's geometry.
//
// 1. The polygon is projected onto the coordinate plane most nearly perpendicular to its
//    normal, dropping one coordinate (exact: no rounding), oriented so that counter-clockwise
//    about the normal is counter-clockwise in the plane.
// 2. The planar arrangement of all edges: each edge is split where another crosses it (a new
//    vertex, made by the combine callback) or where a vertex lies on it, until no two pieces
//    cross (rounded crossing points can leave new crossings; a few rounds settle them).
//    Coincident pieces are merged, each keeping the net number of edges along it.
// 3. The winding number on each side of each piece, counted along an upward ray from just
//    above it with exact orientation tests; the pieces whose sides differ under the winding
//    rule bound the region, and are directed with the region on their left.
// 4. Those pieces are chained into loops, turning at each vertex into the sector the region
//    occupies, so loops touch but never cross (boundary-only output).
// 5. Holes are bridged to the loop around them (the visible vertex of Eberly's method) and
//    each outer loop is cut into triangles by ear clipping.
// Every decision that depends on geometry is an exact orientation test on the projected
// coordinates; only the coordinates of new crossing vertices are rounded.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "glu/tess_p.hpp"

namespace rastrum::glu_tess {
namespace {

// --- exact orientation ------------------------------------------------------------------

void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  e = (a - (s - bv)) + (b - bv);
}

// Adds b to the nonoverlapping expansion e[0..n) (increasing magnitude), in place.
void grow(double* e, int& n, double b) {
  double q = b;
  for (int i = 0; i < n; ++i) {
    double s, err;
    two_sum(q, e[i], s, err);
    e[i] = err;
    q = s;
  }
  e[n++] = q;
}

int exact_orient(double ax, double ay, double bx, double by, double cx, double cy) {
  // (bx - ax)(cy - ay) - (by - ay)(cx - ax), each difference as a two-term sum and each
  // product split exactly with a fused multiply-add.
  double d[4][2];
  two_sum(bx, -ax, d[0][0], d[0][1]);
  two_sum(cy, -ay, d[1][0], d[1][1]);
  two_sum(by, -ay, d[2][0], d[2][1]);
  two_sum(cx, -ax, d[3][0], d[3][1]);
  double sum[16];
  int n = 0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double p = d[0][i] * d[1][j];
      grow(sum, n, p);
      grow(sum, n, std::fma(d[0][i], d[1][j], -p));
      const double q = d[2][i] * d[3][j];
      grow(sum, n, -q);
      grow(sum, n, -std::fma(d[2][i], d[3][j], -q));
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    if (sum[i] > 0) return 1;
    if (sum[i] < 0) return -1;
  }
  return 0;
}

struct P {
  double x, y;
};

bool operator==(P a, P b) {
  return a.x == b.x && a.y == b.y;
}
bool lex_less(P a, P b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

int orient(P a, P b, P c) {
  return orient2d(a.x, a.y, b.x, b.y, c.x, c.y);
}

// --- arrangement --------------------------------------------------------------------------

struct Node {
  P p;
  double xyz[3];
  void* data;
};

struct Edge {
  int a, b;
};

// Node ids by exact position: open addressing over the coordinates' bits. (A std::map
// would do, but its out-of-line members would be exported from the library.)
class PointIndex {
 public:
  int find(double x, double y) const {
    if (slots_.empty()) return -1;
    for (std::size_t i = hash(x, y) & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.id < 0) return -1;
      if (s.x == x && s.y == y) return s.id;
    }
  }
  void insert(double x, double y, int id) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    for (std::size_t i = hash(x, y) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i].id < 0) {
        slots_[i] = {x, y, id};
        ++size_;
        return;
      }
    }
  }

 private:
  struct Slot {
    double x, y;
    int id;
  };
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;

  static std::size_t hash(double x, double y) {
    std::uint64_t a, b;
    std::memcpy(&a, &x, sizeof a);
    std::memcpy(&b, &y, sizeof b);
    std::uint64_t h = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull + (a << 6));
    h ^= h >> 29;
    return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ull);
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : old.size() * 2, Slot{0, 0, -1});
    mask_ = slots_.size() - 1;
    size_ = 0;
    for (const Slot& s : old)
      if (s.id >= 0) insert(s.x, s.y, s.id);
  }
};

// The most rounds of splitting; each settles the crossings its rounded points made.
constexpr int kMaxRounds = 12;

class Tessellator {
 public:
  Tessellator(const Options& options, Sink& sink) : options_(options), sink_(sink) {}

  Status run(const std::vector<std::vector<InputVertex>>& contours) {
    project(contours);
    if (!split_edges()) return Status::kNeedCombine;
    merge_pieces();
    find_boundary();
    chain_loops();
    if (options_.boundary_only) {
      emit_loops();
    } else {
      triangulate();
    }
    return Status::kOk;
  }

 private:
  const Options& options_;
  Sink& sink_;
  std::vector<Node> nodes_;
  PointIndex node_at_;
  std::vector<Edge> edges_;
  // Merged pieces: a is lexicographically below b, count the net edges from a to b.
  struct Piece {
    int a, b, count;
  };
  std::vector<Piece> pieces_;
  std::vector<Edge> boundary_;  // region on the left
  std::vector<std::vector<int>> loops_;
  int axis_ = 2;
  double flip_ = 1;

  const P& at(int n) const { return nodes_[n].p; }

  int node_for(P p, const double xyz[3], void* data) {
    p.x += 0.0;  // -0 and +0 are one point
    p.y += 0.0;
    const int found = node_at_.find(p.x, p.y);
    if (found >= 0) return found;
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({p, {xyz[0], xyz[1], xyz[2]}, data});
    node_at_.insert(p.x, p.y, id);
    return id;
  }

  void project(const std::vector<std::vector<InputVertex>>& contours) {
    double n[3] = {options_.normal[0], options_.normal[1], options_.normal[2]};
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) compute_normal(contours, n);
    int axis = 2;
    if (std::fabs(n[0]) > std::fabs(n[1]) && std::fabs(n[0]) > std::fabs(n[2]))
      axis = 0;
    else if (std::fabs(n[1]) > std::fabs(n[2]))
      axis = 1;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double flip = n[axis] < 0 ? -1.0 : 1.0;
    axis_ = axis;
    flip_ = flip;
    for (const auto& contour : contours) {
      int first = -1, previous = -1;
      for (const InputVertex& vertex : contour) {
        const P p{flip * vertex.xyz[u], vertex.xyz[v]};
        const int node = node_for(p, vertex.xyz, vertex.data);
        if (first < 0) first = node;
        if (previous >= 0 && previous != node) edges_.push_back({previous, node});
        previous = node;
      }
      if (previous >= 0 && previous != first) edges_.push_back({previous, first});
    }
  }

  // Newell's normal (the vector area), or when that vanishes (a figure eight, a line) the
  // largest cross product from the first vertex; (0, 0, 1) when every vertex is collinear.
  static void compute_normal(const std::vector<std::vector<InputVertex>>& contours, double n[3]) {
    long double s[3] = {0, 0, 0};
    const InputVertex* origin = nullptr;
    for (const auto& contour : contours) {
      for (std::size_t i = 0; i < contour.size(); ++i) {
        if (!origin) origin = &contour[i];
        const double* a = contour[i].xyz;
        const double* b = contour[(i + 1) % contour.size()].xyz;
        for (int k = 0; k < 3; ++k) {
          const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
          s[k] += static_cast<long double>(a[k1] - origin->xyz[k1]) * (b[k2] - origin->xyz[k2]) -
                  static_cast<long double>(a[k2] - origin->xyz[k2]) * (b[k1] - origin->xyz[k1]);
        }
      }
    }
    for (int k = 0; k < 3; ++k)
      n[k] = static_cast<double>(s[k]);
    if (n[0] != 0 || n[1] != 0 || n[2] != 0 || !origin) {
      if (!origin) n[2] = 1;
      return;
    }
    // Farthest vertex from the origin, then the vertex making the largest cross product.
    const double* o = origin->xyz;
    double far[3] = {0, 0, 0}, best = 0;
    for (const auto& contour : contours) {
      for (const InputVertex& vertex : contour) {
        double d[3], len = 0;
        for (int k = 0; k < 3; ++k)
          d[k] = vertex.xyz[k] - o[k], len += d[k] * d[k];
        if (len > best) best = len, std::copy(d, d + 3, far);
      }
    }
    best = 0;
    for (const auto& contour : contours) {
      for (const InputVertex& vertex : contour) {
        double d[3], c[3];
        for (int k = 0; k < 3; ++k)
          d[k] = vertex.xyz[k] - o[k];
        c[0] = far[1] * d[2] - far[2] * d[1];
        c[1] = far[2] * d[0] - far[0] * d[2];
        c[2] = far[0] * d[1] - far[1] * d[0];
        const double len = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if (len > best) best = len, std::copy(c, c + 3, n);
      }
    }
    if (best == 0) n[0] = 0, n[1] = 0, n[2] = 1;
  }

  // Whether q lies strictly inside the segment a-b, given that the three are collinear.
  static bool strictly_between(P a, P b, P q) {
    if (a == q || b == q) return false;
    if (a.x != b.x) return (a.x < q.x) == (q.x < b.x) && q.x != a.x && q.x != b.x;
    return (a.y < q.y) == (q.y < b.y) && q.y != a.y && q.y != b.y;
  }

  // The crossing of edges i and j (which cross properly): a node, made through the combine
  // callback unless a node already sits at the rounded point. -1 when no vertex can be made.
  int crossing(const Edge& e, const Edge& f) {
    const P p0 = at(e.a), p1 = at(e.b), q0 = at(f.a), q1 = at(f.b);
    const long double rx = static_cast<long double>(p1.x) - p0.x,
                      ry = static_cast<long double>(p1.y) - p0.y;
    const long double sx = static_cast<long double>(q1.x) - q0.x,
                      sy = static_cast<long double>(q1.y) - q0.y;
    const long double wx = static_cast<long double>(q0.x) - p0.x,
                      wy = static_cast<long double>(q0.y) - p0.y;
    const long double denominator = rx * sy - ry * sx;
    long double s = (wx * sy - wy * sx) / denominator;
    long double t = (wx * ry - wy * rx) / denominator;
    s = std::clamp<long double>(s, 0, 1);
    t = std::clamp<long double>(t, 0, 1);
    P p{static_cast<double>(p0.x + s * rx), static_cast<double>(p0.y + s * ry)};
    // Keep the point within both edges' bounding boxes.
    const double lox = std::max(std::min(p0.x, p1.x), std::min(q0.x, q1.x));
    const double hix = std::min(std::max(p0.x, p1.x), std::max(q0.x, q1.x));
    const double loy = std::max(std::min(p0.y, p1.y), std::min(q0.y, q1.y));
    const double hiy = std::min(std::max(p0.y, p1.y), std::max(q0.y, q1.y));
    p.x = std::clamp(p.x, lox, hix);
    p.y = std::clamp(p.y, loy, hiy);
    const int found = node_at_.find(p.x + 0.0, p.y + 0.0);
    if (found >= 0) return found;
    // Each edge gives half the weight, split between its ends by where the (rounded) point
    // falls along it: nearly parallel edges make s and t themselves unreliable.
    auto along = [&](P a, long double dx, long double dy) {
      const long double len2 = dx * dx + dy * dy;
      return std::clamp<long double>(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0, 1);
    };
    s = along(p0, rx, ry);
    t = along(q0, sx, sy);
    const float weights[4] = {static_cast<float>((1 - s) / 2), static_cast<float>(s / 2),
                              static_cast<float>((1 - t) / 2), static_cast<float>(t / 2)};
    const Node* ends[4] = {&nodes_[e.a], &nodes_[e.b], &nodes_[f.a], &nodes_[f.b]};
    double xyz[3] = {0, 0, 0};
    void* data[4];
    const double w[4] = {static_cast<double>((1 - s) / 2), static_cast<double>(s / 2),
                         static_cast<double>((1 - t) / 2), static_cast<double>(t / 2)};
    for (int i = 0; i < 4; ++i) {
      data[i] = ends[i]->data;
      for (int k = 0; k < 3; ++k)
        xyz[k] += w[i] * ends[i]->xyz[k];
    }
    // In the plane the new vertex is exactly the point every later test uses; only the
    // dropped coordinate is interpolated.
    xyz[(axis_ + 1) % 3] = flip_ * p.x;
    xyz[(axis_ + 2) % 3] = p.y;
    void* made = sink_.combine(xyz, data, weights);
    if (!made) return -1;
    return node_for(p, xyz, made);
  }

  // Splits edges until no two cross and no vertex lies inside an edge. False when a crossing
  // needs a vertex that cannot be made.
  bool split_edges() {
    for (int round = 0; round < kMaxRounds; ++round) {
      std::vector<std::vector<int>> splits(edges_.size());
      std::vector<int> order(edges_.size());
      for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = static_cast<int>(i);
      auto min_x = [&](int i) { return std::min(at(edges_[i].a).x, at(edges_[i].b).x); };
      auto max_x = [&](int i) { return std::max(at(edges_[i].a).x, at(edges_[i].b).x); };
      std::sort(order.begin(), order.end(), [&](int i, int j) { return min_x(i) < min_x(j); });
      std::vector<int> active;
      bool any = false;
      for (int i : order) {
        const double x = min_x(i);
        std::erase_if(active, [&](int j) { return max_x(j) < x; });
        const Edge e = edges_[i];
        for (int j : active) {
          const Edge f = edges_[j];
          const P p0 = at(e.a), p1 = at(e.b), q0 = at(f.a), q1 = at(f.b);
          if (std::max(p0.y, p1.y) < std::min(q0.y, q1.y) ||
              std::max(q0.y, q1.y) < std::min(p0.y, p1.y))
            continue;
          const int o1 = orient(p0, p1, q0), o2 = orient(p0, p1, q1);
          const int o3 = orient(q0, q1, p0), o4 = orient(q0, q1, p1);
          if (o1 * o2 < 0 && o3 * o4 < 0) {
            const int n = crossing(e, f);
            if (n < 0) return false;
            splits[i].push_back(n);
            splits[j].push_back(n);
            any = true;
            continue;
          }
          auto touch = [&](int edge, P a, P b, int o, int node) {
            if (o == 0 && strictly_between(a, b, at(node))) {
              splits[edge].push_back(node);
              any = true;
            }
          };
          touch(i, p0, p1, o1, f.a);
          touch(i, p0, p1, o2, f.b);
          touch(j, q0, q1, o3, e.a);
          touch(j, q0, q1, o4, e.b);
        }
        active.push_back(i);
      }
      if (!any) return true;
      std::vector<Edge> next;
      next.reserve(edges_.size() * 2);
      for (std::size_t i = 0; i < edges_.size(); ++i) {
        const Edge e = edges_[i];
        auto& cut = splits[i];
        if (cut.empty()) {
          next.push_back(e);
          continue;
        }
        const P a = at(e.a), b = at(e.b);
        const long double dx = static_cast<long double>(b.x) - a.x,
                          dy = static_cast<long double>(b.y) - a.y;
        auto along = [&](int n) { return (at(n).x - a.x) * dx + (at(n).y - a.y) * dy; };
        std::sort(cut.begin(), cut.end(), [&](int m, int n) { return along(m) < along(n); });
        cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
        int from = e.a;
        for (int n : cut) {
          if (n == from || n == e.b) continue;
          next.push_back({from, n});
          from = n;
        }
        if (from != e.b) next.push_back({from, e.b});
      }
      edges_ = std::move(next);
    }
    return true;
  }

  void merge_pieces() {
    // Each edge as (lower end, upper end, +1 or -1), sorted so that coincident ones meet.
    std::vector<Piece> all;
    all.reserve(edges_.size());
    for (const Edge& e : edges_) {
      if (e.a == e.b) continue;
      if (lex_less(at(e.a), at(e.b))) {
        all.push_back({e.a, e.b, 1});
      } else {
        all.push_back({e.b, e.a, -1});
      }
    }
    std::sort(all.begin(), all.end(),
              [](const Piece& p, const Piece& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; });
    for (std::size_t i = 0; i < all.size();) {
      Piece merged = all[i];
      merged.count = 0;
      for (; i < all.size() && all[i].a == merged.a && all[i].b == merged.b; ++i)
        merged.count += all[i].count;
      if (merged.count != 0) pieces_.push_back(merged);
    }
  }

  bool inside(long long w) const {
    switch (options_.winding_rule) {
      case GLU_TESS_WINDING_NONZERO:
        return w != 0;
      case GLU_TESS_WINDING_POSITIVE:
        return w > 0;
      case GLU_TESS_WINDING_NEGATIVE:
        return w < 0;
      case GLU_TESS_WINDING_ABS_GEQ_TWO:
        return w >= 2 || w <= -2;
      default:
        return (w % 2) != 0;
    }
  }

  // The winding number just left of each piece (directed from its lexicographically lower
  // end), counted along a ray from just past its lower end towards its left. Vertical pieces
  // are handled in the frame turned a quarter clockwise, where they run along x (orientation
  // is the same in both frames). A sweep over x keeps the pieces the rays can meet.
  std::vector<long long> windings_left() const {
    std::vector<long long> w(pieces_.size(), 0);
    struct Span {
      P e0, e1;
      long long count;
    };
    for (const bool turned : {false, true}) {
      auto fr = [&](int n) { return turned ? P{at(n).y, -at(n).x} : at(n); };
      // Rays start from the pieces vertical in the original frame only when turned.
      std::vector<int> queries;
      std::vector<Span> spans;
      std::vector<int> span_piece;
      for (std::size_t i = 0; i < pieces_.size(); ++i) {
        const Piece& e = pieces_[i];
        const bool vertical = at(e.a).x == at(e.b).x;
        if (vertical == turned) queries.push_back(static_cast<int>(i));
        P e0 = fr(e.a), e1 = fr(e.b);
        long long c = e.count;
        if (lex_less(e1, e0)) std::swap(e0, e1), c = -c;
        if (e0.x == e1.x) continue;  // along the ray's direction: never crossed
        spans.push_back({e0, e1, c});
        span_piece.push_back(static_cast<int>(i));
      }
      std::vector<int> by_start(spans.size());
      for (std::size_t i = 0; i < by_start.size(); ++i)
        by_start[i] = static_cast<int>(i);
      std::sort(by_start.begin(), by_start.end(),
                [&](int i, int j) { return spans[i].e0.x < spans[j].e0.x; });
      std::sort(queries.begin(), queries.end(),
                [&](int i, int j) { return fr(pieces_[i].a).x < fr(pieces_[j].a).x; });
      std::vector<int> active;
      std::size_t next = 0;
      for (const int k : queries) {
        const P a = fr(pieces_[k].a), b = fr(pieces_[k].b);
        // The ray runs at x = a.x + epsilon: a span must start at or before a.x and end after.
        while (next < by_start.size() && spans[by_start[next]].e0.x <= a.x)
          active.push_back(by_start[next++]);
        std::erase_if(active, [&](int i) { return spans[i].e1.x <= a.x; });
        long long sum = 0;
        for (const int i : active) {
          if (span_piece[i] == k) continue;
          const Span& e = spans[i];
          bool above;
          if (e.e0.x < a.x) {
            const int o = orient(e.e0, e.e1, a);
            above = o != 0 ? o < 0 : orient(a, b, e.e1) > 0;
          } else if (e.e0.y != a.y) {
            above = e.e0.y > a.y;
          } else {
            above = orient(a, b, e.e1) > 0;
          }
          // An upward ray crossing an edge that runs towards +x leaves its left side.
          if (above) sum -= e.count;
        }
        w[k] = sum;
      }
    }
    return w;
  }

  void find_boundary() {
    const std::vector<long long> left_of_piece = windings_left();
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
      const long long left = left_of_piece[k];
      const long long right = left - pieces_[k].count;
      const bool in_left = inside(left), in_right = inside(right);
      if (in_left == in_right) continue;
      if (in_left) {
        boundary_.push_back({pieces_[k].a, pieces_[k].b});
      } else {
        boundary_.push_back({pieces_[k].b, pieces_[k].a});
      }
    }
  }

  // Clockwise angle class of direction v->w from direction v->r: 0 in (0, pi), 1 at pi,
  // 2 in (pi, 2 pi), 3 at 2 pi (the same direction).
  int cw_class(int v, int r, int w) const {
    const int o = orient(at(v), at(r), at(w));
    if (o < 0) return 0;
    if (o > 0) return 2;
    const P pv = at(v), pr = at(r), pw = at(w);
    const bool same =
        pr.x != pv.x ? (pr.x > pv.x) == (pw.x > pv.x) : (pr.y > pv.y) == (pw.y > pv.y);
    return same ? 3 : 1;
  }

  // Whether v->w1 comes before v->w2 turning clockwise from v->r.
  bool cw_before(int v, int r, int w1, int w2) const {
    const int c1 = cw_class(v, r, w1), c2 = cw_class(v, r, w2);
    if (c1 != c2) return c1 < c2;
    if (c1 == 1 || c1 == 3) return false;
    return orient(at(v), at(w1), at(w2)) < 0;
  }

  void chain_loops() {
    std::vector<std::vector<int>> out(nodes_.size());
    for (std::size_t i = 0; i < boundary_.size(); ++i)
      out[boundary_[i].a].push_back(static_cast<int>(i));
    std::vector<bool> used(boundary_.size(), false);
    for (std::size_t start = 0; start < boundary_.size(); ++start) {
      if (used[start]) continue;
      std::vector<int> loop;
      int e = static_cast<int>(start);
      for (std::size_t steps = 0; steps <= boundary_.size(); ++steps) {
        used[e] = true;
        loop.push_back(boundary_[e].a);
        const int u = boundary_[e].a, v = boundary_[e].b;
        // Into the sector the region fills: the first boundary edge clockwise from v->u.
        int next = -1;
        for (int candidate : out[v]) {
          if (next < 0 || cw_before(v, u, boundary_[candidate].b, boundary_[next].b))
            next = candidate;
        }
        if (next < 0 || used[next]) break;
        e = next;
      }
      if (loop.size() >= 3) loops_.push_back(std::move(loop));
    }
  }

  void emit_loops() {
    for (const auto& loop : loops_) {
      sink_.begin(GL_LINE_LOOP);
      for (int n : loop)
        sink_.vertex(nodes_[n].data);
      sink_.end();
    }
  }

  // --- triangulation ----------------------------------------------------------------------

  struct RingVertex {
    int node, prev, next;
    bool boundary;  // the edge to next is an edge of the region's boundary
  };
  std::vector<RingVertex> ring_;
  bool begun_ = false;
  int last_flag_ = -1;

  int make_ring(const std::vector<int>& loop) {
    const int first = static_cast<int>(ring_.size());
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n; ++i)
      ring_.push_back({loop[i], first + (i + n - 1) % n, first + (i + 1) % n, true});
    return first;
  }

  long double loop_area(const std::vector<int>& loop) const {
    long double area = 0;
    const P o = at(loop[0]);
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
      const P p = at(loop[i]), q = at(loop[i + 1]);
      area += (static_cast<long double>(p.x) - o.x) * (static_cast<long double>(q.y) - o.y) -
              (static_cast<long double>(p.y) - o.y) * (static_cast<long double>(q.x) - o.x);
    }
    return area;
  }

  // Whether direction from p towards d lies strictly inside the ring's interior wedge at
  // ring vertex r (from r->next counter-clockwise to r->prev).
  bool wedge_contains(int r, P d) const {
    const P p = at(ring_[r].node), next = at(ring_[ring_[r].next].node),
            prev = at(ring_[ring_[r].prev].node);
    if (orient(p, next, prev) > 0) return orient(p, next, d) > 0 && orient(p, d, prev) > 0;
    return !(orient(p, prev, d) >= 0 && orient(p, d, next) >= 0);
  }

  void triangulate() {
    std::vector<int> group(loops_.size(), -1);
    std::vector<int> holes;
    std::vector<int> first(loops_.size(), -1);
    for (std::size_t i = 0; i < loops_.size(); ++i) {
      first[i] = make_ring(loops_[i]);
      if (loop_area(loops_[i]) > 0) {
        group[i] = static_cast<int>(i);
      } else {
        holes.push_back(static_cast<int>(i));
      }
    }
    // The rightmost vertex of each hole (largest x, then y); holes bridged right to left.
    std::vector<int> rightmost(loops_.size(), -1);
    for (int h : holes) {
      int best = first[h];
      for (std::size_t i = 0; i < loops_[h].size(); ++i) {
        const int r = first[h] + static_cast<int>(i);
        if (lex_less(at(ring_[best].node), at(ring_[r].node))) best = r;
      }
      rightmost[h] = best;
    }
    std::sort(holes.begin(), holes.end(), [&](int g, int h) {
      return lex_less(at(ring_[rightmost[h]].node), at(ring_[rightmost[g]].node));
    });
    for (int h : holes)
      bridge(h, rightmost[h], first, group);
    for (std::size_t i = 0; i < loops_.size(); ++i) {
      if (group[i] == static_cast<int>(i)) clip_ears(first[i], ring_size(first[i]));
    }
    if (begun_) sink_.end();
  }

  int ring_size(int start) const {
    int n = 0, r = start;
    do {
      ++n;
      r = ring_[r].next;
    } while (r != start);
    return n;
  }

  // Joins hole h to the ring around it at a vertex visible from its rightmost vertex m.
  void bridge(int h, int m, const std::vector<int>& first, std::vector<int>& group) {
    const P pm = at(ring_[m].node);
    // The nearest boundary edge to the right of m, along the ray at y = m.y + epsilon.
    int hit = -1, hit_loop = -1;
    P hit_lo{}, hit_hi{};
    for (std::size_t l = 0; l < loops_.size(); ++l) {
      if (static_cast<int>(l) == h) continue;
      const auto& loop = loops_[l];
      for (std::size_t i = 0; i < loop.size(); ++i) {
        P lo = at(loop[i]), hi = at(loop[(i + 1) % loop.size()]);
        if (lo.y > hi.y) std::swap(lo, hi);
        if (!(lo.y <= pm.y && pm.y < hi.y)) continue;
        const int o = orient(lo, hi, pm);
        const bool right = o != 0 ? o > 0 : hi.x > pm.x;
        if (!right) continue;
        // Nearer than the current hit: left of it at y = m.y + epsilon.
        if (hit >= 0 && !left_of(lo, hi, hit_lo, hit_hi)) continue;
        hit = first[l] + static_cast<int>(i);
        hit_loop = static_cast<int>(l);
        hit_lo = lo;
        hit_hi = hi;
      }
    }
    if (hit < 0 || group[hit_loop] < 0) return;  // nowhere to attach it: dropped
    // Candidate: the hit edge's end of larger x, then any vertex of the group in the triangle
    // (m, hit point, candidate) at the smallest angle from the ray.
    // A lower end on the ray itself leaves only the ray's own segment to search.
    const bool upper = hit_hi.x >= hit_lo.x && !(hit_lo.y == pm.y && hit_lo.x > pm.x);
    P best = upper ? hit_hi : hit_lo;
    const int g = group[hit_loop];
    // The group's ring as it stands (earlier holes included), by traversal.
    auto visit_group = [&](auto&& fn) {
      int r = first[g];
      do {
        fn(r);
        r = ring_[r].next;
      } while (r != first[g]);
    };
    {
      const P cand = best;
      visit_group([&](int r) {
        const P q = at(ring_[r].node);
        if (q == pm || q == cand) return;
        if (!(q.x > pm.x)) return;
        if (upper ? q.y < pm.y : q.y > pm.y) return;
        if (orient(hit_lo, hit_hi, q) <= 0) return;
        const int side = orient(pm, cand, q);
        if (upper ? side > 0 : side < 0) return;
        const int turn = orient(pm, best, q);
        const bool better = upper ? turn < 0 : turn > 0;
        const bool nearer = turn == 0 && lex_less(q, best);
        if (better || nearer) best = q;
      });
    }
    // The occurrence of that point whose interior wedge looks towards m.
    int target = -1;
    visit_group([&](int r) {
      if (target < 0 && at(ring_[r].node) == best && wedge_contains(r, pm)) target = r;
    });
    if (target < 0) {
      visit_group([&](int r) {
        if (target < 0 && at(ring_[r].node) == best) target = r;
      });
    }
    if (target < 0) return;
    // target -> m -> (hole) -> m' -> target' -> target's old next.
    const int m2 = static_cast<int>(ring_.size());
    ring_.push_back(ring_[m]);
    const int t2 = static_cast<int>(ring_.size());
    ring_.push_back(ring_[target]);
    const int hole_prev = ring_[m].prev, target_next = ring_[target].next;
    ring_[m2].prev = hole_prev;
    ring_[hole_prev].next = m2;
    ring_[m2].next = t2;
    ring_[m2].boundary = false;
    ring_[t2].prev = m2;
    ring_[t2].next = target_next;
    ring_[target_next].prev = t2;
    ring_[target].next = m;
    ring_[target].boundary = false;
    ring_[m].prev = target;
    group[h] = g;
  }

  // For two edges spanning y = y0 + epsilon (lo below hi), not crossing: whether the first
  // lies left of the second there.
  static bool left_of(P a0, P a1, P b0, P b1) {
    if (a0.y >= b0.y) {
      const int o = orient(b0, b1, a0);
      if (o != 0) return o > 0;
      return orient(b0, b1, a1) > 0;
    }
    const int o = orient(a0, a1, b0);
    if (o != 0) return o < 0;
    return orient(a0, a1, b1) < 0;
  }

  void emit(int a, int b, int c, bool closing_boundary) {
    if (!begun_) {
      sink_.begin(GL_TRIANGLES);
      begun_ = true;
    }
    const int corners[3] = {a, b, c};
    const bool flags[3] = {ring_[a].boundary, ring_[b].boundary, closing_boundary};
    for (int i = 0; i < 3; ++i) {
      if (options_.edge_flags && last_flag_ != static_cast<int>(flags[i])) {
        sink_.edge_flag(flags[i]);
        last_flag_ = flags[i];
      }
      sink_.vertex(nodes_[ring_[corners[i]].node].data);
    }
  }

  bool strictly_in_corner(P q, P q1, P q2, P d) const {
    return orient(q, q1, d) > 0 && orient(q, d, q2) > 0;
  }

  // Whether the triangle (prev, b, next) of a convex vertex b holds no part of the ring.
  bool is_ear(int b, int start) const {
    const int a = ring_[b].prev, c = ring_[b].next;
    const P pa = at(ring_[a].node), pb = at(ring_[b].node), pc = at(ring_[c].node);
    const double lox = std::min({pa.x, pb.x, pc.x}), hix = std::max({pa.x, pb.x, pc.x});
    const double loy = std::min({pa.y, pb.y, pc.y}), hiy = std::max({pa.y, pb.y, pc.y});
    int r = start;
    do {
      const int n = ring_[r].node;
      const P p = at(n);
      // Outside the triangle's box a vertex is neither in it nor one of its corners.
      if (r != a && r != b && r != c && p.x >= lox && p.x <= hix && p.y >= loy && p.y <= hiy) {
        const P pp = at(ring_[ring_[r].prev].node), pn = at(ring_[ring_[r].next].node);
        if (n == ring_[a].node || n == ring_[b].node || n == ring_[c].node) {
          // Another visit of a corner: its edges must stay out of the corner.
          const P q = p;
          const P q1 = n == ring_[a].node ? pb : n == ring_[b].node ? pc : pa;
          const P q2 = n == ring_[a].node ? pc : n == ring_[b].node ? pa : pb;
          if (strictly_in_corner(q, q1, q2, pp) || strictly_in_corner(q, q1, q2, pn)) return false;
          if (wedge_contains(r, q1) || wedge_contains(r, q2)) return false;
        } else if (orient(pa, pb, p) >= 0 && orient(pb, pc, p) >= 0 && orient(pc, pa, p) >= 0) {
          return false;
        }
      }
      r = ring_[r].next;
    } while (r != start);
    return true;
  }

  void remove(int b, int& start) {
    const int a = ring_[b].prev, c = ring_[b].next;
    ring_[a].next = c;
    ring_[c].prev = a;
    if (start == b) start = c;
  }

  void clip_ears(int start, int n) {
    int r = start;
    int tried = 0;
    bool relaxed = false;
    while (n >= 3) {
      const int a = ring_[r].prev, c = ring_[r].next;
      const P pa = at(ring_[a].node), pb = at(ring_[r].node), pc = at(ring_[c].node);
      if (n == 3) {
        if (orient(pa, pb, pc) > 0) emit(a, r, c, ring_[c].boundary);
        return;
      }
      const int o = orient(pa, pb, pc);
      bool take = false, drop = false;
      if (o > 0) {
        take = relaxed || is_ear(r, start);
      } else if (o == 0 && (relaxed || tried >= n)) {
        drop = true;  // no area: removing it leaves the region as it is
      }
      if (take || drop) {
        if (take) emit(a, r, c, false);
        // The new edge a -> c is a diagonal, or (a vertex without area) the two it replaces.
        ring_[a].boundary = drop && ring_[a].boundary && ring_[r].boundary;
        remove(r, start);
        --n;
        r = c;
        tried = 0;
        relaxed = false;
        continue;
      }
      r = c;
      ++tried;
      if (tried >= 2 * n) relaxed = true;  // no ear anywhere (rounding): force progress
      if (tried >= 4 * n) return;          // nothing convex left: no area to cut
    }
  }
};

}  // namespace

int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double l = (bx - ax) * (cy - ay);
  const double r = (by - ay) * (cx - ax);
  const double det = l - r;
  const double bound = 3.3306690738754716e-16 * (std::fabs(l) + std::fabs(r));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return exact_orient(ax, ay, bx, by, cx, cy);
}

Status tessellate(const std::vector<std::vector<InputVertex>>& contours, const Options& options,
                  Sink& sink) {
  Tessellator tessellator(options, sink);
  return tessellator.run(contours);
}

}  // namespace rastrum::glu_tess

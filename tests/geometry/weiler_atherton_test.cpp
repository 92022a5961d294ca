// Weiler-Atherton clipping against independent oracles: GEOS (area, number of pieces,
// validity of our output) over thousands of seeded random and degenerate cases, brute-force
// cell counting on integer grids, and the invariants the result must keep (orientation,
// edge origins, independence of the rings' starting vertex and direction, symmetry).
#include <geos_c.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rastrum/core/predicates.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/weiler_atherton.hpp"

namespace rastrum::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Iteration counts are scaled down under the sanitizers, which run about ten times slower.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 4;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kScale = 4;
#else
constexpr int kScale = 1;
#endif
#else
constexpr int kScale = 1;
#endif

class Rng {
 public:
  explicit Rng(std::uint32_t seed) : r_(seed) {}
  double u01() { return static_cast<double>(static_cast<std::uint32_t>(r_()) >> 8) * 0x1p-24; }
  double uni(double a, double b) { return a + (b - a) * u01(); }
  int below(int n) { return static_cast<int>(u01() * n); }

 private:
  std::mt19937 r_;
};

// ---------------------------------------------------------------------------------------
// GEOS as the oracle.

class Geos {
 public:
  Geos() : h_(GEOS_init_r()) {}
  ~Geos() { GEOS_finish_r(h_); }
  Geos(const Geos&) = delete;
  Geos& operator=(const Geos&) = delete;

  GEOSContextHandle_t handle() const { return h_; }

  GEOSGeometry* ring(const Ring& r) const {
    const auto n = static_cast<unsigned>(r.size());
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h_, n + 1, 2);
    for (unsigned k = 0; k <= n; ++k)
      GEOSCoordSeq_setXY_r(h_, seq, k, r[k % n].x, r[k % n].y);
    return GEOSGeom_createLinearRing_r(h_, seq);
  }
  GEOSGeometry* polygon(const Polygon& p) const {
    std::vector<GEOSGeometry*> holes;
    for (const Ring& h : p.holes)
      holes.push_back(ring(h));
    return GEOSGeom_createPolygon_r(h_, ring(p.shell), holes.data(),
                                    static_cast<unsigned>(holes.size()));
  }
  GEOSGeometry* multi(const MultiPolygon& m) const {
    std::vector<GEOSGeometry*> parts;
    for (const Polygon& p : m)
      parts.push_back(polygon(p));
    return GEOSGeom_createCollection_r(h_, GEOS_MULTIPOLYGON, parts.data(),
                                       static_cast<unsigned>(parts.size()));
  }
  double area(const GEOSGeometry* g) const {
    double a = 0;
    GEOSArea_r(h_, g, &a);
    return a;
  }
  // Polygons of more than `min_area` in g, looking through collections.
  int count_polygons(const GEOSGeometry* g, double min_area) const {
    const int type = GEOSGeomTypeId_r(h_, g);
    if (type == GEOS_POLYGON) return area(g) > min_area ? 1 : 0;
    if (type == GEOS_MULTIPOLYGON || type == GEOS_GEOMETRYCOLLECTION) {
      int n = 0;
      for (int k = 0, parts = GEOSGetNumGeometries_r(h_, g); k < parts; ++k)
        n += count_polygons(GEOSGetGeometryN_r(h_, g, k), min_area);
      return n;
    }
    return 0;
  }
  std::string invalid_reason(const GEOSGeometry* g) const {
    if (GEOSisValid_r(h_, g) == 1) return {};
    char* why = GEOSisValidReason_r(h_, g);
    std::string s = why ? why : "invalid";
    GEOSFree_r(h_, why);
    return s;
  }
  void destroy(GEOSGeometry* g) const { GEOSGeom_destroy_r(h_, g); }

 private:
  GEOSContextHandle_t h_;
};

const Geos& geos() {
  static const Geos g;
  return g;
}

double coordinate_scale(const MultiPolygon& a, const MultiPolygon& b) {
  double s = 1;
  for (const MultiPolygon* m : {&a, &b})
    for (const Polygon& p : *m)
      for (const Point2d q : p.shell)
        s = std::max({s, std::fabs(q.x), std::fabs(q.y)});
  return s;
}

std::string wkt(const MultiPolygon& m) {
  std::string s = "MULTIPOLYGON(";
  char buf[80];
  for (std::size_t i = 0; i < m.size(); ++i) {
    s += i ? ",(" : "(";
    for (std::size_t r = 0; r <= m[i].holes.size(); ++r) {
      const Ring& ring = r == 0 ? m[i].shell : m[i].holes[r - 1];
      s += r ? ",(" : "(";
      for (std::size_t k = 0; k <= ring.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%s%.17g %.17g", k ? "," : "", ring[k % ring.size()].x,
                      ring[k % ring.size()].y);
        s += buf;
      }
      s += ")";
    }
    s += ")";
  }
  return s + ")";
}

// Distance of p from the line through a and b, relative to the coordinates' size.
double line_distance(Point2d p, Point2d a, Point2d b) {
  const Vec2d d = b - a;
  return std::fabs(cross(d, p - a)) / std::sqrt(dot(d, d));
}

const Ring& input_ring(const MultiPolygon& m, std::uint32_t index) {
  for (const Polygon& p : m) {
    if (index == 0) return p.shell;
    if (index <= p.holes.size()) return p.holes[index - 1];
    index -= static_cast<std::uint32_t>(p.holes.size()) + 1;
  }
  ADD_FAILURE() << "origin names ring " << index << " past the input";
  static const Ring none{{0, 0}, {1, 0}, {0, 1}};
  return none;
}

// Orientation, no zero-area pieces, and every edge on the input edge it names.
void check_structure(const MultiPolygon& subject, const MultiPolygon& window,
                     const MultiPolygon& out, const ClipOrigins& origins, double scale) {
  ASSERT_EQ(origins.size(), out.size());
  for (std::size_t p = 0; p < out.size(); ++p) {
    ASSERT_EQ(origins[p].size(), out[p].holes.size() + 1);
    EXPECT_GT(signed_area(out[p].shell), 0) << "shell " << p << " is not counter-clockwise";
    for (const Ring& h : out[p].holes)
      EXPECT_LT(signed_area(h), 0) << "a hole of polygon " << p << " is not clockwise";
    for (std::size_t r = 0; r <= out[p].holes.size(); ++r) {
      const Ring& ring = r == 0 ? out[p].shell : out[p].holes[r - 1];
      ASSERT_GE(ring.size(), 3u);
      ASSERT_EQ(origins[p][r].size(), ring.size());
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const EdgeOrigin o = origins[p][r][k];
        const Ring& in = input_ring(o.on_window ? window : subject, o.ring);
        ASSERT_LT(o.edge, in.size());
        const Point2d a = in[o.edge], b = in[(o.edge + 1) % in.size()];
        for (const Point2d q : {ring[k], ring[(k + 1) % ring.size()]}) {
          if (q == a || q == b) continue;
          // Input vertices lie on other inputs' edges exactly; computed points within
          // rounding.
          const bool is_vertex =
              std::any_of(in.begin(), in.end(), [q](Point2d v) { return v == q; });
          if (is_vertex) {
            EXPECT_EQ(orient2d(a, b, q), 0);
          } else {
            EXPECT_LE(line_distance(q, a, b), 1e-9 * scale)
                << "output edge " << k << " of ring " << r << " of polygon " << p
                << " is off its origin edge";
          }
        }
      }
    }
  }
}

struct Counts {
  int cases = 0;
  int nonempty = 0;
};

// The full check of one pair against GEOS.
void check_pair(const MultiPolygon& subject, const MultiPolygon& window, Counts* counts = nullptr) {
  const Geos& g = geos();
  ClipOrigins origins;
  auto ours = clip_weiler_atherton(subject, window, &origins);
  ASSERT_TRUE(ours.ok()) << ours.error().message << "\nsubject " << wkt(subject) << "\nwindow "
                         << wkt(window);
  const double scale = coordinate_scale(subject, window);
  GEOSGeometry* gs = g.multi(subject);
  GEOSGeometry* gw = g.multi(window);
  GEOSGeometry* theirs = GEOSIntersection_r(g.handle(), gs, gw);
  ASSERT_NE(theirs, nullptr);
  const double their_area = g.area(theirs);
  const double our_area = area(*ours);
  const double min_area = 1e-12 * scale * scale;
  EXPECT_NEAR(our_area, their_area, 1e-9 * their_area + min_area)
      << "subject " << wkt(subject) << "\nwindow " << wkt(window) << "\nours " << wkt(*ours);
  int our_pieces = 0;
  for (const Polygon& p : *ours)
    our_pieces += area(p) > min_area;
  EXPECT_EQ(our_pieces, g.count_polygons(theirs, min_area))
      << "subject " << wkt(subject) << "\nwindow " << wkt(window) << "\nours " << wkt(*ours);
  if (!ours->empty()) {
    GEOSGeometry* mine = g.multi(*ours);
    EXPECT_EQ(g.invalid_reason(mine), "")
        << "ours " << wkt(*ours) << "\nsubject " << wkt(subject) << "\nwindow " << wkt(window);
    g.destroy(mine);
  }
  check_structure(subject, window, *ours, origins, scale);
  g.destroy(theirs);
  g.destroy(gs);
  g.destroy(gw);
  if (counts) {
    ++counts->cases;
    counts->nonempty += !ours->empty();
  }
}

// ---------------------------------------------------------------------------------------
// Generators.

double quantise(double v, double step) {
  return std::round(v / step) * step;
}

// Star-shaped about (cx, cy): sorted random angles, random radii in [r0, r1]. Angles are
// drawn again until no gap reaches pi, which makes the ring simple.
Ring star(Rng& rng, double cx, double cy, int n, double r0, double r1, double step = 1e-5) {
  std::vector<double> angles(n), radii(n);
  for (bool simple = false; !simple;) {
    for (double& a : angles)
      a = rng.uni(0, 2 * kPi);
    std::sort(angles.begin(), angles.end());
    simple = angles.front() + 2 * kPi - angles.back() < kPi;
    for (int k = 1; k < n; ++k)
      simple &= angles[k] - angles[k - 1] < kPi;
  }
  for (double& r : radii)
    r = rng.uni(r0, r1);
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const Point2d p{quantise(cx + radii[k] * std::cos(angles[k]), step),
                    quantise(cy + radii[k] * std::sin(angles[k]), step)};
    if (ring.empty() || ring.back() != p) ring.push_back(p);
  }
  return ring;
}

Ring reversed(Ring r) {
  std::reverse(r.begin(), r.end());
  return r;
}

Ring rotated(Ring r, std::size_t by) {
  std::rotate(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(by % r.size()), r.end());
  return r;
}

// A skyline over the integer grid: columns x0 .. x0 + width, heights in [1, max_height],
// standing on y = y0 (or hanging from it when `down`).
Ring skyline(Rng& rng, int x0, int y0, int width, int max_height, bool down) {
  Ring r;
  r.push_back({double(x0), double(y0)});
  r.push_back({double(x0 + width), double(y0)});
  std::vector<int> h(width);
  for (int& v : h)
    v = 1 + rng.below(max_height);
  for (int c = width - 1; c >= 0; --c) {
    const double y = down ? y0 - h[c] : y0 + h[c];
    r.push_back({double(x0 + c + 1), y});
    r.push_back({double(x0 + c), y});
  }
  if (down) std::reverse(r.begin(), r.end());
  return r;
}

Ring transpose(const Ring& r) {
  Ring t;
  for (Point2d p : r)
    t.push_back({p.y, p.x});
  return t;
}

// A single-ring polygon that both GEOS and rastrum accept, built from a tiny coordinate
// set, so that vertices land on each other's edges and edges overlap.
Ring tiny_grid_ring(Rng& rng, int size) {
  for (;;) {
    const int n = 3 + rng.below(5);
    Ring r;
    for (int k = 0; k < n; ++k)
      r.push_back({double(rng.below(size)), double(rng.below(size))});
    const Geos& g = geos();
    GEOSGeometry* p = g.polygon({r, {}});
    const bool valid = g.invalid_reason(p).empty() && g.area(p) > 0;
    g.destroy(p);
    if (valid) return r;
  }
}

// Exact area of a polygon made of unit cells: the cells whose centre is inside.
double cell_area(const MultiPolygon& m, int lo, int hi) {
  const Geos& g = geos();
  GEOSGeometry* gm = g.multi(m);
  double cells = 0;
  for (int x = lo; x < hi; ++x) {
    for (int y = lo; y < hi; ++y) {
      GEOSGeometry* pt = GEOSGeom_createPointFromXY_r(g.handle(), x + 0.5, y + 0.5);
      cells += GEOSContains_r(g.handle(), gm, pt) == 1;
      g.destroy(pt);
    }
  }
  g.destroy(gm);
  return cells;
}

// ---------------------------------------------------------------------------------------
// Random families against GEOS.

TEST(WeilerAtherton, StarPairsLikeW8) {
  Rng rng(8);
  Counts counts;
  for (int t = 0; t < 1200 / kScale; ++t) {
    const int n = t % 3 == 0 ? 100 : 3 + rng.below(30);
    const double cx = rng.uni(200, 800), cy = rng.uni(200, 800);
    const double dx = rng.uni(-50, 50), dy = rng.uni(-50, 50);
    const MultiPolygon a{{star(rng, cx, cy, n, 20, 100), {}}};
    const MultiPolygon b{{star(rng, cx + dx, cy + dy, n, 20, 100), {}}};
    check_pair(a, b, &counts);
    if (HasFailure()) return;
  }
  EXPECT_GT(counts.nonempty, counts.cases / 2);
}

TEST(WeilerAtherton, ConcavePolygonsWithHoles) {
  Rng rng(17);
  Counts counts;
  for (int t = 0; t < 1000 / kScale; ++t) {
    MultiPolygon a, b;
    for (MultiPolygon* m : {&a, &b}) {
      const double cx = rng.uni(-10, 10), cy = rng.uni(-10, 10);
      const int n = 3 + rng.below(25);
      Polygon p{star(rng, cx, cy, n, 6, 12), {}};
      // A hole about the same centre, drawn again until GEOS finds it inside the shell.
      for (bool valid = rng.below(3) == 0; !valid;) {
        p.holes = {reversed(star(rng, cx, cy, 3 + rng.below(12), 1, 5))};
        GEOSGeometry* gp = geos().polygon(p);
        valid = geos().invalid_reason(gp).empty();
        geos().destroy(gp);
      }
      // Sometimes a second polygon in the first one's hole-free far corner.
      m->push_back(std::move(p));
      if (rng.below(4) == 0) m->push_back({star(rng, cx + 30, cy, 3 + rng.below(8), 2, 6), {}});
    }
    check_pair(a, b, &counts);
    if (HasFailure()) return;
  }
  EXPECT_GT(counts.nonempty, counts.cases / 2);
}

TEST(WeilerAtherton, SkylinesShareEdgesAndVertices) {
  Rng rng(3);
  Counts counts;
  for (int t = 0; t < 1500 / kScale; ++t) {
    const int w1 = 1 + rng.below(8), w2 = 1 + rng.below(8);
    Ring a = skyline(rng, rng.below(3), 0, w1, 5, false);
    Ring b;
    switch (t % 4) {
      case 0:
        b = skyline(rng, rng.below(3), 0, w2, 5, false);
        break;  // same base
      case 1:
        b = skyline(rng, rng.below(3), 5, w2, 5, true);
        break;  // hanging down
      case 2:
        b = transpose(skyline(rng, 0, rng.below(3), w2, 8, false));
        break;
      default:
        b = skyline(rng, rng.below(3), rng.below(3), w2, 4, false);
        break;
    }
    if (rng.below(2)) a = reversed(a);
    const MultiPolygon sa{{rotated(a, rng.below(static_cast<int>(a.size()))), {}}};
    const MultiPolygon sb{{rotated(b, rng.below(static_cast<int>(b.size()))), {}}};
    check_pair(sa, sb, &counts);
    if (HasFailure()) return;
    // Exact oracle on the grid: the result is made of whole unit cells.
    if (t % 10 == 0) {
      auto ours = clip_weiler_atherton(sa, sb);
      ASSERT_TRUE(ours.ok());
      EXPECT_EQ(area(*ours), cell_area(*ours, -1, 12));
      // And those cells are the ones inside both inputs.
      double both = 0;
      for (int x = -1; x < 12; ++x) {
        for (int y = -1; y < 12; ++y) {
          const MultiPolygon cell{{{{double(x), double(y)},
                                    {x + 1.0, double(y)},
                                    {x + 1.0, y + 1.0},
                                    {double(x), y + 1.0}},
                                   {}}};
          auto in_a = clip_weiler_atherton(cell, sa);
          auto in_b = clip_weiler_atherton(cell, sb);
          ASSERT_TRUE(in_a.ok() && in_b.ok());
          both += area(*in_a) == 1 && area(*in_b) == 1;
        }
      }
      EXPECT_EQ(area(*ours), both);
    }
  }
  EXPECT_GT(counts.nonempty, counts.cases / 3);
}

TEST(WeilerAtherton, TinyCoordinateSets) {
  Rng rng(4);
  Counts counts;
  for (int t = 0; t < 2500 / kScale; ++t) {
    const int size = t % 2 ? 4 : 6;
    const MultiPolygon a{{tiny_grid_ring(rng, size), {}}};
    const MultiPolygon b{{tiny_grid_ring(rng, size), {}}};
    check_pair(a, b, &counts);
    if (HasFailure()) return;
  }
  EXPECT_GT(counts.nonempty, counts.cases / 4);
}

// Our validation agrees with GEOS on single rings from a tiny coordinate set (where
// self-touching, folded and collinear rings are common).
TEST(WeilerAtherton, ValidationAgreesWithGeos) {
  Rng rng(5);
  const MultiPolygon square{{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}}};
  int valid = 0, invalid = 0;
  for (int t = 0; t < 3000 / kScale; ++t) {
    const int n = 3 + rng.below(6);
    Ring r;
    for (int k = 0; k < n; ++k)
      r.push_back({double(rng.below(4)), double(rng.below(4))});
    const Geos& g = geos();
    GEOSGeometry* p = g.polygon({r, {}});
    const std::string reason = g.invalid_reason(p);
    g.destroy(p);
    // GEOS treats a ring with repeated points but fewer than 3 distinct ones as invalid
    // too; either way both must agree.
    auto ours = clip_weiler_atherton({{r, {}}}, square);
    EXPECT_EQ(ours.ok(), reason.empty()) << wkt({{r, {}}}) << " GEOS: " << reason
                                         << (ours.ok() ? "" : " ours: " + ours.error().message);
    (reason.empty() ? valid : invalid)++;
    if (HasFailure()) return;
  }
  EXPECT_GT(valid, 100);
  EXPECT_GT(invalid, 100);
}

// ---------------------------------------------------------------------------------------
// Degenerate configurations, each checked against GEOS and by its known answer.

const Ring kSquare{{0, 0}, {4, 0}, {4, 4}, {0, 4}};

MultiPolygon one(Ring r) {
  return {{std::move(r), {}}};
}

double clipped_area(const MultiPolygon& a, const MultiPolygon& b) {
  auto r = clip_weiler_atherton(a, b);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? area(*r) : -1;
}

TEST(WeilerAtherton, IdenticalPolygons) {
  Rng rng(11);
  for (int t = 0; t < 200; ++t) {
    const Ring r = star(rng, 0, 0, 3 + rng.below(40), 1, 3);
    const MultiPolygon a = one(r);
    check_pair(a, a);
    check_pair(a, one(rotated(reversed(r), rng.below(static_cast<int>(r.size())))));
    EXPECT_NEAR(clipped_area(a, a), area(a), 1e-12 * area(a));
    auto same = clip_weiler_atherton(a, a);
    ASSERT_TRUE(same.ok());
    EXPECT_EQ(same->size(), 1u);
  }
}

TEST(WeilerAtherton, OneInsideTheOther) {
  const MultiPolygon big = one(kSquare);
  const MultiPolygon small = one({{1, 1}, {2, 1}, {2, 3}});
  check_pair(big, small);
  check_pair(small, big);
  EXPECT_EQ(clipped_area(big, small), 1);
  EXPECT_EQ(clipped_area(small, big), 1);
  // Inside touching the boundary: a vertex on an edge, an edge along an edge.
  check_pair(big, one({{0, 1}, {2, 1}, {2, 3}}));
  check_pair(big, one({{0, 1}, {2, 2}, {0, 3}}));
  check_pair(one({{0, 1}, {2, 2}, {0, 3}}), big);
  EXPECT_EQ(clipped_area(big, one({{0, 1}, {2, 2}, {0, 3}})), 2);
  // The window inside the subject's hole: nothing; around the hole: a polygon with a hole.
  const MultiPolygon holed{{kSquare, {{{1, 1}, {1, 3}, {3, 3}, {3, 1}}}}};
  check_pair(holed, one({{1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}}));
  EXPECT_EQ(clipped_area(holed, one({{1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}})), 0);
  const MultiPolygon around = one({{-1, -1}, {5, -1}, {5, 5}, {-1, 5}});
  auto r = clip_weiler_atherton(holed, around);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ((*r)[0].holes.size(), 1u);
  EXPECT_EQ(area(*r), 12);
  // The window exactly the hole: they touch along every edge, from outside.
  check_pair(holed, one({{1, 1}, {3, 1}, {3, 3}, {1, 3}}));
  EXPECT_EQ(clipped_area(holed, one({{1, 1}, {3, 1}, {3, 3}, {1, 3}})), 0);
}

TEST(WeilerAtherton, TouchingAndDisjoint) {
  const MultiPolygon a = one(kSquare);
  // Touching at a corner, at a vertex on an edge, along a whole edge, along part of one.
  for (const Ring& b : std::vector<Ring>{{{4, 4}, {6, 4}, {6, 6}, {4, 6}},
                                         {{4, 2}, {6, 0}, {6, 4}},
                                         {{4, 0}, {8, 0}, {8, 4}, {4, 4}},
                                         {{4, 1}, {6, 1}, {6, 3}, {4, 3}},
                                         {{4, -1}, {6, -1}, {6, 6}, {4, 6}},
                                         {{10, 10}, {11, 10}, {11, 11}}}) {
    check_pair(a, one(b));
    EXPECT_EQ(clipped_area(a, one(b)), 0);
    auto r = clip_weiler_atherton(a, one(b));
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->empty());
  }
}

TEST(WeilerAtherton, SharedAndCollinearEdges) {
  const MultiPolygon a = one(kSquare);
  // Overlapping half the square, sharing parts of three edges.
  check_pair(a, one({{0, 0}, {2, 0}, {2, 4}, {0, 4}}));
  EXPECT_EQ(clipped_area(a, one({{0, 0}, {2, 0}, {2, 4}, {0, 4}})), 8);
  // A vertex of each on the other's edge.
  check_pair(a, one({{2, 0}, {6, 2}, {2, 4}, {-2, 2}}));
  // Collinear edges that overlap partly, running the same way.
  check_pair(a, one({{-1, 0}, {2, 0}, {2, 2}, {-1, 2}}));
  EXPECT_EQ(clipped_area(a, one({{-1, 0}, {2, 0}, {2, 2}, {-1, 2}})), 4);
}

// Results that pinch at a vertex: they must come out as separate simple rings, or as a
// hole that touches its shell at one point (both valid).
TEST(WeilerAtherton, PiecesTouchingAtAVertex) {
  // Two L shapes whose intersection is two squares meeting at (2, 2).
  const MultiPolygon l1 = one({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}});
  const MultiPolygon l2 = one({{2, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 2}, {2, 2}});
  check_pair(l1, l2);
  auto r = clip_weiler_atherton(l1, l2);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->size(), 2u);
  EXPECT_EQ(area(*r), 8);
  // A hole whose lowest vertex lands on the window's bottom edge.
  const MultiPolygon holed{{kSquare, {{{2, 1}, {1, 2}, {2, 3}, {3, 2}}}}};
  check_pair(holed, one({{-1, 1}, {5, 1}, {5, 5}, {-1, 5}}));
  // Two holes whose corners meet the window's edge from both sides.
  const MultiPolygon two_holes{
      {{{0, 0}, {8, 0}, {8, 4}, {0, 4}},
       {{{1, 1}, {1, 3}, {3, 3}, {3, 1}}, {{5, 1}, {5, 3}, {7, 3}, {7, 1}}}}};
  check_pair(two_holes, one({{3, -1}, {5, 3}, {9, -1}, {9, 5}, {-1, 5}, {-1, -1}}));
}

// ---------------------------------------------------------------------------------------
// Invariants.

TEST(WeilerAtherton, IndependentOfStartVertexAndDirectionAndSymmetric) {
  Rng rng(21);
  for (int t = 0; t < 400 / kScale; ++t) {
    const Ring ra = star(rng, 0, 0, 3 + rng.below(30), 2, 6, 1e-3);
    const Ring rb = star(rng, rng.uni(-3, 3), rng.uni(-3, 3), 3 + rng.below(30), 2, 6, 1e-3);
    auto base = clip_weiler_atherton(one(ra), one(rb));
    ASSERT_TRUE(base.ok());
    const double a0 = area(*base);
    const Ring ra2 = rotated(reversed(ra), rng.below(static_cast<int>(ra.size())));
    const Ring rb2 = rotated(rb, rng.below(static_cast<int>(rb.size())));
    auto moved = clip_weiler_atherton(one(ra2), one(rb2));
    auto swapped = clip_weiler_atherton(one(rb), one(ra));
    ASSERT_TRUE(moved.ok() && swapped.ok());
    EXPECT_NEAR(area(*moved), a0, 1e-9 * std::max(1.0, a0));
    EXPECT_NEAR(area(*swapped), a0, 1e-9 * std::max(1.0, a0));
    EXPECT_EQ(moved->size(), base->size());
    EXPECT_EQ(swapped->size(), base->size());
  }
}

TEST(WeilerAtherton, ReusableClipperGivesTheSameResult) {
  Rng rng(31);
  WeilerAthertonClipper clipper;
  for (int t = 0; t < 200; ++t) {
    const MultiPolygon a = one(star(rng, 0, 0, 3 + rng.below(50), 2, 6));
    const MultiPolygon b = one(star(rng, 1, 0, 3 + rng.below(50), 2, 6));
    ClipOrigins o1, o2;
    auto r1 = clipper.intersect(a, b, &o1);
    auto r2 = clip_weiler_atherton(a, b, &o2);
    ASSERT_TRUE(r1.ok() && r2.ok());
    EXPECT_EQ(*r1, *r2);
    EXPECT_EQ(o1, o2);
  }
}

TEST(WeilerAtherton, EmptyInputsGiveEmptyResults) {
  auto r = clip_weiler_atherton({}, one(kSquare));
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->empty());
  r = clip_weiler_atherton(one(kSquare), {});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->empty());
}

TEST(WeilerAtherton, RepeatedVerticesAreIgnored) {
  const MultiPolygon a = one({{0, 0}, {0, 0}, {4, 0}, {4, 4}, {4, 4}, {0, 4}, {0, 0}});
  ClipOrigins origins;
  auto r = clip_weiler_atherton(a, one({{2, -1}, {6, -1}, {6, 6}, {2, 6}}), &origins);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(area(*r), 8);
  check_structure(a, one({{2, -1}, {6, -1}, {6, 6}, {2, 6}}), *r, origins, 6);
}

// ---------------------------------------------------------------------------------------
// Invalid inputs: clear errors that name the input.

std::string error_of(const MultiPolygon& subject, const MultiPolygon& window) {
  auto r = clip_weiler_atherton(subject, window);
  return r.ok() ? std::string("(accepted)") : r.error().message;
}

TEST(WeilerAtherton, InvalidInputsAreRejected) {
  const MultiPolygon ok = one(kSquare);
  EXPECT_NE(
      error_of(one({{0, 0}, {4, 4}, {4, 0}, {0, 4}}), ok).find("subject ring 0 is not simple"),
      std::string::npos)
      << error_of(one({{0, 0}, {4, 4}, {4, 0}, {0, 4}}), ok);
  EXPECT_NE(error_of(ok, one({{0, 0}, {4, 4}, {4, 0}, {0, 4}})).find("window"), std::string::npos);
  EXPECT_NE(error_of(one({{0, 0}, {NAN, 0}, {0, 1}}), ok).find("not finite"), std::string::npos);
  EXPECT_NE(error_of(one({{0, 0}, {INFINITY, 0}, {0, 1}}), ok).find("vertex 1"), std::string::npos);
  EXPECT_NE(error_of(one({{0, 0}, {1, 0}}), ok).find("fewer than 3"), std::string::npos);
  EXPECT_NE(error_of(one({{0, 0}, {1, 0}, {1, 0}, {0, 0}}), ok).find("fewer than 3"),
            std::string::npos);
  EXPECT_NE(error_of(one({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), ok).find("folds back"),
            std::string::npos);
  const MultiPolygon hole_outside{{kSquare, {{{5, 5}, {5, 6}, {6, 6}}}}};
  EXPECT_NE(error_of(hole_outside, ok).find("outside its shell"), std::string::npos);
  const MultiPolygon hole_crossing{{kSquare, {{{3, 3}, {3, 5}, {5, 5}}}}};
  EXPECT_NE(error_of(hole_crossing, ok).find("rings 0 and 1 meet"), std::string::npos);
  const MultiPolygon nested_holes{
      {kSquare, {{{0.5, 0.5}, {0.5, 3.5}, {3.5, 3.5}, {3.5, 0.5}}, {{1, 1}, {1, 2}, {2, 2}}}}};
  EXPECT_NE(error_of(nested_holes, ok).find("inside another hole"), std::string::npos);
  const MultiPolygon overlapping{{kSquare, {}}, {{{1, 1}, {2, 1}, {2, 2}}, {}}};
  EXPECT_NE(error_of(ok, overlapping).find("overlap"), std::string::npos);
  // A polygon inside another's hole is fine.
  const MultiPolygon island{{kSquare, {{{1, 1}, {1, 3}, {3, 3}, {3, 1}}}},
                            {{{1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}}, {}}};
  check_pair(island, one({{-1, -1}, {5, -1}, {5, 5}, {-1, 5}}));
  EXPECT_EQ(clipped_area(island, ok), 12.5);
}

}  // namespace
}  // namespace rastrum::geometry

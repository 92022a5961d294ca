// Sutherland-Hodgman: the window checks, the four cases as they stream, closed forms, the
// zero-width edges, the bounds on the vertex count, edge origins, and GEOS's intersection
// area as the oracle over thousands of seeded random subjects and windows.
#define GEOS_USE_ONLY_R_API
#include "rastrum/geometry/sutherland_hodgman.hpp"

#include <geos_c.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "rastrum/core/predicates.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/wkt.hpp"

#include "support/splitmix.hpp"

namespace rastrum::geometry {
namespace {

using test_support::Rng;

// Andrew's monotone chain with the exact orientation test: counter-clockwise, no
// collinear vertices.
Ring convex_hull(std::vector<Point2d> points) {
  std::sort(points.begin(), points.end(),
            [](Point2d a, Point2d b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return {};
  Ring hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && orient2d(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && orient2d(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

Ring reversed(Ring ring) {
  std::reverse(ring.begin(), ring.end());
  return ring;
}

// Star-shaped about `centre` (angles increasing, so simple), concave when radii vary.
Ring star(Rng& rng, Point2d centre, std::size_t n, double r_min, double r_max) {
  Ring ring;
  const double step = 2 * std::numbers::pi / double(n);
  const double phase = rng.uniform(0, step);
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = phase + step * (double(k) + rng.uniform(-0.4, 0.4));
    const double r = rng.uniform(r_min, r_max);
    ring.push_back({centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)});
  }
  return ring;
}

Ring random_window(Rng& rng) {
  switch (rng.below(4)) {
    case 0: {
      const double x0 = rng.uniform(0, 80), y0 = rng.uniform(0, 80);
      const double x1 = x0 + rng.uniform(1, 60), y1 = y0 + rng.uniform(1, 60);
      return Ring{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    }
    case 1:
      for (;;) {
        Ring t;
        for (int k = 0; k < 3; ++k)
          t.push_back({rng.uniform(0, 100), rng.uniform(0, 100)});
        if (orient2d(t[0], t[1], t[2]) != 0) return t;
      }
    case 2: {
      const double a = rng.uniform(0, std::numbers::pi), c = std::cos(a), s = std::sin(a);
      const double w = rng.uniform(5, 40), h = rng.uniform(5, 40);
      const Point2d o{rng.uniform(20, 80), rng.uniform(20, 80)};
      return Ring{{o.x - w * c + h * s, o.y - w * s - h * c},
                  {o.x + w * c + h * s, o.y + w * s - h * c},
                  {o.x + w * c - h * s, o.y + w * s + h * c},
                  {o.x - w * c - h * s, o.y - w * s + h * c}};
    }
    default:
      for (;;) {
        std::vector<Point2d> points(3 + rng.below(15));
        for (Point2d& p : points)
          p = {rng.uniform(0, 100), rng.uniform(0, 100)};
        Ring hull = convex_hull(points);
        if (hull.size() >= 3) return hull;
      }
  }
}

// Convex, concave, or concave with holes; either orientation.
Polygon random_subject(Rng& rng, int kind) {
  const Point2d centre{rng.uniform(10, 90), rng.uniform(10, 90)};
  Polygon polygon;
  if (kind == 0) {
    std::vector<Point2d> points(3 + rng.below(20));
    for (Point2d& p : points)
      p = {centre.x + rng.uniform(-50, 50), centre.y + rng.uniform(-50, 50)};
    polygon.shell = convex_hull(points);
  } else {
    const double r_min = rng.uniform(5, 30);
    polygon.shell = star(rng, centre, 5 + rng.below(40), r_min, r_min + rng.uniform(1, 40));
    if (kind == 2) {
      // Radii below 0.4 r_min stay clear of every shell edge (angular gaps < 0.72 turn).
      polygon.holes.push_back(star(rng, centre, 6 + rng.below(10), 0.15 * r_min, 0.38 * r_min));
    }
  }
  if (rng.below(2) == 0) polygon.shell = reversed(polygon.shell);
  for (Ring& hole : polygon.holes)
    if (rng.below(2) == 0) hole = reversed(hole);
  return polygon;
}

class Geos {
 public:
  Geos() : context_(GEOS_init_r()), reader_(GEOSWKTReader_create_r(context_)) {}
  ~Geos() {
    GEOSWKTReader_destroy_r(context_, reader_);
    GEOS_finish_r(context_);
  }
  Geos(const Geos&) = delete;
  Geos& operator=(const Geos&) = delete;

  GEOSGeometry* read(const MultiPolygon& polygons) {
    return GEOSWKTReader_read_r(context_, reader_, to_wkt(polygons).c_str());
  }
  bool valid(const MultiPolygon& polygons) {
    GEOSGeometry* g = read(polygons);
    const bool ok = g != nullptr && GEOSisValid_r(context_, g) == 1;
    if (g) GEOSGeom_destroy_r(context_, g);
    return ok;
  }
  // Area of subject intersected with the window, -1 on failure.
  double intersection_area(const MultiPolygon& subject, const Ring& window) {
    GEOSGeometry* a = read(subject);
    GEOSGeometry* b = read({Polygon{window, {}}});
    double result = -1;
    if (a && b) {
      GEOSGeometry* c = GEOSIntersection_r(context_, a, b);
      if (c && GEOSArea_r(context_, c, &result) != 1) result = -1;
      if (c) GEOSGeom_destroy_r(context_, c);
    }
    if (a) GEOSGeom_destroy_r(context_, a);
    if (b) GEOSGeom_destroy_r(context_, b);
    return result;
  }

 private:
  GEOSContextHandle_t context_;
  GEOSWKTReader* reader_;
};

bool is_rotation_of(const Ring& a, const Ring& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t shift = 0; shift < a.size(); ++shift) {
    bool same = true;
    for (std::size_t k = 0; k < a.size() && same; ++k)
      same = a[(k + shift) % a.size()] == b[k];
    if (same) return true;
  }
  return a.empty();
}

// Every output edge lies on the input edge its origin names: exactly (orient2d) for end
// points that are input vertices, within `tolerance` for computed crossings.
void expect_origins_right(const MultiPolygon& subject, const Ring& window,
                          const MultiPolygon& result, const ClipOrigins& origins,
                          double tolerance) {
  std::vector<const Ring*> rings;
  std::set<std::pair<double, double>> input_vertices;
  for (const Polygon& polygon : subject) {
    rings.push_back(&polygon.shell);
    for (const Ring& hole : polygon.holes)
      rings.push_back(&hole);
  }
  for (const Ring* ring : rings)
    for (Point2d p : *ring)
      input_vertices.insert({p.x, p.y});
  for (Point2d p : window)
    input_vertices.insert({p.x, p.y});
  ASSERT_EQ(origins.size(), result.size());
  for (std::size_t p = 0; p < result.size(); ++p) {
    ASSERT_EQ(origins[p].size(), 1 + result[p].holes.size());
    for (std::size_t r = 0; r < origins[p].size(); ++r) {
      const Ring& ring = r == 0 ? result[p].shell : result[p].holes[r - 1];
      ASSERT_EQ(origins[p][r].size(), ring.size());
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const EdgeOrigin o = origins[p][r][k];
        const Ring& source = o.on_window ? window : *rings.at(o.ring);
        if (o.on_window) {
          ASSERT_EQ(o.ring, 0u);
        }
        ASSERT_LT(o.edge, source.size());
        const Point2d a = source[o.edge], b = source[(o.edge + 1) % source.size()];
        for (Point2d q : {ring[k], ring[(k + 1) % ring.size()]}) {
          if (input_vertices.count({q.x, q.y})) {
            EXPECT_EQ(orient2d(a, b, q), 0) << "output edge " << k << " of ring " << r;
            continue;
          }
          const Vec2d u = b - a;
          const double length = std::hypot(u.x, u.y);
          const double off_line = std::abs(cross(u, q - a)) / length;
          const double along = dot(u, q - a) / length;
          EXPECT_LE(off_line, tolerance) << "output edge " << k << " of ring " << r;
          EXPECT_GE(along, -tolerance);
          EXPECT_LE(along, length + tolerance);
        }
      }
    }
  }
}

TEST(ConvexWindow, EitherOrientationComesOutCounterClockwise) {
  const Ring square{{0, 0}, {0, 4}, {4, 4}, {4, 0}};  // clockwise
  auto window = ConvexWindow::create(square);
  ASSERT_TRUE(window.ok()) << window.error().message;
  ASSERT_EQ(window->size(), 4u);
  EXPECT_GT(signed_area(Ring(window->vertices().begin(), window->vertices().end())), 0);
  // Each edge names the input edge it runs along (the other way).
  for (std::size_t k = 0; k < 4; ++k) {
    const Point2d a = window->vertices()[k], b = window->vertices()[(k + 1) % 4];
    const std::uint32_t e = window->edge_origin(k);
    EXPECT_EQ(a, square[(e + 1) % 4]);
    EXPECT_EQ(b, square[e]);
  }
}

TEST(ConvexWindow, RepeatedAndCollinearVerticesAreDropped) {
  const Ring ring{{0, 0}, {0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}, {4, 4}, {0, 4}, {0, 2}, {0, 0}};
  auto window = ConvexWindow::create(ring);
  ASSERT_TRUE(window.ok()) << window.error().message;
  ASSERT_EQ(window->size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const std::uint32_t e = window->edge_origin(k);
    const Point2d a = ring[e], b = ring[(e + 1) % ring.size()];
    EXPECT_NE(a, b) << "origin " << e << " is a repeated point";
    EXPECT_EQ(orient2d(a, b, window->vertices()[k]), 0);
    EXPECT_EQ(orient2d(a, b, window->vertices()[(k + 1) % 4]), 0);
  }
}

TEST(ConvexWindow, RefusesWhatIsNotAConvexRegion) {
  auto message = [](const Ring& ring) {
    auto window = ConvexWindow::create(ring);
    EXPECT_FALSE(window.ok());
    return window ? std::string() : window.error().message;
  };
  EXPECT_EQ(message({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}),
            "window: not convex (it turns the other way at its vertex 3)");
  // A pentagram turns left everywhere but winds round twice.
  Ring pentagram;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * std::numbers::pi * 2 * k / 5;
    pentagram.push_back({std::cos(a), std::sin(a)});
  }
  EXPECT_EQ(message(pentagram), "window: not convex (it winds round more than once)");
  EXPECT_EQ(message({{0, 0}, {4, 0}, {2, 0}, {2, 2}}),
            "window: not convex (it doubles back along a line)");
  EXPECT_EQ(message({{0, 0}, {1, 1}, {2, 2}}),
            "window: has no area (fewer than 3 vertices off one line)");
  EXPECT_EQ(message({{1, 1}, {1, 1}, {1, 1}}),
            "window: has no area (fewer than 3 vertices off one line)");
  EXPECT_EQ(message({}), "window: has no area (fewer than 3 vertices off one line)");
  EXPECT_EQ(message({{0, 0}, {1, 0}, {NAN, 1}}),
            "window: vertex 2 has a coordinate that is not finite");
  EXPECT_EQ(message({{0, 0}, {INFINITY, 0}, {0, 1}}),
            "window: vertex 1 has a coordinate that is not finite");
}

TEST(SutherlandHodgman, RefusesNonFiniteSubjects) {
  const MultiPolygon subject{{{{0, 0}, {1, 0}, {1, 1}}, {{{0.1, 0.1}, {0.2, NAN}, {0.3, 0.1}}}}};
  auto result = clip_sutherland_hodgman(subject, Ring{{0, 0}, {1, 0}, {0, 1}});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().message,
            "subject: polygon 0 ring 1 vertex 1 has a coordinate that is not finite");
  auto concave = clip_sutherland_hodgman({}, Ring{{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}});
  ASSERT_FALSE(concave.ok());
  EXPECT_EQ(concave.error().message.rfind("window: not convex", 0), 0u);
}

// The notes' four cases, one stage at a time: only the first stage (y >= 0) cuts.
TEST(SutherlandHodgman, FourCasesStreamThroughTheStages) {
  auto window = ConvexWindow::create(Ring{{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  ASSERT_TRUE(window.ok());
  SutherlandHodgmanPipeline pipeline(*window, true);
  const Ring subject{{1, 1}, {3, -1}, {3, 2}, {1, 3}};
  for (std::size_t k = 0; k < subject.size(); ++k)
    pipeline.push(subject[k], {false, 0, std::uint32_t((k + 3) % 4)});
  std::vector<StreamVertex> out = pipeline.finish();
  const std::vector<Point2d> expected{{2, 0}, {3, 0}, {3, 2}, {1, 3}, {1, 1}};
  ASSERT_EQ(pipeline.stage_outputs().size(), 4u);
  EXPECT_EQ(pipeline.stage_outputs()[0], expected);  // in->out, out->in (2), in->in, in->in
  // Later stages pass it on unchanged, each starting one vertex later: a stage holds its
  // first vertex back until the closing edge.
  for (std::size_t k = 1; k < 4; ++k) {
    std::vector<Point2d> turned = expected;
    std::rotate(turned.begin(), turned.begin() + std::ptrdiff_t(k), turned.end());
    EXPECT_EQ(pipeline.stage_outputs()[k], turned) << k;
  }
  const auto start = std::find_if(out.begin(), out.end(), [](const StreamVertex& v) {
    return v.point == Point2d{2, 0};
  });
  std::rotate(out.begin(), start, out.end());
  const std::vector<StreamVertex> with_origins{{{2, 0}, {false, 0, 0}},
                                               {{3, 0}, {true, 0, 0}},
                                               {{3, 2}, {false, 0, 1}},
                                               {{1, 3}, {false, 0, 2}},
                                               {{1, 1}, {false, 0, 3}}};
  EXPECT_EQ(out, with_origins);
  // The pipeline is ready for the next ring.
  pipeline.push({10, 10});
  pipeline.push({11, 10});
  pipeline.push({11, 11});
  EXPECT_TRUE(pipeline.finish().empty());
}

TEST(SutherlandHodgman, InsideOutsideAndAroundTheWindow) {
  const Ring window{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Ring inside{{2, 2}, {5, 3}, {3, 6}};
  ClipOrigins origins;
  auto kept = clip_sutherland_hodgman({{inside, {}}}, window, &origins);
  ASSERT_TRUE(kept.ok());
  ASSERT_EQ(kept->size(), 1u);
  EXPECT_TRUE(is_rotation_of((*kept)[0].shell, inside));
  for (const EdgeOrigin& o : origins[0][0])
    EXPECT_FALSE(o.on_window);

  auto gone = clip_sutherland_hodgman({{{{20, 2}, {25, 3}, {23, 6}}, {}}}, window);
  ASSERT_TRUE(gone.ok());
  EXPECT_TRUE(gone->empty());

  // A subject around the window gives the window, every edge on it.
  auto around =
      clip_sutherland_hodgman({{{{-5, -5}, {15, -5}, {15, 15}, {-5, 15}}, {}}}, window, &origins);
  ASSERT_TRUE(around.ok());
  ASSERT_EQ(around->size(), 1u);
  EXPECT_TRUE(is_rotation_of((*around)[0].shell, window));
  for (const EdgeOrigin& o : origins[0][0])
    EXPECT_TRUE(o.on_window);
  expect_origins_right({{{{-5, -5}, {15, -5}, {15, 15}, {-5, 15}}, {}}}, window, *around, origins,
                       0);
}

TEST(SutherlandHodgman, ShellsComeOutCounterClockwiseAndHolesClockwise) {
  const Ring window{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Polygon subject{{{-1, -1}, {-1, 5}, {5, 5}, {5, -1}},  // clockwise shell
                        {{{1, 1}, {2, 1}, {2, 2}, {1, 2}}}};   // counter-clockwise hole
  auto result = clip_sutherland_hodgman({subject}, window);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->size(), 1u);
  EXPECT_EQ(signed_area((*result)[0].shell), 25);
  ASSERT_EQ((*result)[0].holes.size(), 1u);
  EXPECT_EQ(signed_area((*result)[0].holes[0]), -1);
  EXPECT_EQ(area(*result), 24);
}

// The notes' example: a triangle clipped by a rectangle becomes a heptagon (n + m sides).
TEST(SutherlandHodgman, TriangleByRectangleIsAHeptagon) {
  const Ring window{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  // The edges lie on 2x + y = 4, 3x - 2y = 24 and x + 2y = 26: each cuts off one corner.
  const Ring triangle{{-6, 16}, {32.0 / 7, -36.0 / 7}, {12.5, 6.75}};
  auto result = clip_sutherland_hodgman({{triangle, {}}}, window);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->size(), 1u);
  const Ring& heptagon = (*result)[0].shell;
  ASSERT_EQ(heptagon.size(), 7u);
  EXPECT_NEAR(area(*result), 100 - 4 - 3 - 4, 1e-12);
  const Ring expected{{0, 4}, {2, 0}, {8, 0}, {10, 3}, {10, 8}, {6, 10}, {0, 10}};
  for (Point2d e : expected) {
    double nearest = INFINITY;
    for (Point2d p : heptagon)
      nearest = std::min(nearest, std::hypot(p.x - e.x, p.y - e.y));
    EXPECT_LT(nearest, 1e-13) << e.x << " " << e.y;
  }
}

// A regular n-gon and its copy turned by half a step meet in a 2n-gon: the bound n + m is
// reached for every n.
TEST(SutherlandHodgman, RegularPolygonsReachTheConvexBound) {
  for (std::size_t n = 3; n <= 40; ++n) {
    Ring a, b;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = 2 * std::numbers::pi * double(k) / double(n);
      a.push_back({std::cos(t), std::sin(t)});
      b.push_back(
          {std::cos(t + std::numbers::pi / double(n)), std::sin(t + std::numbers::pi / double(n))});
    }
    auto result = clip_sutherland_hodgman({{a, {}}}, b);
    ASSERT_TRUE(result.ok());
    ASSERT_EQ(result->size(), 1u);
    EXPECT_EQ((*result)[0].shell.size(), 2 * n);
    Geos geos;
    EXPECT_NEAR(area(*result), geos.intersection_area({{a, {}}}, b), 1e-12);
  }
}

// The notes' caveat: a concave subject cut in two comes out as one ring whose pieces are
// joined by a zero-width edge along the window.
TEST(SutherlandHodgman, ConcaveSubjectKeepsTheZeroWidthBridge) {
  const Ring window{{0, 3}, {10, 3}, {10, 10}, {0, 10}};
  const Ring u{{2, -1}, {8, -1}, {8, 6}, {6, 6}, {6, 2}, {4, 2}, {4, 6}, {2, 6}};
  ClipOrigins origins;
  auto result = clip_sutherland_hodgman({{u, {}}}, window, &origins);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->size(), 1u);
  Ring ring = (*result)[0].shell;
  std::vector<EdgeOrigin> edges = origins[0][0];
  const auto start = std::find(ring.begin(), ring.end(), Point2d{8, 3}) - ring.begin();
  ASSERT_LT(start, std::ptrdiff_t(ring.size()));
  std::rotate(ring.begin(), ring.begin() + start, ring.end());
  std::rotate(edges.begin(), edges.begin() + start, edges.end());
  const Ring expected{{8, 3}, {8, 6}, {6, 6}, {6, 3}, {4, 3}, {4, 6}, {2, 6}, {2, 3}};
  EXPECT_EQ(ring, expected);
  EXPECT_EQ(area(*result), 12);
  // (6,3)->(4,3) and (2,3)->(8,3) run along window edge 0 in opposite directions.
  EXPECT_EQ(edges[3], (EdgeOrigin{true, 0, 0}));
  EXPECT_EQ(edges[7], (EdgeOrigin{true, 0, 0}));
  EXPECT_EQ(edges[0], (EdgeOrigin{false, 0, 1}));
  expect_origins_right({{u, {}}}, window, *result, origins, 0);
}

// Why the window must be convex: each stage keeps a half-plane, so running the stages of
// an L-shaped window keeps the intersection of its half-planes, not the L.
TEST(SutherlandHodgman, StagesOfAConcaveWindowKeepTheWrongRegion) {
  const Ring l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Ring square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_FALSE(clip_sutherland_hodgman({{square, {}}}, l_shape).ok());
  MultiPolygon current{{square, {}}};
  for (std::size_t k = 0; k < l_shape.size(); ++k) {
    // The half-plane left of edge k, as a large convex window.
    const Point2d a = l_shape[k], b = l_shape[(k + 1) % l_shape.size()];
    const Vec2d u = 100 * (b - a), n = perp(u);
    auto step = clip_sutherland_hodgman(current, Ring{a - u, b + u, b + u + n, a - u + n});
    ASSERT_TRUE(step.ok());
    current = *step;
  }
  EXPECT_EQ(area(current), 1);  // the unit square [0,1]^2
  Geos geos;
  EXPECT_DOUBLE_EQ(geos.intersection_area({{square, {}}}, l_shape), 3);  // the L itself
}

// One stage turns k vertices into at most k + (crossings / 2) <= 3k/2: a thick zig-zag
// across the line comes within two of it.
TEST(SutherlandHodgman, OneStageCanAddHalfTheVertices) {
  for (std::size_t teeth = 2; teeth <= 30; ++teeth) {
    Ring zigzag;
    for (std::size_t i = 0; i < 2 * teeth; ++i)
      zigzag.push_back({double(i), i % 2 == 0 ? -1.0 : 1.0});
    for (std::size_t i = 2 * teeth; i-- > 0;)
      zigzag.push_back({double(i), (i % 2 == 0 ? -1.0 : 1.0) + 0.5});
    const std::size_t n = zigzag.size();
    auto window = ConvexWindow::create(Ring{{-10, 0}, {100, 0}, {100, 50}, {-10, 50}});
    ASSERT_TRUE(window.ok());
    SutherlandHodgmanPipeline pipeline(*window, true);
    for (Point2d p : zigzag)
      pipeline.push(p);
    const std::size_t out = pipeline.finish().size();
    EXPECT_EQ(out, 3 * n / 2 - 2) << teeth;
    EXPECT_EQ(pipeline.stage_outputs()[0].size(), out);
  }
}

TEST(SutherlandHodgman, DegenerateContacts) {
  const Ring window{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  ClipOrigins origins;
  // Sharing an edge with the window: the subject is kept whole, on its own edges.
  const Ring sharing{{0, 0}, {5, 0}, {5, 5}, {0, 5}};
  auto shared = clip_sutherland_hodgman({{sharing, {}}}, window, &origins);
  ASSERT_TRUE(shared.ok());
  ASSERT_EQ(shared->size(), 1u);
  EXPECT_TRUE(is_rotation_of((*shared)[0].shell, sharing));
  expect_origins_right({{sharing, {}}}, window, *shared, origins, 0);
  // Touching from outside along an edge or at a vertex: nothing with area is left.
  for (const Ring& touching :
       {Ring{{10, 0}, {15, 0}, {15, 5}, {10, 5}}, Ring{{10, 10}, {15, 12}, {12, 15}},
        Ring{{-5, 5}, {0, 5}, {-3, 8}}}) {
    auto result = clip_sutherland_hodgman({{touching, {}}}, window);
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(result->empty());
  }
  // A vertex exactly on a window edge, the rest outside and inside.
  const Ring poking{{5, 0}, {12, 5}, {5, 10}, {-3, 5}};
  auto poked = clip_sutherland_hodgman({{poking, {}}}, window, &origins);
  ASSERT_TRUE(poked.ok());
  ASSERT_EQ(poked->size(), 1u);
  Geos geos;
  EXPECT_NEAR(area(*poked), geos.intersection_area({{poking, {}}}, window), 1e-12);
  expect_origins_right({{poking, {}}}, window, *poked, origins, 1e-12);
  // A subject whose vertices are all window corners and edge midpoints.
  const Ring diamond{{5, 0}, {10, 5}, {5, 10}, {0, 5}};
  auto kept = clip_sutherland_hodgman({{diamond, {}}}, window);
  ASSERT_TRUE(kept.ok());
  EXPECT_TRUE(is_rotation_of((*kept)[0].shell, diamond));
  // A hole around the window leaves a polygon of no area.
  const Polygon holed{{{-10, -10}, {20, -10}, {20, 20}, {-10, 20}},
                      {{{-5, -5}, {-5, 15}, {15, 15}, {15, -5}}}};
  auto hidden = clip_sutherland_hodgman({holed}, window);
  ASSERT_TRUE(hidden.ok());
  EXPECT_EQ(area(*hidden), 0);
  EXPECT_EQ(geos.intersection_area({holed}, window), 0);
}

// Whether every point of `from` is within `tolerance` of a point of `to`.
bool within(const Ring& from, const Ring& to, double tolerance) {
  for (Point2d p : from) {
    double nearest = INFINITY;
    for (Point2d q : to)
      nearest = std::min(nearest, std::hypot(p.x - q.x, p.y - q.y));
    if (!(nearest <= tolerance)) return false;
  }
  return true;
}

// Scaling by a power of two is exact, so huge and tiny inputs must give the scaled result
// (to rounding): no overflow or underflow in the crossings.
TEST(SutherlandHodgman, HugeAndTinyCoordinates) {
  Rng rng{99};
  for (int trial = 0; trial < 300; ++trial) {
    const Polygon subject = random_subject(rng, 1);
    const Ring window = random_window(rng);
    for (const double scale : {0x1p1000, 0x1p-1000, 0x1p-1060}) {
      Polygon scaled_subject = subject;
      for (Point2d& p : scaled_subject.shell)
        p = {p.x * scale, p.y * scale};
      Ring scaled_window = window;
      for (Point2d& p : scaled_window)
        p = {p.x * scale, p.y * scale};
      // Subnormal coordinates keep about 20 bits, so the reference clips the rounded
      // input scaled back (exactly) to normal size; crossings rounded to the subnormal
      // grid move later crossings too, so only the area is compared there.
      const bool subnormal = scale < 0x1p-1000;
      Polygon reference_subject = scaled_subject;
      for (Point2d& p : reference_subject.shell)
        p = {p.x / scale, p.y / scale};
      Ring reference_window = scaled_window;
      for (Point2d& p : reference_window)
        p = {p.x / scale, p.y / scale};
      auto base = clip_sutherland_hodgman({reference_subject}, reference_window);
      ASSERT_TRUE(base.ok());
      const double area_tolerance = subnormal ? 1e-2 : 1e-9;
      auto result = clip_sutherland_hodgman({scaled_subject}, scaled_window);
      ASSERT_TRUE(result.ok());
      ASSERT_EQ(result->size(), base->size());
      for (std::size_t p = 0; p < base->size(); ++p) {
        const Ring& a = (*base)[p].shell;
        const Ring& b = (*result)[p].shell;
        // The long double path may round a crossing differently by an ulp, which can
        // make or unmake a repeated point: compare as point sets, to a tolerance.
        Ring b_unscaled;
        for (Point2d q : b)
          b_unscaled.push_back({q.x / scale, q.y / scale});
        if (!subnormal) {
          EXPECT_TRUE(within(a, b_unscaled, 1e-10)) << to_wkt(*base) << " " << scale;
          EXPECT_TRUE(within(b_unscaled, a, 1e-10)) << to_wkt(*base) << " " << scale;
        }
        EXPECT_NEAR(std::abs(signed_area(b_unscaled)), std::abs(signed_area(a)), area_tolerance);
      }
    }
  }
}

// The oracle: GEOS's intersection area, over convex, concave and holed subjects against
// rectangles, triangles, turned rectangles and hulls; origins checked on every edge.
TEST(SutherlandHodgman, AreaMatchesGeosOnRandomInputs) {
  Geos geos;
  Rng rng{2024};
  std::size_t cut = 0, convex_checked = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const int kind = trial % 3;
    const Polygon subject = random_subject(rng, kind);
    if (subject.shell.size() < 3) continue;
    const MultiPolygon subjects{subject};
    ASSERT_TRUE(geos.valid(subjects)) << to_wkt(subjects);
    const Ring window = rng.below(2) == 0 ? random_window(rng) : reversed(random_window(rng));
    ClipOrigins origins;
    auto result = clip_sutherland_hodgman(subjects, window, &origins);
    ASSERT_TRUE(result.ok()) << result.error().message;
    const double expected = geos.intersection_area(subjects, window);
    ASSERT_GE(expected, 0);
    const double got = area(*result);
    ASSERT_NEAR(got, expected, 1e-9 * expected + 1e-9)
        << to_wkt(subjects) << " by " << to_wkt({Polygon{window, {}}});
    cut += expected > 0 && expected < area(subject);
    for (const Polygon& polygon : *result) {
      EXPECT_GT(signed_area(polygon.shell), 0);
      for (const Ring& hole : polygon.holes)
        EXPECT_LT(signed_area(hole), 0);
    }
    expect_origins_right(subjects, window, *result, origins, 1e-9);
    if (kind == 0 && !result->empty()) {
      // Convex by convex: at most n + m vertices.
      EXPECT_LE((*result)[0].shell.size(), subject.shell.size() + window.size());
      ++convex_checked;
    }
  }
  EXPECT_GT(cut, 2000u);  // most cases really cut
  EXPECT_GT(convex_checked, 1000u);
}

// Several subject polygons: rings are numbered through all of them.
TEST(SutherlandHodgman, RingsAreNumberedAcrossPolygons) {
  const Ring window{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const MultiPolygon subject{
      {{{20, 20}, {30, 20}, {30, 30}}, {}},  // ring 0, gone
      {{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}, {{{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}}},  // 1, 2
      {{{8, 8}, {12, 8}, {12, 12}}, {}},                                               // ring 3
  };
  ClipOrigins origins;
  auto result = clip_sutherland_hodgman(subject, window, &origins);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->size(), 2u);
  std::set<std::uint32_t> rings;
  for (const auto& polygon : origins)
    for (const auto& ring : polygon)
      for (const EdgeOrigin& o : ring)
        if (!o.on_window) rings.insert(o.ring);
  EXPECT_EQ(rings, (std::set<std::uint32_t>{1, 2, 3}));
  expect_origins_right(subject, window, *result, origins, 1e-12);
  EXPECT_EQ(area(*result), 25 - 1 + 2);
}

// Across random concave subjects, no stage emits more than 3/2 of what it received.
TEST(SutherlandHodgman, StageOutputsStayWithinThreeHalves) {
  Rng rng{31337};
  for (int trial = 0; trial < 2000; ++trial) {
    const Polygon subject = random_subject(rng, 1);
    auto window = ConvexWindow::create(random_window(rng));
    ASSERT_TRUE(window.ok());
    SutherlandHodgmanPipeline pipeline(*window, true);
    for (Point2d p : subject.shell)
      pipeline.push(p);
    (void)pipeline.finish();
    std::size_t received = subject.shell.size();
    for (const auto& emitted : pipeline.stage_outputs()) {
      EXPECT_LE(emitted.size(), 3 * received / 2);
      received = emitted.size();
    }
  }
}

TEST(LineCrossing, AxisAlignedLinesGetTheirCoordinateExactly) {
  Rng rng{5};
  for (int trial = 0; trial < 10000; ++trial) {
    const double c = rng.uniform(-10, 10);
    const Point2d s{rng.uniform(-100, c - 1e-3), rng.uniform(-100, 100)};
    const Point2d e{rng.uniform(c + 1e-3, 100), rng.uniform(-100, 100)};
    const Point2d v = line_crossing({c, 0}, {c, 1}, s, e);
    EXPECT_EQ(v.x, c);
    EXPECT_GE(v.y, std::min(s.y, e.y));
    EXPECT_LE(v.y, std::max(s.y, e.y));
    const Point2d h = line_crossing({0, c}, {1, c}, {s.y, s.x}, {e.y, e.x});
    EXPECT_EQ(h.y, c);
    EXPECT_EQ(h.x, v.y);
  }
  // Extremes that overflow or underflow in plain doubles.
  const Point2d huge = line_crossing({0, -1e308}, {1, 1e308}, {-1e308, 1e308}, {1e308, -1e308});
  EXPECT_TRUE(std::isfinite(huge.x) && std::isfinite(huge.y));
  EXPECT_NEAR(huge.x, 0, 1e293);
  const Point2d tiny =
      line_crossing({0, 0}, {0x1p-1074, 0x1p-1074}, {0, 0x1p-1070}, {0x1p-1070, 0});
  EXPECT_EQ(tiny.x, 0x1p-1071);
  EXPECT_EQ(tiny.y, 0x1p-1071);
}

}  // namespace
}  // namespace rastrum::geometry

// The composite shapes (clip, group) and the fills in scenes: the pixel guarantees of the
// format checked against the same shapes drawn unclipped and masked, or moved by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {
namespace {

constexpr Rgba8 kBlack{0, 0, 0, 255};
constexpr Rgba8 kWhite{255, 255, 255, 255};

std::string error_of(std::string_view json) {
  auto scene = parse_scene(json, "scene.json");
  if (!scene) return scene.error().message;
  auto image = render_scene(*scene);
  return image ? "" : image.error().message;
}

Image render(const Scene& scene) {
  auto image = render_scene(scene);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image ? std::move(*image) : Image{};
}

Scene on_canvas(int w, int h, std::vector<Shape> shapes) {
  Scene scene;
  scene.canvas = {w, h, kBlack};
  scene.shapes = std::move(shapes);
  return scene;
}

// Pixels of `full` inside the window (per `inclusive_top`: lines keep i == xmax, areas
// do not), black elsewhere.
Image masked(const Image& full, double xmin, double ymin, double xmax, double ymax,
             bool inclusive_top) {
  auto out = Image::create(full.width(), full.height(), kBlack);
  for (int j = 0; j < full.height(); ++j)
    for (int i = 0; i < full.width(); ++i) {
      const bool in_x = xmin <= i && (inclusive_top ? i <= xmax : i < xmax);
      const bool in_y = ymin <= j && (inclusive_top ? j <= ymax : j < ymax);
      if (in_x && in_y) out->at(i, j) = full.at(i, j);
    }
  return std::move(*out);
}

int differing_pixels(const Image& a, const Image& b) {
  int n = 0;
  for (int j = 0; j < a.height(); ++j)
    for (int i = 0; i < a.width(); ++i)
      n += !(a.at(i, j) == b.at(i, j));
  return n;
}

ClipShape clip_of(double xmin, double ymin, double xmax, double ymax, std::vector<Shape> shapes,
                  PolygonClipAlgorithm polygon = PolygonClipAlgorithm::sutherland_hodgman,
                  raster::LineClipper line = raster::LineClipper::cohen_sutherland) {
  ClipShape clip;
  clip.xmin = xmin, clip.ymin = ymin, clip.xmax = xmax, clip.ymax = ymax;
  clip.polygon_algorithm = polygon;
  clip.line_algorithm = line;
  clip.shapes = std::move(shapes);
  return clip;
}

double coordinate(std::mt19937& rng, int kind, double size) {
  std::uniform_real_distribution<double> u(-0.3 * size, 1.3 * size);
  const double v = u(rng);
  switch (kind) {
    case 0:
      return std::round(v);  // integers: edges through sample points
    case 1:
      return std::round(v * 2) / 2;  // half-integers
    default:
      return v;
  }
}

// The format's guarantee: a clipped polygon fills exactly the unclipped polygon's pixels
// with xmin <= i < xmax and ymin <= j < ymax, whichever clipper and rasterizer.
TEST(SceneClip, PolygonPixelsAreTheUnclippedOnesInsideTheWindow) {
  std::mt19937 rng(7);
  constexpr int kSize = 40;
  int cases = 0;
  for (int t = 0; t < 600; ++t) {
    const int kind = t % 3;
    PolygonShape polygon;
    const int n = 3 + int(rng() % 9);
    for (int k = 0; k < n; ++k)
      polygon.points.push_back({coordinate(rng, kind, kSize), coordinate(rng, kind, kSize)});
    polygon.fill_rule = (t / 3) % 2 ? FillRule::nonzero : FillRule::even_odd;
    polygon.algorithm = (t / 6) % 2 ? PolygonAlgorithm::half_space : PolygonAlgorithm::scanline;
    double x0 = coordinate(rng, (t / 12) % 3, kSize), x1 = coordinate(rng, (t / 12) % 3, kSize);
    double y0 = coordinate(rng, (t / 12) % 3, kSize), y1 = coordinate(rng, (t / 12) % 3, kSize);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const Image full = render(on_canvas(kSize, kSize, {polygon}));
    const Image expected = masked(full, x0, y0, x1, y1, false);
    for (auto algorithm :
         {PolygonClipAlgorithm::sutherland_hodgman, PolygonClipAlgorithm::weiler_atherton}) {
      const Image clipped =
          render(on_canvas(kSize, kSize, {clip_of(x0, y0, x1, y1, {polygon}, algorithm)}));
      ASSERT_EQ(differing_pixels(clipped, expected), 0)
          << "case " << t << " algorithm " << int(algorithm);
      ++cases;
    }
  }
  EXPECT_EQ(cases, 1200);
}

// Simple (star-shaped) polygons, so that Weiler-Atherton does the clipping, with vertices
// on the grid, on half-integers (edges through sample points) and anywhere.
TEST(SceneClip, SimplePolygonPixelsAreTheUnclippedOnesInsideTheWindow) {
  std::mt19937 rng(13);
  constexpr int kSize = 48;
  std::uniform_real_distribution<double> u01(0, 1);
  int accepted = 0;
  for (int t = 0; t < 500; ++t) {
    const int kind = t % 3;
    PolygonShape polygon;
    const int n = 3 + int(rng() % 14);
    std::vector<double> angles(std::size_t(n), 0.0);
    for (double& a : angles)
      a = u01(rng) * 2 * 3.14159265358979;
    std::sort(angles.begin(), angles.end());
    for (double a : angles) {
      const double r = 4 + u01(rng) * 26;
      Point2d p{24 + r * std::cos(a), 24 + r * std::sin(a)};
      if (kind == 0) p = {std::round(p.x), std::round(p.y)};
      if (kind == 1) p = {std::round(p.x * 2) / 2, std::round(p.y * 2) / 2};
      polygon.points.push_back(p);
    }
    polygon.algorithm = t % 2 ? PolygonAlgorithm::half_space : PolygonAlgorithm::scanline;
    double x0 = coordinate(rng, kind, kSize), x1 = coordinate(rng, kind, kSize);
    double y0 = coordinate(rng, kind, kSize), y1 = coordinate(rng, kind, kSize);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    // Weiler-Atherton accepts most (the scene falls back to Sutherland-Hodgman otherwise).
    const geometry::Ring box = {{0, 0}, {kSize, 0}, {kSize, kSize}, {0, kSize}};
    // (Rounding vertices to the grid can make an edge touch another: not simple.)
    accepted += geometry::clip_weiler_atherton({{polygon.points, {}}}, {{box, {}}}).ok();
    const Image full = render(on_canvas(kSize, kSize, {polygon}));
    const Image expected = masked(full, x0, y0, x1, y1, false);
    for (auto algorithm :
         {PolygonClipAlgorithm::weiler_atherton, PolygonClipAlgorithm::sutherland_hodgman}) {
      const Image clipped =
          render(on_canvas(kSize, kSize, {clip_of(x0, y0, x1, y1, {polygon}, algorithm)}));
      ASSERT_EQ(differing_pixels(clipped, expected), 0)
          << "case " << t << " algorithm " << int(algorithm);
    }
  }
  EXPECT_GT(accepted, 400);
}

// The same for lines: xmin <= i <= xmax, ymin <= j <= ymax.
TEST(SceneClip, LinePixelsAreTheUnclippedOnesInsideTheWindow) {
  std::mt19937 rng(11);
  constexpr int kSize = 48;
  for (int t = 0; t < 800; ++t) {
    LineShape line;
    auto coord = [&] { return std::int64_t(rng() % 80) - 16; };
    line.from = {coord(), coord()};
    line.to = {coord(), coord()};
    line.algorithm = t % 2 ? LineAlgorithm::dda : LineAlgorithm::midpoint;
    double x0 = coordinate(rng, 2, kSize), x1 = coordinate(rng, 2, kSize);
    double y0 = coordinate(rng, 2, kSize), y1 = coordinate(rng, 2, kSize);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const Image full = render(on_canvas(kSize, kSize, {line}));
    const Image expected = masked(full, x0, y0, x1, y1, true);
    for (auto clipper :
         {raster::LineClipper::cohen_sutherland, raster::LineClipper::liang_barsky}) {
      const Image clipped = render(on_canvas(
          kSize, kSize,
          {clip_of(x0, y0, x1, y1, {line}, PolygonClipAlgorithm::sutherland_hodgman, clipper)}));
      ASSERT_EQ(differing_pixels(clipped, expected), 0) << "case " << t;
    }
  }
}

TEST(SceneClip, NestedWindowsIntersect) {
  PolygonShape square;
  square.points = {{0, 0}, {20, 0}, {20, 20}, {0, 20}};
  const Image nested =
      render(on_canvas(20, 20, {clip_of(2, 3, 15, 12, {clip_of(5, 1, 18, 9, {square})})}));
  const Image single = render(on_canvas(20, 20, {clip_of(5, 3, 15, 9, {square})}));
  EXPECT_EQ(differing_pixels(nested, single), 0);
  EXPECT_EQ(nested.at(5, 3), kWhite);
  EXPECT_EQ(nested.at(14, 8), kWhite);
  EXPECT_EQ(nested.at(15, 8), kBlack);
  EXPECT_EQ(nested.at(4, 5), kBlack);
}

TEST(SceneClip, WindowOutsideTheCanvasDrawsNothing) {
  PolygonShape square;
  square.points = {{-100, -100}, {100, -100}, {100, 100}, {-100, 100}};
  const Image image = render(on_canvas(8, 8, {clip_of(20, 20, 30, 30, {square})}));
  EXPECT_EQ(differing_pixels(image, render(on_canvas(8, 8, {}))), 0);
}

// A self-intersecting polygon clipped with Weiler-Atherton (which takes simple polygons)
// still keeps its pixels: such polygons go through Sutherland-Hodgman.
TEST(SceneClip, SelfIntersectingPolygonsKeepTheirPixels) {
  PolygonShape star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * 3.14159265358979 * (k * 2 % 5) / 5;
    star.points.push_back({16 + 14 * std::cos(a), 16 + 14 * std::sin(a)});
  }
  for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
    star.fill_rule = rule;
    const Image full = render(on_canvas(32, 32, {star}));
    const Image clipped = render(on_canvas(
        32, 32, {clip_of(4.5, 6.25, 27, 25.5, {star}, PolygonClipAlgorithm::weiler_atherton)}));
    EXPECT_EQ(differing_pixels(clipped, masked(full, 4.5, 6.25, 27, 25.5, false)), 0);
  }
  // A figure eight: signed area zero, yet it covers pixels.
  PolygonShape eight;
  eight.points = {{2, 2}, {14, 14}, {14, 2}, {2, 14}};
  const Image full = render(on_canvas(16, 16, {eight}));
  for (auto algorithm :
       {PolygonClipAlgorithm::sutherland_hodgman, PolygonClipAlgorithm::weiler_atherton}) {
    const Image clipped =
        render(on_canvas(16, 16, {clip_of(3.5, 1, 12.5, 15, {eight}, algorithm)}));
    EXPECT_EQ(differing_pixels(clipped, masked(full, 3.5, 1, 12.5, 15, false)), 0);
    EXPECT_EQ(clipped.at(4, 7), kWhite);
  }
}

TEST(SceneGroup, OperationsApplyInListOrder) {
  // translate then rotate 90 degrees: (1, 0) -> (3, 0) -> (0, 3); the other order gives (2, 1).
  auto parsed = parse_scene(R"({"canvas": {"width": 8, "height": 8}, "shapes": [
      {"type": "group", "transform": [{"translate": [2, 0]}, {"rotate": {"degrees": 90}}],
       "shapes": [{"type": "line", "from": [1, 0], "to": [1, 0]}]}]})",
                            "scene.json");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  const Image image = render(*parsed);
  EXPECT_EQ(image.at(0, 3), kWhite);
  EXPECT_EQ(image.at(2, 1), kBlack);
}

// Each OP of the format, read from JSON, moves points where its definition says.
TEST(SceneGroup, EveryOperationMovesPointsAsDefined) {
  struct Case {
    const char* op;
    Point2d in, out;
  };
  const Case cases[] = {
      {R"({"translate": [2, -3]})", {1, 1}, {3, -2}},
      {R"({"rotate": {"degrees": 90, "about": [1, 1]}})", {2, 1}, {1, 2}},
      {R"({"rotate": {"degrees": 30}})", {1, 0}, {0.8660254037844386, 0.5}},
      {R"({"scale": {"factor": 3, "about": [1, 1]}})", {2, 2}, {4, 4}},
      {R"({"scale": {"factor": [2, 0.5]}})", {3, 4}, {6, 2}},
      // Along (1, 1) by 3: the component along the diagonal triples, the other stays.
      {R"({"scale_along": {"vector": [1, 1], "factor": 3}})", {1, 0}, {2, 1}},
      {R"({"shear": {"vector": [1, 0], "factor": 2, "about": [0, 1]}})", {1, 3}, {5, 3}},
      // Left of (0, 1) is negative x: a point at x = 2 lies at distance -2.
      {R"({"shear": {"vector": [0, 1], "factor": 1}})", {2, 0}, {2, -2}},
      {R"({"reflect": {"through": [[0, 1], [1, 1]]}})", {3, 4}, {3, -2}},
      {R"({"reflect": {"through": [[0, 0], [1, 1]]}})", {3, 4}, {4, 3}},
      {R"({"matrix": [1, 2, 3, 4, 5, 6]})", {1, 1}, {6, 15}},
      {R"({"map": {"from": [[0, 0], [1, 0], [0, 1]], "to": [[1, 1], [3, 1], [1, 4]]}})",
       {1, 1},
       {3, 4}},
  };
  for (const Case& c : cases) {
    auto parsed = parse_scene(std::string(R"({"canvas": {"width": 4, "height": 4}, "shapes": [
        {"type": "group", "transform": [)") +
                                  c.op + R"(], "shapes": []}]})",
                              "scene.json");
    ASSERT_TRUE(parsed.ok()) << c.op << ": " << parsed.error().message;
    const Mat3& m = std::get<GroupShape>(parsed->shapes[0]).transform;
    const Point2d p = m.apply(c.in);
    EXPECT_NEAR(p.x, c.out.x, 1e-12) << c.op;
    EXPECT_NEAR(p.y, c.out.y, 1e-12) << c.op;
  }
}

TEST(SceneGroup, NestedGroupsComposeInnerFirst) {
  // Inner: scale by 2 about the origin; outer: translate by (1, 1). (1, 2) -> (2, 4) -> (3, 5).
  auto parsed = parse_scene(R"({"canvas": {"width": 8, "height": 8}, "shapes": [
      {"type": "group", "transform": [{"translate": [1, 1]}], "shapes": [
        {"type": "group", "transform": [{"scale": {"factor": 2}}],
         "shapes": [{"type": "line", "from": [1, 2], "to": [1, 2]}]}]}]})",
                            "scene.json");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(render(*parsed).at(3, 5), kWhite);
}

TEST(SceneGroup, PolygonsMoveExactlyAndEndPointsRoundHalfUp) {
  PolygonShape square;
  square.points = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  GroupShape group;
  group.transform = Mat3::affine(1, 0, 2.5, 0, 1, 0);  // x + 2.5
  group.shapes = {square};
  PolygonShape moved = square;
  for (Point2d& p : moved.points)
    p.x += 2.5;
  EXPECT_EQ(
      differing_pixels(render(on_canvas(10, 10, {group})), render(on_canvas(10, 10, {moved}))), 0);
  // A line end point at x = 0.5 + 2.5 = 3 stays; at 1 + 0.5 = 1.5 rounds to 2.
  GroupShape half;
  half.transform = Mat3::affine(1, 0, 0.5, 0, 1, 0);
  half.shapes = {LineShape{{1, 1}, {1, 1}}};
  EXPECT_EQ(render(on_canvas(4, 4, {half})).at(2, 1), kWhite);
}

TEST(SceneGroup, ClipWindowsStayInCanvasCoordinates) {
  // The group moves the square right by 10; the window does not move with it.
  PolygonShape square;
  square.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  GroupShape group;
  group.transform = Mat3::affine(1, 0, 10, 0, 1, 0);
  group.shapes = {clip_of(0, 0, 15, 20, {square})};
  const Image image = render(on_canvas(20, 10, {group}));
  EXPECT_EQ(image.at(10, 5), kWhite);
  EXPECT_EQ(image.at(14, 5), kWhite);
  EXPECT_EQ(image.at(15, 5), kBlack);
  EXPECT_EQ(image.at(5, 5), kBlack);
}

TEST(SceneFill, FloodAndBoundaryFillInScenes) {
  auto parsed = parse_scene(R"({"canvas": {"width": 12, "height": 12}, "shapes": [
      {"type": "polyline", "points": [[1, 1], [10, 1], [10, 10], [1, 10]], "closed": true,
       "color": "#ff0000"},
      {"type": "boundary_fill", "seed": [5, 5], "boundary": "#ff0000", "color": "#00ff00"},
      {"type": "flood_fill", "seed": [0, 0], "color": "#0000ff", "connectivity": 8}]})",
                            "scene.json");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  const Image image = render(*parsed);
  EXPECT_EQ(image.at(5, 5), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(image.at(2, 9), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(image.at(1, 1), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(image.at(0, 0), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(image.at(11, 11), (Rgba8{0, 0, 255, 255}));
}

TEST(SceneFill, ClipWindowsLimitFills) {
  FloodFillShape fill{{5, 5}, kWhite, raster::Connectivity::four};
  const Image image = render(on_canvas(10, 10, {clip_of(2, 2, 6.5, 8, {fill})}));
  EXPECT_EQ(image.at(2, 2), kWhite);
  EXPECT_EQ(image.at(6, 7), kWhite);
  EXPECT_EQ(image.at(7, 7), kBlack);
  EXPECT_EQ(image.at(6, 8), kBlack);
  // A seed outside the window fills nothing.
  const Image none = render(on_canvas(10, 10, {clip_of(6, 6, 9, 9, {fill})}));
  EXPECT_EQ(none.at(7, 7), kBlack);
}

TEST(SceneErrors, CompositeShapes) {
  const std::string canvas = R"({"canvas": {"width": 8, "height": 8}, "shapes": [)";
  EXPECT_EQ(
      error_of(canvas + R"({"type": "clip", "window": [5, 0, 1, 4], "shapes": []}]})"),
      "scene.json: shapes[0].window: expected xmin <= xmax and ymin <= ymax, got [5, 0, 1, 4]");
  EXPECT_EQ(error_of(canvas + R"({"type": "clip", "window": [0, 0, 1], "shapes": []}]})"),
            "scene.json: shapes[0].window: expected [xmin, ymin, xmax, ymax], got [0, 0, 1]");
  EXPECT_EQ(error_of(canvas + R"({"type": "clip", "window": [0, 0, 1, 1],
                                  "polygon_algorithm": "weiler-athertn", "shapes": []}]})"),
            "scene.json: shapes[0].polygon_algorithm: unknown polygon clipping algorithm "
            "\"weiler-athertn\" (did you mean \"weiler-atherton\"?)");
  EXPECT_EQ(error_of(canvas + R"({"type": "clip", "window": [0, 0, 1, 1]}]})"),
            "scene.json: shapes[0]: missing key \"shapes\"");
  EXPECT_EQ(error_of(canvas + R"({"type": "group", "transform": [{"rotat": {"degrees": 3}}],
                                  "shapes": []}]})"),
            "scene.json: shapes[0].transform[0]: unknown transform \"rotat\" (did you mean "
            "\"rotate\"?)");
  EXPECT_EQ(error_of(canvas + R"({"type": "group", "transform": [{"translate": [1, 2],
                                  "rotate": {"degrees": 3}}], "shapes": []}]})"),
            "scene.json: shapes[0].transform[0]: expected an object with one OP (\"translate\", "
            "\"rotate\", \"scale\", \"scale_along\", \"shear\", \"reflect\", \"matrix\", or "
            "\"map\"), got {\"rotate\": {\"degrees\": 3}, \"translate\": [1, 2]}");
  EXPECT_NE(error_of(canvas + R"({"type": "group", "transform": [{"reflect":
                                  {"through": [[1, 1], [1, 1]]}}], "shapes": []}]})")
                .find("scene.json: shapes[0].transform[0].reflect.through: "),
            std::string::npos);
  EXPECT_NE(error_of(canvas + R"({"type": "group", "transform": [{"map": {"from":
                                  [[0, 0], [1, 1], [2, 2]], "to": [[0, 0], [1, 0], [0, 1]]}}],
                                  "shapes": []}]})")
                .find("scene.json: shapes[0].transform[0].map.from: "),
            std::string::npos);
  EXPECT_EQ(error_of(canvas + R"({"type": "flood_fill", "seed": [1, 1], "connectivity": 6}]})"),
            "scene.json: shapes[0].connectivity: expected 4 or 8, got 6");
  EXPECT_EQ(error_of(canvas + R"({"type": "boundary_fill", "seed": [1, 1]}]})"),
            "scene.json: shapes[0]: missing key \"boundary\"");
  EXPECT_EQ(error_of(canvas + R"({"type": "flood_fill", "seed": [9, 1]}]})"),
            "shapes[0]: seed [9, 1] is outside the canvas (8 x 8)");
  // Errors of nested shapes name their place.
  EXPECT_EQ(error_of(canvas + R"({"type": "group", "transform": [{"scale": {"factor": 1e10}}],
      "shapes": [{"type": "line", "from": [0, 0], "to": [0, 0]},
                 {"type": "line", "from": [1, 0], "to": [0, 0]}]}]})"),
            "shapes[0].shapes[1]: end point (1, 0) moves to (10000000000, 0), outside [-2^31, "
            "2^31]");
}

TEST(SceneErrors, NestingIsBounded) {
  std::string json = R"({"canvas": {"width": 8, "height": 8}, "shapes": [)";
  for (int k = 0; k < kMaxNesting + 1; ++k)
    json += R"({"type": "group", "shapes": [)";
  for (int k = 0; k < kMaxNesting + 1; ++k)
    json += "]}";
  json += "]}";
  std::string path = "shapes[0]";
  for (int k = 0; k < kMaxNesting; ++k)
    path += ".shapes[0]";
  EXPECT_EQ(error_of(json),
            "scene.json: " + path + ": clips and groups nest more than 32 levels deep");
  // One level less is fine.
  std::string ok = R"({"canvas": {"width": 8, "height": 8}, "shapes": [)";
  for (int k = 0; k < kMaxNesting; ++k)
    ok += R"({"type": "group", "shapes": [)";
  for (int k = 0; k < kMaxNesting; ++k)
    ok += "]}";
  ok += "]}";
  EXPECT_EQ(error_of(ok), "");
}

}  // namespace
}  // namespace rastrum::scene

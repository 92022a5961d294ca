// Rendering: pixels checked against values computed by hand from the format's pixel rules,
// and scenes checked against the same drawing done directly with the raster API.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"
#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {
namespace {

constexpr Rgba8 kBlack{0, 0, 0, 255};
constexpr Rgba8 kWhite{255, 255, 255, 255};

Image render_json(std::string_view json) {
  auto scene = parse_scene(json, "scene.json");
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  if (!scene) return {};
  auto image = render_scene(*scene);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image ? std::move(*image) : Image{};
}

std::set<std::pair<int, int>> pixels_of(const Image& image, Rgba8 color) {
  std::set<std::pair<int, int>> out;
  for (int j = 0; j < image.height(); ++j)
    for (int i = 0; i < image.width(); ++i)
      if (image.at(i, j) == color) out.insert({i, j});
  return out;
}

TEST(SceneRender, BackgroundOnly) {
  const Image image =
      render_json(R"({"canvas": {"width": 7, "height": 3, "background": "#10203040"}})");
  ASSERT_EQ(image.width(), 7);
  ASSERT_EQ(image.height(), 3);
  EXPECT_EQ(pixels_of(image, {16, 32, 48, 64}).size(), 21u);
}

TEST(SceneRender, DefaultBackgroundIsOpaqueBlack) {
  const Image image = render_json(R"({"canvas": {"width": 2, "height": 2}})");
  EXPECT_EQ(pixels_of(image, kBlack).size(), 4u);
}

TEST(SceneRender, MidpointLineByHand) {
  // From (0, 0) to (4, 2): the ideal y at x = 0..4 is 0, 0.5, 1, 1.5, 2; midpoint takes the
  // nearest integer, and at a tie the smaller one.
  const Image image = render_json(R"({"canvas": {"width": 6, "height": 4},
      "shapes": [{"type": "line", "from": [0, 0], "to": [4, 2]}]})");
  const std::set<std::pair<int, int>> expected = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}};
  EXPECT_EQ(pixels_of(image, kWhite), expected);
}

TEST(SceneRender, LineDirectionDoesNotMatter) {
  const Image forward = render_json(R"({"canvas": {"width": 20, "height": 20},
      "shapes": [{"type": "line", "from": [1, 3], "to": [17, 12]}]})");
  const Image backward = render_json(R"({"canvas": {"width": 20, "height": 20},
      "shapes": [{"type": "line", "from": [17, 12], "to": [1, 3]}]})");
  EXPECT_EQ(forward, backward);
  EXPECT_EQ(pixels_of(forward, kWhite).size(), 17u);  // one pixel per step along x
}

TEST(SceneRender, SteepLineByHand) {
  // From (1, 0) to (2, 3): y is the major axis; x at y = 0..3 is 1, 4/3, 5/3, 2.
  const Image image = render_json(R"({"canvas": {"width": 4, "height": 4},
      "shapes": [{"type": "line", "from": [1, 0], "to": [2, 3], "color": "#00ff00"}]})");
  const std::set<std::pair<int, int>> expected = {{1, 0}, {1, 1}, {2, 2}, {2, 3}};
  EXPECT_EQ(pixels_of(image, {0, 255, 0, 255}), expected);
}

TEST(SceneRender, LinesMatchTheRasterApi) {
  for (const char* algorithm : {"midpoint", "dda"}) {
    const Image scene = render_json(std::string(R"({"canvas": {"width": 40, "height": 30},
        "shapes": [{"type": "line", "from": [-7, 3], "to": [52, 25], "color": "#ff0000",
                    "algorithm": ")") +
                                    algorithm + R"("}]})");
    auto direct = Image::create(40, 30, kBlack);
    ASSERT_TRUE(direct.ok());
    raster::LineOptions options;
    options.algorithm = std::string(algorithm) == "dda" ? raster::LineAlgorithm::dda
                                                        : raster::LineAlgorithm::midpoint;
    ASSERT_TRUE(raster::draw_line(*direct, {-7, 3}, {52, 25}, {255, 0, 0, 255}, options).ok());
    EXPECT_EQ(scene, *direct) << algorithm;
  }
}

TEST(SceneRender, PolylineMatchesTheRasterApi) {
  const Image scene = render_json(R"({"canvas": {"width": 30, "height": 30},
      "shapes": [{"type": "polyline", "points": [[2, 2], [25, 5], [12, 27], [3, 20]],
                  "closed": true, "color": [0, 0, 255, 128], "algorithm": "dda"}]})");
  auto direct = Image::create(30, 30, kBlack);
  ASSERT_TRUE(direct.ok());
  ASSERT_TRUE(raster::draw_polyline(*direct, {{2, 2}, {25, 5}, {12, 27}, {3, 20}}, true,
                                    {0, 0, 255, 128}, raster::LineAlgorithm::dda)
                  .ok());
  EXPECT_EQ(scene, *direct);
}

TEST(SceneRender, TranslucentPolylineDrawsSharedVerticesOnce) {
  // Blending would make a pixel drawn twice brighter than the rest.
  const Image image = render_json(R"({"canvas": {"width": 12, "height": 12},
      "shapes": [{"type": "polyline", "points": [[1, 1], [10, 1], [10, 10], [1, 10]],
                  "closed": true, "color": "#ffffff80"}]})");
  const Rgba8 once = blend_over({255, 255, 255, 128}, kBlack);
  EXPECT_EQ(pixels_of(image, once).size(), 36u);  // the 10 x 10 square's rim
  EXPECT_EQ(pixels_of(image, kBlack).size(), 144u - 36u);
}

TEST(SceneRender, PolygonRectangleByHand) {
  // Pixels (i, j) with 1 <= i < 4 and 1 <= j < 3: the top and right edges are not drawn.
  const Image image = render_json(R"({"canvas": {"width": 6, "height": 5},
      "shapes": [{"type": "polygon", "points": [[1, 1], [4, 1], [4, 3], [1, 3]]}]})");
  std::set<std::pair<int, int>> expected;
  for (int j = 1; j < 3; ++j)
    for (int i = 1; i < 4; ++i)
      expected.insert({i, j});
  EXPECT_EQ(pixels_of(image, kWhite), expected);
}

TEST(SceneRender, PolygonTriangleByHand) {
  // Edges (0,0)-(4.5,0) horizontal, (4.5,0)-(0,4.5) crossing scanline j at x = 4.5 - j,
  // (0,4.5)-(0,0) at x = 0. Row j holds the i with 0 <= i and i < 4.5 - j.
  const Image image = render_json(R"({"canvas": {"width": 8, "height": 8},
      "shapes": [{"type": "polygon", "points": [[0, 0], [4.5, 0], [0, 4.5]]}]})");
  std::set<std::pair<int, int>> expected;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i < 8; ++i)
      if (i < 4.5 - j) expected.insert({i, j});
  EXPECT_EQ(pixels_of(image, kWhite), expected);
}

TEST(SceneRender, FillRulesDifferInsideAPentagram) {
  auto star = [](const char* rule) {
    std::string points;
    for (int k = 0; k < 5; ++k) {
      const double a = 1.5707963267948966 + 2 * 3.141592653589793 * ((k * 2) % 5) / 5;
      points += (k ? ", [" : "[") + std::to_string(20 + 15 * std::cos(a)) + ", " +
                std::to_string(20 + 15 * std::sin(a)) + "]";
    }
    return render_json(R"({"canvas": {"width": 40, "height": 40}, "shapes": [
        {"type": "polygon", "points": [)" +
                       points + R"(], "fill_rule": ")" + rule + R"("}]})");
  };
  const Image even_odd = star("even-odd");
  const Image nonzero = star("nonzero");
  EXPECT_EQ(even_odd.at(20, 20), kBlack);  // the centre pentagon is a hole
  EXPECT_EQ(nonzero.at(20, 20), kWhite);   // winding number 2: filled
  EXPECT_EQ(even_odd.at(20, 33), kWhite);  // a point of the star: both fill it
  EXPECT_EQ(nonzero.at(20, 33), kWhite);
}

TEST(SceneRender, PolygonMatchesTheRasterApi) {
  const std::vector<Point2d> points = {{0.5, 0.5}, {30.25, 3}, {10, 8}, {28, 25.5}, {2, 20}};
  const Image scene = render_json(R"({"canvas": {"width": 32, "height": 32}, "shapes": [
      {"type": "polygon", "points": [[0.5, 0.5], [30.25, 3], [10, 8], [28, 25.5], [2, 20]],
       "color": "#336699", "fill_rule": "nonzero"}]})");
  auto direct = Image::create(32, 32, kBlack);
  ASSERT_TRUE(direct.ok());
  raster::PolygonOptions options;
  options.rule = raster::FillRule::nonzero;
  ASSERT_TRUE(raster::fill_polygon(*direct, std::span<const Point2d>(points),
                                   {0x33, 0x66, 0x99, 255}, options)
                  .ok());
  EXPECT_EQ(scene, *direct);
}

TEST(SceneRender, TranslucentPolygonBlendsSourceOver) {
  // 50% red over opaque black: (255 * 128 + 0 * 127) / 255 = 128.
  const Image image = render_json(R"({"canvas": {"width": 4, "height": 4},
      "shapes": [{"type": "polygon", "points": [[0, 0], [4, 0], [4, 4], [0, 4]],
                  "color": "#ff000080"}]})");
  EXPECT_EQ(pixels_of(image, {128, 0, 0, 255}).size(), 16u);
}

TEST(SceneRender, LaterShapesDrawOverEarlier) {
  const Image image = render_json(R"({"canvas": {"width": 5, "height": 5}, "shapes": [
      {"type": "polygon", "points": [[0, 0], [5, 0], [5, 5], [0, 5]], "color": "#0000ff"},
      {"type": "line", "from": [0, 2], "to": [4, 2], "color": "#ff0000"}]})");
  EXPECT_EQ(pixels_of(image, {255, 0, 0, 255}).size(), 5u);
  EXPECT_EQ(pixels_of(image, {0, 0, 255, 255}).size(), 20u);
}

TEST(SceneRender, HugeCoordinatesAreClippedCheaply) {
  const auto start = std::chrono::steady_clock::now();
  const Image image = render_json(R"({"canvas": {"width": 16, "height": 16}, "shapes": [
      {"type": "line", "from": [-2147483648, 3], "to": [2147483648, 7]},
      {"type": "polygon", "points": [[-1e12, -1e12], [1e12, -1e12], [0, 0.5]],
       "color": "#ff0000"}]})");
  // Far below any real limit; an unclipped walk of 2^32 pixels would take seconds.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  // The line's slope is 4 / 2^32: every visible pixel is on row 5 (the ideal y is 5 + tiny).
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(image.at(i, 5), kWhite) << i;
  EXPECT_EQ(image.at(0, 0), (Rgba8{255, 0, 0, 255}));
}

TEST(SceneRender, ProgressIsReportedPerShape) {
  Scene scene;
  scene.canvas = {4, 4, kBlack};
  scene.shapes.assign(3, LineShape{});
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  RenderOptions options;
  options.progress = [&](std::size_t done, std::size_t total) { calls.push_back({done, total}); };
  ASSERT_TRUE(render_scene(scene, options).ok());
  EXPECT_EQ(calls, (std::vector<std::pair<std::size_t, std::size_t>>{{1, 3}, {2, 3}, {3, 3}}));
}

}  // namespace
}  // namespace rastrum::scene

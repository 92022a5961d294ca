// The scene loader: every kind of bad input gives one message naming the place, and valid
// input gives the model with the documented defaults.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <variant>

#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {
namespace {

// The error message for a document, or "ok" when it parses.
std::string error_of(std::string_view json) {
  auto scene = parse_scene(json, "scene.json");
  return scene ? std::string("ok") : scene.error().message;
}

// A document with a 10 x 10 canvas and the given shapes (JSON text of the array items).
std::string with_shapes(std::string_view shapes) {
  return R"({"canvas": {"width": 10, "height": 10}, "shapes": [)" + std::string(shapes) + "]}";
}
std::string with_canvas(std::string_view canvas) {
  return R"({"canvas": )" + std::string(canvas) + R"(, "shapes": []})";
}

Scene parse_ok(std::string_view json) {
  auto scene = parse_scene(json, "scene.json");
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene ? *scene : Scene{};
}

TEST(SceneParse, SpecExamplePointNotAPair) {
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1, 1]},
      {"type": "line", "from": [0, 0], "to": [1, 1]},
      {"type": "line", "from": [0, 0], "to": [1, 1]},
      {"type": "polygon", "points": [[0, 0], [5, 0], "12"]})")),
            R"(scene.json: shapes[3].points[2]: expected [x, y], got "12")");
}

TEST(SceneParse, UnknownKeyWithHint) {
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1, 1],
                                     "colour": "#ff0000"})")),
            R"(scene.json: shapes[0]: unknown key "colour" (did you mean "color"?))");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [5, 0], [0, 5]],
                                     "fill-rule": "nonzero"})")),
            R"(scene.json: shapes[0]: unknown key "fill-rule" (did you mean "fill_rule"?))");
  EXPECT_EQ(error_of(R"({"canvas": {"widht": 10, "height": 10}})"),
            R"(scene.json: canvas: unknown key "widht" (did you mean "width"?))");
  EXPECT_EQ(error_of(R"({"canvas": {"width": 10, "height": 10}, "shape": []})"),
            R"(scene.json: unknown key "shape" (did you mean "shapes"?))");
}

TEST(SceneParse, UnknownKeyWithoutHintListsTheKeys) {
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1, 1],
                                     "points": []})")),
            R"(scene.json: shapes[0]: unknown key "points" (keys of a line: "type", "from", )"
            R"("to", "color", "algorithm"))");
  EXPECT_EQ(
      error_of(R"({"canvas": {"width": 10, "height": 10}, "version": 1})"),
      R"(scene.json: unknown key "version" (keys of a scene: "canvas", "animation", "shapes"))");
}

TEST(SceneParse, UnknownKeysAreReportedBeforeMissingOnes) {
  // The check order is fixed, so the message does not depend on the JSON library.
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "form": [0, 0], "to": [1, 1]})")),
            R"(scene.json: shapes[0]: unknown key "form" (did you mean "from"?))");
}

TEST(SceneParse, MissingKeys) {
  EXPECT_EQ(error_of(R"({"shapes": []})"), R"(scene.json: missing key "canvas")");
  EXPECT_EQ(error_of(with_canvas(R"({"height": 10})")),
            R"(scene.json: canvas: missing key "width")");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 10})")),
            R"(scene.json: canvas: missing key "height")");
  EXPECT_EQ(error_of(with_shapes(R"({"from": [0, 0], "to": [1, 1]})")),
            R"(scene.json: shapes[0]: missing key "type")");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0]})")),
            R"(scene.json: shapes[0]: missing key "to")");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polyline"})")),
            R"(scene.json: shapes[0]: missing key "points")");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polygon", "color": "#ffffff"})")),
            R"(scene.json: shapes[0]: missing key "points")");
}

TEST(SceneParse, WrongTypes) {
  EXPECT_EQ(error_of("[1, 2]"),
            R"(scene.json: expected a scene object with "canvas" and "shapes", got [1, 2])");
  EXPECT_EQ(error_of(R"({"canvas": 5})"),
            R"(scene.json: canvas: expected an object like {"width": 256, "height": 256}, got 5)");
  EXPECT_EQ(error_of(R"({"canvas": {"width": 10, "height": 10}, "shapes": {}})"),
            R"(scene.json: shapes: expected an array of shapes, got {})");
  EXPECT_EQ(error_of(with_shapes(R"("line")")),
            R"(scene.json: shapes[0]: expected a shape object with a "type", got "line")");
  EXPECT_EQ(error_of(with_shapes(R"({"type": 3})")),
            R"(scene.json: shapes[0].type: expected a string, got 3)");
  EXPECT_EQ(error_of(with_canvas(R"({"width": "10", "height": 10})")),
            R"(scene.json: canvas.width: expected an integer, got "10")");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": {"x": 0, "y": 0}, "to": [1, 1]})")),
            R"(scene.json: shapes[0].from: expected [x, y], got {"x": 0, "y": 0})");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0, 0], "to": [1, 1]})")),
            R"(scene.json: shapes[0].from: expected [x, y], got [0, 0, 0])");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [null, 0], "to": [1, 1]})")),
            R"(scene.json: shapes[0].from[0]: expected an integer, got null)");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polyline", "points": [[0, 0]], "closed": 1})")),
            R"(scene.json: shapes[0].closed: expected true or false, got 1)");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polyline", "points": [0, 0]})")),
            R"(scene.json: shapes[0].points[0]: expected [x, y], got 0)");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polygon", "points": "square"})")),
            R"(scene.json: shapes[0].points: expected an array of [x, y] points, got "square")");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [5, 0], [0, "5"]]})")),
            R"(scene.json: shapes[0].points[2][1]: expected a number, got "5")");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [5, 0], [0, 5]],
                                     "fill_rule": 1})")),
            R"(scene.json: shapes[0].fill_rule: expected a string, got 1)");
}

TEST(SceneParse, LongAndNestedValuesAreAbbreviated) {
  EXPECT_EQ(
      error_of(with_shapes(
          R"({"type": "line", "from": "0123456789012345678901234567890123456789abcdef", "to": [1, 1]})")),
      R"(scene.json: shapes[0].from: expected [x, y], got )"
      R"("0123456789012345678901234567890123456789...")");
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "line", "from": [[[[1]]], 2, 3, 4, 5, 6], "to": [1, 1]})")),
      R"(scene.json: shapes[0].from: expected [x, y], got [[[...]], 2, 3, 4, ...])");
}

TEST(SceneParse, CanvasSizeRange) {
  EXPECT_EQ(error_of(with_canvas(R"({"width": 0, "height": 10})")),
            "scene.json: canvas.width: 0 is out of range (1..16384)");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 10, "height": -3})")),
            "scene.json: canvas.height: -3 is out of range (1..16384)");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 16385, "height": 10})")),
            "scene.json: canvas.width: 16385 is out of range (1..16384)");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 18446744073709551615, "height": 10})")),
            "scene.json: canvas.width: 18446744073709551615 is out of range (1..16384)");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 1e300, "height": 10})")),
            "scene.json: canvas.width: 1e+300 is out of range (1..16384)");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 2.5, "height": 10})")),
            "scene.json: canvas.width: expected an integer, got 2.5");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 16384, "height": 1})")), "ok");
  EXPECT_EQ(error_of(with_canvas(R"({"width": 1, "height": 16384})")), "ok");
  // Whole numbers written as reals are integers (JSON does not tell them apart).
  EXPECT_EQ(parse_ok(with_canvas(R"({"width": 64.0, "height": 1e2})")).canvas,
            (Canvas{64, 100, kDefaultBackground}));
}

TEST(SceneParse, HugeCanvasIsRefusedBeforeAllocation) {
  // Parsing refuses it; rendering a hand-built scene of that size refuses it too, without
  // trying to allocate 4 TB.
  EXPECT_EQ(error_of(with_canvas(R"({"width": 1000000, "height": 1000000})")),
            "scene.json: canvas.width: 1000000 is out of range (1..16384)");
  Scene scene;
  scene.canvas = {1000000, 1000000, kDefaultBackground};
  auto image = render_scene(scene);
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.error().message.rfind("canvas: ", 0), 0u) << image.error().message;
}

TEST(SceneParse, NonFiniteNumbers) {
  // JSON has no NaN or infinity literals; numbers beyond a double's range are what overflow.
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [1e999, 0], [0, 5]]})")),
      "scene.json: shapes[0].points[1][0]: the number 1e999 is too large (beyond the range of "
      "a double)");
  EXPECT_EQ(error_of(with_canvas(R"({"width": -1e400, "height": 10})")),
            "scene.json: canvas.width: the number -1e400 is too large (beyond the range of a "
            "double)");
  EXPECT_EQ(error_of(R"({"canvas": {"width": 10, "height": 10}, "shapes": [], "x": 1e999})"),
            "scene.json: x: the number 1e999 is too large (beyond the range of a double)");
  // Tiny numbers underflow to zero or a subnormal, which are finite and fine.
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [1e-999, 0], [0, 5]]})")),
      "ok");
}

TEST(SceneParse, InvalidJsonReportsLineAndColumn) {
  EXPECT_EQ(error_of(""), "scene.json: empty input: expected a JSON scene object");
  EXPECT_EQ(error_of(" \n\t"), "scene.json: empty input: expected a JSON scene object");
  const std::string truncated = error_of("{\"canvas\": {\"width\": 10,\n \"height\": 10},\n \"sha");
  EXPECT_EQ(truncated.rfind("scene.json: line 3, column 6: invalid JSON: ", 0), 0u) << truncated;
  const std::string missing_brace = error_of(R"({"canvas": {"width": 10, "height": 10})");
  EXPECT_EQ(missing_brace.rfind("scene.json: line 1, column 39: invalid JSON: ", 0), 0u)
      << missing_brace;
  const std::string trailing = error_of(with_canvas(R"({"width": 1, "height": 1})") + " x");
  EXPECT_NE(trailing.find("invalid JSON"), std::string::npos) << trailing;
  // Comments are not JSON.
  const std::string comment = error_of("// scene\n" + with_canvas(R"({"width": 1, "height": 1})"));
  EXPECT_EQ(comment.rfind("scene.json: line 1, column ", 0), 0u) << comment;
  // The message stays on one line even for control characters in the input.
  const std::string control = error_of("{\"canvas\n\": 1}");
  EXPECT_EQ(control.find('\n'), std::string::npos) << control;
}

TEST(SceneParse, DeepNestingIsAnErrorNotACrash) {
  const std::string deep(200000, '[');
  EXPECT_NE(error_of(deep).find("invalid JSON"), std::string::npos);
  const std::string closed = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(error_of(closed),
            "scene.json: expected a scene object with \"canvas\" and "
            "\"shapes\", got [[[...]]]");
}

TEST(SceneParse, OddKeysInPathsStayOnOneLine) {
  // Found by the fuzzer: a duplicate key inside a member whose key holds a newline.
  auto r = parse_scene(R"({"c\nvas": {"width": 9, "width": 9}})", "scene.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, R"(scene.json: ["c\nvas"]: duplicate key "width")");
}

TEST(SceneParse, DuplicateKeys) {
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1, 1],
                                     "color": "#ffffff", "color": "#000000"})")),
            R"(scene.json: shapes[0]: duplicate key "color")");
  EXPECT_EQ(error_of(R"({"canvas": {"width": 1, "height": 1, "width": 2}})"),
            R"(scene.json: canvas: duplicate key "width")");
  EXPECT_EQ(error_of(R"({"canvas": {"width": 1, "height": 1}, "canvas": {}})"),
            R"(scene.json: duplicate key "canvas")");
}

TEST(SceneParse, Colors) {
  auto color_of = [](std::string_view color) -> std::string {
    auto scene =
        parse_scene(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1, 1], "color": )" +
                                std::string(color) + "}"),
                    "scene.json");
    if (!scene) return scene.error().message;
    const Rgba8 c = std::get<LineShape>(scene->shapes[0]).color;
    return std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," +
           std::to_string(c.a);
  };
  EXPECT_EQ(color_of(R"("#ff8000")"), "255,128,0,255");
  EXPECT_EQ(color_of(R"("#FFaa0B")"), "255,170,11,255");
  EXPECT_EQ(color_of(R"("#11223344")"), "17,34,51,68");
  EXPECT_EQ(color_of("[1, 2, 3]"), "1,2,3,255");
  EXPECT_EQ(color_of("[1, 2, 3, 0]"), "1,2,3,0");
  EXPECT_EQ(color_of("[255, 255, 255.0, 255]"), "255,255,255,255");

  const std::string forms =
      R"(expected a colour "#rrggbb", "#rrggbbaa", [r, g, b] or [r, g, b, a], got )";
  EXPECT_EQ(color_of(R"("#12345")"), "scene.json: shapes[0].color: " + forms + R"("#12345")");
  EXPECT_EQ(color_of(R"("#1234567")"), "scene.json: shapes[0].color: " + forms + R"("#1234567")");
  EXPECT_EQ(color_of(R"("#gg0000")"), "scene.json: shapes[0].color: " + forms + R"("#gg0000")");
  EXPECT_EQ(color_of(R"("ff0000")"), "scene.json: shapes[0].color: " + forms + R"("ff0000")");
  EXPECT_EQ(color_of(R"("red")"), "scene.json: shapes[0].color: " + forms + R"("red")");
  EXPECT_EQ(color_of("[1, 2]"), "scene.json: shapes[0].color: " + forms + "[1, 2]");
  EXPECT_EQ(color_of("[1, 2, 3, 4, 5]"),
            "scene.json: shapes[0].color: " + forms + "[1, 2, 3, 4, ...]");
  EXPECT_EQ(color_of("true"), "scene.json: shapes[0].color: " + forms + "true");
  EXPECT_EQ(color_of("[1, 2, 256]"),
            "scene.json: shapes[0].color[2]: 256 is out of range (0..255)");
  EXPECT_EQ(color_of("[-1, 2, 3]"), "scene.json: shapes[0].color[0]: -1 is out of range (0..255)");
  EXPECT_EQ(color_of("[1, 2.5, 3]"),
            "scene.json: shapes[0].color[1]: expected an integer, got 2.5");
  EXPECT_EQ(color_of(R"([1, 2, "3"])"),
            R"(scene.json: shapes[0].color[2]: expected an integer, got "3")");

  EXPECT_EQ(error_of(with_canvas(R"({"width": 1, "height": 1, "background": "black"})")),
            "scene.json: canvas.background: " + forms + R"("black")");
}

TEST(SceneParse, LineCoordinates) {
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0.5, 0], "to": [1, 1]})")),
            "scene.json: shapes[0].from[0]: expected an integer, got 0.5");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1, -2.25]})")),
            "scene.json: shapes[0].to[1]: expected an integer, got -2.25");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polyline", "points": [[0, 0], [1, 1e-3]]})")),
            "scene.json: shapes[0].points[1][1]: expected an integer, got 0.001");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [2147483649, 0], "to": [1, 1]})")),
            "scene.json: shapes[0].from[0]: 2147483649 is out of range "
            "(-2147483648..2147483648)");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, -2147483649], "to": [1, 1]})")),
            "scene.json: shapes[0].from[1]: -2147483649 is out of range "
            "(-2147483648..2147483648)");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1e10, 1]})")),
            "scene.json: shapes[0].to[0]: 10000000000.0 is out of range "
            "(-2147483648..2147483648)");
  // The bounds themselves are valid, and whole reals are integers.
  const Scene scene = parse_ok(
      with_shapes(R"({"type": "line", "from": [-2147483648, 2147483648], "to": [3.0, 4e0]})"));
  const auto& line = std::get<LineShape>(scene.shapes.at(0));
  EXPECT_EQ(line.from, (Point2i{-2147483648LL, 2147483648LL}));
  EXPECT_EQ(line.to, (Point2i{3, 4}));
}

TEST(SceneParse, PointCounts) {
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [5, 0]]})")),
            "scene.json: shapes[0].points: a polygon needs at least 3 points, got 2");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polygon", "points": []})")),
            "scene.json: shapes[0].points: a polygon needs at least 3 points, got 0");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polyline", "points": []})")),
            "scene.json: shapes[0].points: a polyline needs at least 1 point, got none");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "polyline", "points": [[3, 4]]})")), "ok");
}

TEST(SceneParse, ShapeTypes) {
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "poligon", "points": []})")),
      R"(scene.json: shapes[0].type: unknown shape type "poligon" (did you mean "polygon"?))");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "Line"})")),
            R"(scene.json: shapes[0].type: unknown shape type "Line" (did you mean "line"?))");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "circle"})")),
            R"(scene.json: shapes[0].type: unknown shape type "circle" (expected "line", )"
            R"("polyline", "polygon", "flood_fill", "boundary_fill", "dither", )"
            R"("chromaticity_diagram", "ifs", "scene3d", "clip", or "group"))");
  EXPECT_EQ(error_of(with_shapes(R"({"type": "ifs", "preset": "fern"})")), "ok");
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "flood-fill"})")),
      R"(scene.json: shapes[0].type: unknown shape type "flood-fill" (did you mean "flood_fill"?))");
}

TEST(SceneParse, AlgorithmsAndRules) {
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "line", "from": [0, 0], "to": [1, 1],
                                     "algorithm": "mid-point"})")),
      R"(scene.json: shapes[0].algorithm: unknown line algorithm "mid-point" (did you mean "midpoint"?))");
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "polyline", "points": [[0, 0]],
                                     "algorithm": "bresenham"})")),
      R"(scene.json: shapes[0].algorithm: unknown line algorithm "bresenham" (expected "midpoint" or "dda"))");
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [5, 0], [0, 5]],
                                     "fill_rule": "evenodd"})")),
      R"(scene.json: shapes[0].fill_rule: unknown fill rule "evenodd" (did you mean "even-odd"?))");
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [5, 0], [0, 5]],
                                     "fill_rule": "winding"})")),
      R"(scene.json: shapes[0].fill_rule: unknown fill rule "winding" (expected "even-odd" or "nonzero"))");
  EXPECT_EQ(
      error_of(with_shapes(R"({"type": "polygon", "points": [[0, 0], [5, 0], [0, 5]],
                                     "algorithm": "halfspace"})")),
      R"(scene.json: shapes[0].algorithm: unknown polygon algorithm "halfspace" (did you mean "half-space"?))");
}

TEST(SceneParse, SourceNameStartsEveryMessage) {
  auto scene = parse_scene("{}", "<stdin>");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message, R"(<stdin>: missing key "canvas")");
}

TEST(SceneParse, Defaults) {
  const Scene scene = parse_ok(with_shapes(R"(
      {"type": "line", "from": [0, 0], "to": [3, 1]},
      {"type": "polyline", "points": [[0, 0], [2, 2]]},
      {"type": "polygon", "points": [[0, 0], [4, 0], [0, 4]]})"));
  EXPECT_EQ(scene.canvas.background, (Rgba8{0, 0, 0, 255}));
  ASSERT_EQ(scene.shapes.size(), 3u);
  EXPECT_EQ(std::get<LineShape>(scene.shapes[0]),
            (LineShape{{0, 0}, {3, 1}, {255, 255, 255, 255}, LineAlgorithm::midpoint}));
  const auto& polyline = std::get<PolylineShape>(scene.shapes[1]);
  EXPECT_FALSE(polyline.closed);
  EXPECT_EQ(polyline.color, (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(polyline.algorithm, LineAlgorithm::midpoint);
  const auto& polygon = std::get<PolygonShape>(scene.shapes[2]);
  EXPECT_EQ(polygon.color, (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(polygon.fill_rule, FillRule::even_odd);
  EXPECT_EQ(polygon.algorithm, PolygonAlgorithm::scanline);
  // "shapes" may be left out: the canvas alone.
  EXPECT_TRUE(parse_ok(R"({"canvas": {"width": 3, "height": 2}})").shapes.empty());
}

TEST(SceneParse, AllKeys) {
  const Scene scene = parse_ok(R"({
    "canvas": {"width": 32, "height": 16, "background": "#102030"},
    "shapes": [
      {"type": "line", "from": [-5, 2], "to": [40, 9], "color": [1, 2, 3, 4], "algorithm": "dda"},
      {"type": "polyline", "points": [[0, 0], [5, 5], [9, 0]], "closed": true,
       "color": "#abcdef", "algorithm": "midpoint"},
      {"type": "polygon", "points": [[0.5, 0.25], [10, 0], [5, 7.75]], "color": "#ff000080",
       "fill_rule": "nonzero", "algorithm": "scanline"}
    ]})");
  EXPECT_EQ(scene.canvas, (Canvas{32, 16, {16, 32, 48, 255}}));
  EXPECT_EQ(std::get<LineShape>(scene.shapes.at(0)),
            (LineShape{{-5, 2}, {40, 9}, {1, 2, 3, 4}, LineAlgorithm::dda}));
  EXPECT_EQ(std::get<PolylineShape>(scene.shapes.at(1)),
            (PolylineShape{
                {{0, 0}, {5, 5}, {9, 0}}, true, {171, 205, 239, 255}, LineAlgorithm::midpoint}));
  EXPECT_EQ(std::get<PolygonShape>(scene.shapes.at(2)),
            (PolygonShape{{{0.5, 0.25}, {10, 0}, {5, 7.75}},
                          {255, 0, 0, 128},
                          FillRule::nonzero,
                          PolygonAlgorithm::scanline}));
}

TEST(SceneParse, InvalidUtf8IsAnError) {
  const std::string bad = with_shapes("{\"type\": \"li\xff\"}");
  const std::string message = error_of(bad);
  EXPECT_EQ(message.rfind("scene.json: line 1, column ", 0), 0u) << message;
}

}  // namespace
}  // namespace rastrum::scene

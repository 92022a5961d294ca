// Chapter "transformations in 2D": a letter F under each transformation of the notes, one
// panel each, the original outline in grey, the fixed point or line of the map marked.
// Prints what classify() says about each map. Writes transformations.png, or the path given
// as the first argument.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/geometry/transform2d.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"

using namespace rastrum;
namespace g = rastrum::geometry;

namespace {

constexpr int kPanel = 200;
// Where the letter's own origin sits inside a panel.
constexpr Vec2d kLetterOrigin{70, 50};

// An F: asymmetric in both directions, so reflections and rotations show.
const std::vector<Point2d> kLetter{{0, 0},   {16, 0},  {16, 32}, {40, 32}, {40, 46},
                                   {16, 46}, {16, 64}, {48, 64}, {48, 80}, {0, 80}};

struct Panel {
  const char* name;
  Mat3 map;
  std::vector<Point2d> marks;                  // fixed points, drawn as dots
  std::vector<std::array<Point2d, 2>> guides;  // lines and vectors of the map
};

Point2i rounded(Point2d p) {
  return {std::int64_t(std::floor(p.x + 0.5)), std::int64_t(std::floor(p.y + 0.5))};
}

bool draw_panel(Image& image, const Panel& panel, int column, int row) {
  // Panel (0, 0) is the top left; image rows run bottom to top.
  const Mat3 to_image =
      g::translation({column * kPanel + kLetterOrigin.x, (2 - row) * kPanel + kLetterOrigin.y});
  const Mat3 placed = to_image * panel.map;
  std::vector<Point2d> shape;
  std::vector<Point2i> outline, original;
  for (Point2d p : kLetter) {
    shape.push_back(g::apply(placed, p));
    outline.push_back(rounded(shape.back()));
    original.push_back(rounded(g::apply(to_image, p)));
  }
  if (!raster::fill_polygon(image, shape, {46, 150, 200, 255})) return false;
  if (!raster::draw_polyline(image, outline, true, {170, 230, 255, 255})) return false;
  if (!raster::draw_polyline(image, original, true, {120, 120, 130, 255})) return false;
  for (const auto& guide : panel.guides) {
    if (!raster::draw_line(image, rounded(g::apply(to_image, guide[0])),
                           rounded(g::apply(to_image, guide[1])), {240, 180, 60, 255}))
      return false;
  }
  for (Point2d mark : panel.marks) {
    const Point2d centre = g::apply(to_image, mark);
    const std::array<Point2d, 4> dot{{{centre.x - 3, centre.y - 3},
                                      {centre.x + 3, centre.y - 3},
                                      {centre.x + 3, centre.y + 3},
                                      {centre.x - 3, centre.y + 3}}};
    if (!raster::fill_polygon(image, dot, {250, 90, 80, 255})) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "transformations.png";
  const Point2d centre{24, 40};
  auto along = g::scaling_along({1, 1}, 1.6, centre);
  auto sheared = g::shear({1, 0}, 0.6, {0, 0});
  auto mirrored = g::reflection({56, -30}, {66, 110});
  const std::array<Point2d, 3> from{{{0, 0}, {48, 0}, {0, 80}}};
  const std::array<Point2d, 3> to{{{-30, 10}, {40, 40}, {0, 100}}};
  auto mapped = g::affine_from_points(from, to);
  if (!along || !sheared || !mirrored || !mapped) return 1;

  const std::vector<Panel> panels{
      {"original", Mat3::identity(), {}, {}},
      {"translate [40, 30]", g::translation({40, 30}), {}, {{{{0, 0}, {40, 30}}}}},
      {"rotate 60 about (24, 40)", g::rotation(60, centre), {centre}, {}},
      {"scale 1.4 about (0, 0)", g::scaling({1.4, 1.4}), {{0, 0}}, {}},
      {"scale_along (1, 1) by 1.6", *along, {centre}, {{{{-6, 10}, {54, 70}}}}},
      {"shear along (1, 0) by 0.6", *sheared, {{0, 0}}, {{{{-40, 0}, {110, 0}}}}},
      {"reflect in a line", *mirrored, {}, {{{{56, -30}, {66, 110}}}}},
      {"matrix [0.8, 0.5, 10, -0.3, 0.9, 20]", Mat3::affine(0.8, 0.5, 10, -0.3, 0.9, 20), {}, {}},
      {"map three points to three points",
       *mapped,
       {to.begin(), to.end()},
       {{{from[0], to[0]}}, {{from[1], to[1]}}, {{from[2], to[2]}}}},
  };

  auto image = Image::create(3 * kPanel, 3 * kPanel, {16, 20, 30, 255});
  if (!image) return 1;
  // Panel borders.
  for (int k = 1; k < 3; ++k) {
    const Rgba8 border{50, 56, 70, 255};
    if (!raster::draw_line(*image, {k * kPanel, 0}, {k * kPanel, 3 * kPanel - 1}, border) ||
        !raster::draw_line(*image, {0, k * kPanel}, {3 * kPanel - 1, k * kPanel}, border))
      return 1;
  }
  std::printf("%-38s %9s %5s %10s %9s %10s\n", "map", "det", "rigid", "similarity", "conformal",
              "area-kept");
  for (std::size_t k = 0; k < panels.size(); ++k) {
    if (!draw_panel(*image, panels[k], int(k % 3), int(k / 3))) return 1;
    const g::AffineClass kind = g::classify(panels[k].map);
    std::printf("%-38s %9.4f %5s %10s %9s %10s\n", panels[k].name, kind.determinant,
                kind.rigid ? "yes" : "no", kind.similarity ? "yes" : "no",
                kind.conformal ? "yes" : "no", kind.area_preserving ? "yes" : "no");
  }
  return io::write_png(*image, path) ? 0 : 1;
}

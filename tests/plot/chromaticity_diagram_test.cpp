// The chromaticity diagram: size, the white point mark, the fill against the exact
// horseshoe test pixel by pixel, the background outside, gamut outlines, the fill colour.
#include "rastrum/plot/chromaticity_diagram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rastrum/color/cie.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::plot;

double segment_distance(Point2d a, Point2d b, Point2d p) {
  const Vec2d u = b - a;
  const double len2 = dot(u, u);
  const double t = len2 > 0 ? std::clamp(dot(p - a, u) / len2, 0.0, 1.0) : 0.0;
  const Point2d q = a + t * u;
  return std::hypot(p.x - q.x, p.y - q.y);
}

double boundary_distance(Point2d p) {
  const auto v = color::horseshoe_boundary();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < v.size(); ++k)
    best = std::min(best, segment_distance(v[k], v[(k + 1) % v.size()], p));
  return best;
}

Point2i nearest_pixel(const DiagramFrame& f, Point2d xy) {
  const Point2d p = f.to_pixel(xy);
  return {std::lround(p.x), std::lround(p.y)};
}

TEST(ChromaticityDiagram, DefaultSizeAndWhitePoint) {
  auto image = chromaticity_diagram();
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width(), 800);
  EXPECT_EQ(image->height(), 900);
  const DiagramFrame f = *diagram_frame(800, 900);
  const Point2i w = nearest_pixel(f, color::kD65White);
  EXPECT_EQ(image->at(int(w.x), int(w.y)), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(image->at(int(w.x) + 2, int(w.y)), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(image->at(int(w.x) + 5, int(w.y)), (Rgba8{0, 0, 0, 255}));
  // Inside: a green, away from grid lines; outside: the background.
  const Point2i g = nearest_pixel(f, {0.15, 0.65});
  EXPECT_EQ(image->at(int(g.x), int(g.y)), displayable_colour(f.to_xy(int(g.x), int(g.y))));
  const Point2i o = nearest_pixel(f, {0.65, 0.65});
  EXPECT_EQ(image->at(int(o.x), int(o.y)), kDiagramBackground);
  EXPECT_EQ(image->at(0, 0), kDiagramBackground);
  EXPECT_EQ(image->at(799, 899), kDiagramBackground);
}

// Every pixel away from the overlays (grid, outline, ticks, white mark) is the fill colour
// exactly where the reference test says inside, and background elsewhere.
TEST(ChromaticityDiagram, FillMatchesTheExactHorseshoeTest) {
  const int width = 220, height = 250;
  auto image = chromaticity_diagram({width, height, {}, color::kD65White});
  ASSERT_TRUE(image.ok());
  const DiagramFrame f = *diagram_frame(width, height);
  const double margin = 18 / f.scale, grid_margin = 1.5 / f.scale;
  int inside = 0, outside = 0;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const Point2d xy = f.to_xy(i, j);
      const double gx = std::fabs(xy.x * 10 - std::round(xy.x * 10)) / 10;
      const double gy = std::fabs(xy.y * 10 - std::round(xy.y * 10)) / 10;
      const bool in_grid_box = xy.x > -grid_margin && xy.x < 0.8 + grid_margin &&
                               xy.y > -grid_margin && xy.y < 0.9 + grid_margin;
      if (in_grid_box && (gx < grid_margin || gy < grid_margin)) continue;
      if (boundary_distance(xy) < margin) continue;
      if (std::hypot(xy.x - color::kWhiteX, xy.y - color::kWhiteY) < margin) continue;
      if (color::inside_horseshoe(xy)) {
        ++inside;
        EXPECT_EQ(image->at(i, j), displayable_colour(xy)) << i << "," << j;
      } else {
        ++outside;
        EXPECT_EQ(image->at(i, j), kDiagramBackground) << i << "," << j;
      }
    }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 5000);
}

TEST(ChromaticityDiagram, GamutOutlinesAreDrawn) {
  DiagramOptions options;
  options.gamuts = {color::srgb_gamut(), color::rec2020_gamut()};
  auto image = chromaticity_diagram(options);
  ASSERT_TRUE(image.ok());
  auto plain = chromaticity_diagram();
  const DiagramFrame f = *diagram_frame(800, 900);
  const color::Gamut& s = color::srgb_gamut();
  const Point2i mid = nearest_pixel(f, {(s.red.x + s.blue.x) / 2, (s.red.y + s.blue.y) / 2});
  int outline = 0;
  for (int dj = -2; dj <= 2; ++dj)
    outline += image->at(int(mid.x), int(mid.y) + dj) == gamut_outline_colour(0);
  EXPECT_GE(outline, 2);
  EXPECT_NE(*image, *plain);
  EXPECT_NE(gamut_outline_colour(0), gamut_outline_colour(1));
}

TEST(ChromaticityDiagram, DisplayableColour) {
  EXPECT_EQ(displayable_colour(color::kD65White), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(displayable_colour({0.64, 0.33}), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(displayable_colour({0.30, 0.60}), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(displayable_colour({0.3, 0.0}), (Rgba8{0, 0, 0, 255}));
  for (double x = 0.01; x < 0.75; x += 0.05)
    for (double y = 0.01; y < 0.85; y += 0.05) {
      const Rgba8 c = displayable_colour({x, y});
      if (color::inside_horseshoe({x, y})) {
        EXPECT_EQ(std::max({c.r, c.g, c.b}), 255);
      }
    }
}

TEST(ChromaticityDiagram, RejectsBadOptions) {
  EXPECT_FALSE(diagram_frame(0, 10).ok());
  EXPECT_FALSE(diagram_frame(10, kMaxImageSide + 1).ok());
  EXPECT_FALSE(chromaticity_diagram({10, 0, {}, color::kD65White}).ok());
  EXPECT_FALSE(chromaticity_diagram({10, 10, {}, {std::nan(""), 0.3}}).ok());
  color::Gamut bad = color::srgb_gamut();
  bad.red.x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(chromaticity_diagram({10, 10, {bad}, color::kD65White}).ok());
  EXPECT_TRUE(chromaticity_diagram({1, 1, {}, color::kD65White}).ok());
}

}  // namespace

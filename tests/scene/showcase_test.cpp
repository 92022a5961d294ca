// The showcase poster: it renders, its panels stay in their areas, it exercises every
// capability the scene module has, and the tiling panel really has no gaps or overlaps.
#include <gtest/gtest.h>

#include <map>
#include <type_traits>
#include <variant>

#include "rastrum/scene/showcase.hpp"

namespace rastrum::scene {
namespace {

TEST(SceneShowcase, Renders) {
  const Scene scene = showcase_scene();
  EXPECT_EQ(scene.canvas.width, kShowcaseWidth);
  EXPECT_EQ(scene.canvas.height, kShowcaseHeight);
  auto image = render_scene(scene);
  ASSERT_TRUE(image.ok()) << image.error().message;
  auto again = render_scene(showcase_scene());
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*image, *again);
}

TEST(SceneShowcase, PanelsDoNotOverlapAndStayInside) {
  const auto panels = showcase_panels();
  ASSERT_GE(panels.size(), 4u);
  const PixelRect poster{0, 0, kShowcaseWidth - 1, kShowcaseHeight - 1};
  for (std::size_t a = 0; a < panels.size(); ++a) {
    EXPECT_FALSE(panels[a].area.empty()) << panels[a].name;
    EXPECT_TRUE(poster.contains(panels[a].area.xmin, panels[a].area.ymin) &&
                poster.contains(panels[a].area.xmax, panels[a].area.ymax))
        << panels[a].name;
    for (std::size_t b = a + 1; b < panels.size(); ++b) {
      const PixelRect &p = panels[a].area, &q = panels[b].area;
      const bool disjoint =
          p.xmax < q.xmin || q.xmax < p.xmin || p.ymax < q.ymin || q.ymax < p.ymin;
      EXPECT_TRUE(disjoint) << panels[a].name << " / " << panels[b].name;
    }
  }
}

TEST(SceneShowcase, EachPanelDrawsOnlyInsideItsArea) {
  for (const ShowcasePanel& panel : showcase_panels()) {
    Scene scene;
    scene.canvas = {kShowcaseWidth, kShowcaseHeight, {0, 0, 0, 0}};
    panel.build(scene.shapes, panel.area);
    EXPECT_FALSE(scene.shapes.empty()) << panel.name;
    auto image = render_scene(scene);
    ASSERT_TRUE(image.ok()) << image.error().message;
    std::size_t outside = 0, inside = 0;
    for (int j = 0; j < image->height(); ++j)
      for (int i = 0; i < image->width(); ++i) {
        if (image->at(i, j) == Rgba8{0, 0, 0, 0}) continue;
        (panel.area.contains(i, j) ? inside : outside) += 1;
      }
    EXPECT_EQ(outside, 0u) << panel.name;
    EXPECT_GT(inside, 1000u) << panel.name;
  }
}

TEST(SceneShowcase, UsesEveryShapeAlgorithmAndRule) {
  std::map<std::string, int> used;
  // Walks the shape tree with an explicit list: clips and groups hold shapes.
  std::vector<const Shape*> pending;
  const Scene scene = showcase_scene();
  for (const Shape& shape : scene.shapes)
    pending.push_back(&shape);
  while (!pending.empty()) {
    const Shape* shape = pending.back();
    pending.pop_back();
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, LineShape>) {
            used[s.algorithm == LineAlgorithm::dda ? "line dda" : "line midpoint"]++;
          } else if constexpr (std::is_same_v<T, PolylineShape>) {
            used[s.closed ? "polyline closed" : "polyline open"]++;
          } else if constexpr (std::is_same_v<T, PolygonShape>) {
            used[s.fill_rule == FillRule::even_odd ? "polygon even-odd" : "polygon nonzero"]++;
            used[s.algorithm == PolygonAlgorithm::scanline ? "polygon scanline"
                                                           : "polygon half-space"]++;
            if (s.color.a != 255) used["polygon translucent"]++;
          } else if constexpr (std::is_same_v<T, FloodFillShape>) {
            used[s.connectivity == raster::Connectivity::four ? "flood 4" : "flood 8"]++;
          } else if constexpr (std::is_same_v<T, BoundaryFillShape>) {
            used[s.connectivity == raster::Connectivity::four ? "boundary 4" : "boundary 8"]++;
          } else if constexpr (std::is_same_v<T, IfsShape>) {
            used[s.deterministic ? "ifs deterministic" : "ifs chaos"]++;
          } else if constexpr (std::is_same_v<T, ChromaticityDiagramShape>) {
            used["chromaticity diagram"]++;
          } else if constexpr (std::is_same_v<T, DitherShape>) {
            used["dither " + std::string(halftone::method_name(s.spec.method))]++;
          } else if constexpr (std::is_same_v<T, Scene3dShape>) {
            used["scene3d"]++;
          } else if constexpr (std::is_same_v<T, ClipShape>) {
            used[s.polygon_algorithm == PolygonClipAlgorithm::sutherland_hodgman
                     ? "clip sutherland-hodgman"
                     : "clip weiler-atherton"]++;
            used[s.line_algorithm == raster::LineClipper::cohen_sutherland ? "clip cohen-sutherland"
                                                                           : "clip liang-barsky"]++;
            for (const Shape& child : s.shapes)
              pending.push_back(&child);
          } else {
            used["group"]++;
            for (const Shape& child : s.shapes)
              pending.push_back(&child);
          }
        },
        *shape);
  }
  for (const char* what : {"line dda",
                           "line midpoint",
                           "polyline closed",
                           "polygon even-odd",
                           "polygon nonzero",
                           "polygon translucent",
                           "polygon scanline",
                           "polygon half-space",
                           "flood 4",
                           "flood 8",
                           "boundary 4",
                           "boundary 8",
                           "clip sutherland-hodgman",
                           "clip weiler-atherton",
                           "clip cohen-sutherland",
                           "clip liang-barsky",
                           "group",
                           "dither threshold",
                           "dither halftone",
                           "dither ordered",
                           "dither random",
                           "dither blue-noise",
                           "dither floyd-steinberg",
                           "dither jarvis-judice-ninke",
                           "chromaticity diagram",
                           "ifs chaos",
                           "ifs deterministic"})
    EXPECT_GT(used[what], 0) << what;
}

// The tiling panel draws a square of triangles in white at 50% alpha: a pixel filled twice
// would come out brighter and a gap would show the card, so the square must be one colour.
TEST(SceneShowcase, TranslucentTilingIsOneFlatColour) {
  const ShowcasePanel* tiling = nullptr;
  for (const ShowcasePanel& panel : showcase_panels())
    if (panel.name.find("tiling") != std::string_view::npos) tiling = &panel;
  ASSERT_NE(tiling, nullptr);
  auto image = render_scene(showcase_scene());
  ASSERT_TRUE(image.ok());
  const PixelRect& a = tiling->area;
  // The card is the commonest colour of the panel; the square is white at 50% over it.
  std::map<std::uint32_t, std::size_t> counts;
  auto key = [](Rgba8 c) { return std::uint32_t(c.r) << 24 | c.g << 16 | c.b << 8 | c.a; };
  Rgba8 card{};
  std::size_t best = 0;
  for (auto j = a.ymin; j <= a.ymax; ++j)
    for (auto i = a.xmin; i <= a.xmax; ++i) {
      const Rgba8 c = image->at(int(i), int(j));
      if (++counts[key(c)] > best) best = counts[key(c)], card = c;
    }
  const Rgba8 grey = blend_over({255, 255, 255, 128}, card);
  PixelRect box{a.xmax, a.ymax, a.xmin, a.ymin};
  for (auto j = a.ymin; j <= a.ymax; ++j)
    for (auto i = a.xmin; i <= a.xmax; ++i)
      if (image->at(int(i), int(j)) == grey) {
        box.xmin = std::min(box.xmin, i), box.xmax = std::max(box.xmax, i);
        box.ymin = std::min(box.ymin, j), box.ymax = std::max(box.ymax, j);
      }
  ASSERT_GT(box.xmax - box.xmin, 100);
  ASSERT_GT(box.ymax - box.ymin, 100);
  std::size_t other = 0;
  for (auto j = box.ymin; j <= box.ymax; ++j)
    for (auto i = box.xmin; i <= box.xmax; ++i)
      other += image->at(int(i), int(j)) != grey;
  EXPECT_EQ(other, 0u);
}

// The OpenGL panel: the whole poster is the scene's picture except inside that panel's
// cells, where three GL programs drew; each cell holds a picture, the same every time.
TEST(SceneShowcase, OpenGlPanelDrawsItsProgramsOverItsCard) {
  const ShowcasePanel& gl = showcase_panels().back();
  ASSERT_NE(gl.name.find("OpenGL"), std::string_view::npos);
  auto scene_only = render_scene(showcase_scene());
  auto poster = render_showcase();
  ASSERT_TRUE(scene_only.ok() && poster.ok()) << poster.error().message;
  auto again = render_showcase();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*poster, *again);
  std::size_t changed_outside = 0;
  // Changed pixels per third of the panel (one cell each).
  std::size_t changed[3] = {0, 0, 0};
  std::size_t outline = 0;  // the torus wireframe's colour
  const std::int64_t third = (gl.area.xmax - gl.area.xmin + 1) / 3;
  for (int j = 0; j < poster->height(); ++j)
    for (int i = 0; i < poster->width(); ++i) {
      const Rgba8 p = poster->at(i, j);
      if (p == Rgba8{242, 230, 153, 255}) ++outline;
      if (p == scene_only->at(i, j)) continue;
      if (!gl.area.contains(i, j)) {
        ++changed_outside;
        continue;
      }
      ++changed[std::min<std::int64_t>(2, (i - gl.area.xmin) / third)];
    }
  EXPECT_EQ(changed_outside, 0u);
  for (const std::size_t n : changed)
    EXPECT_GT(n, 20000u);  // the cells are about 300 x 270 pixels
  EXPECT_GT(outline, 500u);
}

}  // namespace
}  // namespace rastrum::scene

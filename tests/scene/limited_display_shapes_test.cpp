// The "dither" and "chromaticity_diagram" shapes: parsing with errors at their keys, and
// rendering checked against the halftone and plot modules run by hand on the same pixels.
#include <gtest/gtest.h>

#include <string>

#include "rastrum/color/cie.hpp"
#include "rastrum/halftone/method.hpp"
#include "rastrum/plot/chromaticity_diagram.hpp"
#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {
namespace {

std::string error_of(std::string_view json) {
  auto scene = parse_scene(json, "s.json");
  if (!scene) return scene.error().message;
  auto image = render_scene(*scene);
  return image ? "" : image.error().message;
}

// A horizontal grey gradient of 1-pixel-wide polygons, then the given dither shape.
std::string gradient_scene(int w, int h, const std::string& dither) {
  std::string shapes;
  for (int i = 0; i < w; ++i) {
    const int v = 255 * i / (w - 1);
    char color[16];
    std::snprintf(color, sizeof color, "[%d,%d,%d]", v, v, v);
    shapes += "{\"type\":\"polygon\",\"color\":" + std::string(color) + ",\"points\":[[" +
              std::to_string(i) + ",0],[" + std::to_string(i + 1) + ",0],[" +
              std::to_string(i + 1) + "," + std::to_string(h) + "],[" + std::to_string(i) + "," +
              std::to_string(h) + "]]},";
  }
  return "{\"canvas\":{\"width\":" + std::to_string(w) + ",\"height\":" + std::to_string(h) +
         "},\"shapes\":[" + shapes + dither + "]}";
}

Image render_json(const std::string& json) {
  auto scene = parse_scene(json, "s.json");
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  auto image = render_scene(*scene);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return std::move(*image);
}

TEST(DitherShape, ParsesEveryKey) {
  auto scene = parse_scene(
      R"({"canvas":{"width":8,"height":8},"shapes":[{"type":"dither","method":"halftone",
      "region":[1,2,7,8],"cell":3,"cell_order":"random","diffuse_cells":true,"seed":9}, {"type":
      "dither","method":"floyd-steinberg","levels":3,"serpentine":true,"linear":true},
      {"type":"dither","method":"ordered","matrix":16},{"type":"dither","method":"blue-noise",
      "noise_size":32}]})",
      "s.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const auto& a = std::get<DitherShape>(scene->shapes[0]);
  EXPECT_FALSE(a.whole_canvas);
  EXPECT_EQ(a.xmin, 1);
  EXPECT_EQ(a.ymax, 8);
  EXPECT_EQ(a.spec.method, halftone::DitherMethod::halftone);
  EXPECT_EQ(a.spec.cell, 3);
  EXPECT_EQ(a.spec.cell_order, halftone::CellOrder::random);
  EXPECT_TRUE(a.spec.diffuse_cells);
  EXPECT_EQ(a.spec.seed, 9u);
  const auto& b = std::get<DitherShape>(scene->shapes[1]);
  EXPECT_TRUE(b.whole_canvas);
  EXPECT_EQ(b.spec.levels, 3);
  EXPECT_TRUE(b.spec.serpentine);
  EXPECT_TRUE(b.spec.linear_light);
  EXPECT_EQ(std::get<DitherShape>(scene->shapes[2]).spec.matrix, 16);
  EXPECT_EQ(std::get<DitherShape>(scene->shapes[3]).spec.noise_size, 32);
}

TEST(DitherShape, ErrorsNameTheKey) {
  auto scene = [](const std::string& shape) {
    return R"({"canvas":{"width":8,"height":8},"shapes":[)" + shape + "]}";
  };
  EXPECT_EQ(error_of(scene(R"({"type":"dither"})")), "s.json: shapes[0]: missing key \"method\"");
  EXPECT_EQ(error_of(scene(R"({"type":"dither","method":"stuki"})")),
            "s.json: shapes[0].method: unknown dithering method \"stuki\" (did you mean "
            "\"stucki\"?)");
  EXPECT_NE(error_of(scene(R"({"type":"dither","method":"ordered","matrix":6})"))
                .find("shapes[0]: matrix must be a power of two"),
            std::string::npos);
  EXPECT_NE(error_of(scene(R"({"type":"dither","method":"ordered","serpentine":true})"))
                .find("shapes[0]: serpentine applies to the error-diffusion methods only"),
            std::string::npos);
  EXPECT_NE(error_of(scene(R"({"type":"dither","method":"threshold","levels":1})"))
                .find("shapes[0].levels: 1 is out of range (2..256)"),
            std::string::npos);
  EXPECT_NE(error_of(scene(R"({"type":"dither","method":"threshold","region":[5,0,1,1]})"))
                .find("shapes[0].region: expected xmin <= xmax"),
            std::string::npos);
  EXPECT_NE(error_of(scene(R"({"type":"dither","method":"halftone","cell_order":"spiral"})"))
                .find("shapes[0].cell_order: expected"),
            std::string::npos);
  EXPECT_NE(error_of(scene(R"({"type":"dither","method":"random","colour":"#fff"})"))
                .find("unknown key \"colour\""),
            std::string::npos);
}

TEST(DitherShape, WholeCanvasIsTheModulesResult) {
  const std::string plain = gradient_scene(64, 24, "");
  const Image source = render_json(plain.substr(0, plain.size() - 3) + "]}");
  for (halftone::DitherMethod m : halftone::dither_methods()) {
    const std::string name(halftone::method_name(m));
    halftone::DitherSpec spec;
    spec.method = m;
    Image expected = source;
    ASSERT_TRUE(halftone::dither(expected, spec));
    EXPECT_EQ(
        render_json(gradient_scene(64, 24, "{\"type\":\"dither\",\"method\":\"" + name + "\"}")),
        expected)
        << name;
  }
}

TEST(DitherShape, RegionAndClipWindowLimitThePixels) {
  const std::string plain = gradient_scene(50, 20, "");
  const Image source = render_json(plain.substr(0, plain.size() - 3) + "]}");
  // Region [10.5, 3, 30, 12.2]: pixels 11..29 by 3..12, dithered as an image of their own.
  const Image got = render_json(gradient_scene(
      50, 20,
      R"({"type":"clip","window":[0,0,25,40],"shapes":[{"type":"dither","method":"atkinson",
      "region":[10.5,3,30,12.2]}]})"));
  Image region = *Image::create(25 - 11, 13 - 3);
  for (int j = 0; j < region.height(); ++j)
    for (int i = 0; i < region.width(); ++i)
      region.at(i, j) = source.at(11 + i, 3 + j);
  halftone::DitherSpec spec;
  spec.method = halftone::DitherMethod::atkinson;
  ASSERT_TRUE(halftone::dither(region, spec));
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 50; ++i) {
      const bool inside = i >= 11 && i < 25 && j >= 3 && j < 13;
      const Rgba8 want = inside ? region.at(i - 11, j - 3) : source.at(i, j);
      ASSERT_EQ(got.at(i, j), want) << i << "," << j;
    }
  // An empty region leaves everything alone.
  EXPECT_EQ(render_json(gradient_scene(
                50, 20, R"({"type":"dither","method":"threshold","region":[60,0,70,5]})")),
            source);
}

TEST(ChromaticityDiagramShape, IsThePlotModulesPictureCroppedByClips) {
  plot::DiagramOptions options;
  options.width = 120;
  options.height = 130;
  options.gamuts = {*color::find_gamut("rec2020"), *color::find_gamut("srgb")};
  options.background = {1, 2, 3, 255};
  const Image expected = *plot::chromaticity_diagram(options);
  const Image got = render_json(
      R"({"canvas":{"width":200,"height":200,"background":"#ff0000"},"shapes":[{"type":"clip",
      "window":[0,0,150,100],"shapes":[{"type":"chromaticity_diagram","region":[20,10,140,140],
      "gamuts":["rec2020","srgb"],"background":[1,2,3]}]}]})");
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 200; ++i) {
      const bool inside = i >= 20 && i < 140 && j >= 10 && j < 100;
      const Rgba8 want = inside ? expected.at(i - 20, j - 10) : Rgba8{255, 0, 0, 255};
      ASSERT_EQ(got.at(i, j), want) << i << "," << j;
    }
}

TEST(ChromaticityDiagramShape, ErrorsNameTheKey) {
  auto scene = [](const std::string& shape) {
    return R"({"canvas":{"width":8,"height":8},"shapes":[)" + shape + "]}";
  };
  EXPECT_EQ(error_of(scene(R"({"type":"chromaticity_diagram"})")),
            "s.json: shapes[0]: missing key \"region\"");
  EXPECT_NE(error_of(scene(R"({"type":"chromaticity_diagram","region":[0,0,8,8]})"))
                .find("at least 16 pixels"),
            std::string::npos);
  EXPECT_NE(
      error_of(scene(R"({"type":"chromaticity_diagram","region":[0,0,80,80],"gamuts":["p3"]})"))
          .find("shapes[0].gamuts[0]: expected"),
      std::string::npos);
  EXPECT_NE(
      error_of(scene(R"({"type":"chromaticity_diagram","region":[0,0,80,80],"gamut":["srgb"]})"))
          .find("did you mean \"gamuts\""),
      std::string::npos);
  // A region far larger than the canvas would cost far more memory than the canvas.
  EXPECT_NE(error_of(scene(R"({"type":"chromaticity_diagram","region":[0,0,16000,16000]})"))
                .find("more than twice the canvas"),
            std::string::npos);
  // Drawn off the canvas: nothing to do, no error.
  EXPECT_EQ(error_of(scene(R"({"type":"chromaticity_diagram","region":[100,100,116,116]})")), "");
}

}  // namespace
}  // namespace rastrum::scene

// The "ifs" shape: parsed by the fractal module with errors placed in the scene, and drawn
// exactly as the fractal module draws the attractor on its own, for any thread count.
#include <gtest/gtest.h>

#include <string>

#include "rastrum/fractal/ifs.hpp"
#include "rastrum/fractal/render.hpp"
#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {
namespace {

std::string error_of(const std::string& shape) {
  auto scene =
      parse_scene(R"({"canvas":{"width":64,"height":64},"shapes":[)" + shape + "]}", "s.json");
  if (!scene) return scene.error().message;
  auto image = render_scene(*scene);
  return image ? "" : image.error().message;
}

Image render(const std::string& json) {
  auto scene = parse_scene(json, "s.json");
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  auto image = render_scene(*scene);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return std::move(*image);
}

// The fractal module by hand: bounds fitted to the region, drawn, put over the canvas.
Image by_hand(int w, int h, const fractal::Ifs& ifs, bool deterministic,
              std::array<double, 4> region, Rgba8 color) {
  Image out = *Image::create(w, h);
  auto fitted = *fractal::fit(*fractal::attractor_bounds(ifs), w, h, region);
  fractal::ColorOptions colors;
  colors.color = color;
  Image picture;
  if (deterministic) {
    picture = *fractal::colorize(fractal::deterministic_ifs(ifs, fitted, {})->set, colors);
  } else {
    fractal::ChaosOptions options;
    options.points = 200000;
    options.seed = 5;
    picture = *fractal::colorize(*fractal::chaos_game(ifs, fitted, options), colors);
  }
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (picture.at(i, j).a != 0) put_pixel(out.at(i, j), picture.at(i, j));
  return out;
}

TEST(IfsShape, DrawsWhatTheFractalModuleDraws) {
  const auto fern = *fractal::ifs_preset("fern");
  EXPECT_EQ(render(R"({"canvas":{"width":120,"height":100},"shapes":[{"type":"ifs",
            "preset":"fern","points":200000,"seed":5,"color":"#40ff80"}]})"),
            by_hand(120, 100, fern, false, fractal::default_region(120, 100), {64, 255, 128, 255}));
  const auto sierpinski = *fractal::ifs_preset("sierpinski");
  EXPECT_EQ(render(R"({"canvas":{"width":90,"height":80},"shapes":[{"type":"ifs",
            "preset":"sierpinski","method":"deterministic","region":[10,5,80,70]}]})"),
            by_hand(90, 80, sierpinski, true, {10, 5, 80, 70}, {255, 255, 255, 255}));
}

TEST(IfsShape, ClipWindowsNarrowTheAttractor) {
  const Image whole = render(R"({"canvas":{"width":80,"height":80},"shapes":[{"type":"ifs",
      "preset":"dragon","points":100000}]})");
  const Image clipped = render(R"({"canvas":{"width":80,"height":80},"shapes":[{"type":"clip",
      "window":[20,10,50,60],"shapes":[{"type":"ifs","preset":"dragon","points":100000}]}]})");
  for (int j = 0; j < 80; ++j)
    for (int i = 0; i < 80; ++i) {
      const bool inside = i >= 20 && i < 50 && j >= 10 && j < 60;
      const Rgba8 want = inside ? whole.at(i, j) : Rgba8{0, 0, 0, 255};
      ASSERT_EQ(clipped.at(i, j), want) << i << "," << j;
    }
}

TEST(IfsShape, ErrorsArePlacedInTheScene) {
  EXPECT_NE(error_of(R"({"type":"ifs","maps":[{"matrix":[2,0,0,0,2,0]}]})").find("shapes[0]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"ifs","maps":[{"matrix":[2,0,0,0,2,0]}]})").find("not contractive"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"ifs","preset":"fern","colour":"#fff"})").find("shapes[0]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"ifs","maps":[{"matrix":[0.5,0,0,0,0.5]}]})")
                .find("shapes[0].maps[0].matrix"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"ifs","preset":"sierpinski","condensation":[{"type":"polygon",
      "points":[[0,0],[0.1,0],[0,0.1]]}]})")
                .find("deterministic"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"type":"ifs","preset":"sierpinski","method":"deterministic",
      "condensation":[{"type":"polygon","points":[[0,0],[0.1,0],[0,0.1]]}]})"),
            "");
}

}  // namespace
}  // namespace rastrum::scene

// The method table: names round-trip, every parameter problem is refused with a message
// naming its option, and dither(spec) is exactly the function it stands for.
#include <gtest/gtest.h>

#include <string>

#include "halftone/test_images.hpp"
#include "rastrum/core/gray_image.hpp"
#include "rastrum/halftone/method.hpp"

namespace rastrum::halftone {
namespace {

TEST(DitherMethods, NamesRoundTrip) {
  EXPECT_EQ(dither_methods().size(), 11u);
  for (DitherMethod m : dither_methods()) {
    EXPECT_EQ(parse_dither_method(method_name(m)), m);
  }
  EXPECT_EQ(parse_dither_method("blue-noise"), DitherMethod::blue_noise);
  EXPECT_EQ(parse_dither_method("Floyd-Steinberg"), std::nullopt);
  EXPECT_EQ(method_kernel(DitherMethod::stucki), KernelId::stucki);
  EXPECT_EQ(method_kernel(DitherMethod::ordered), std::nullopt);
  for (CellOrder o : {CellOrder::clustered, CellOrder::dispersed, CellOrder::random})
    EXPECT_EQ(parse_cell_order(cell_order_name(o)), o);
}

TEST(DitherMethods, BadParametersNameTheirOption) {
  auto message = [](DitherSpec spec) { return check_spec(spec).message(); };
  auto spec = [](DitherMethod m) {
    DitherSpec s;
    s.method = m;
    return s;
  };
  DitherSpec s = spec(DitherMethod::threshold);
  s.levels = 1;
  EXPECT_NE(message(s).find("--levels"), std::string::npos);
  s.levels = 257;
  EXPECT_NE(message(s).find("--levels"), std::string::npos);
  s = spec(DitherMethod::ordered);
  s.serpentine = true;
  EXPECT_NE(message(s).find("--serpentine"), std::string::npos);
  s = spec(DitherMethod::random);
  s.linear_light = true;
  EXPECT_NE(message(s).find("--linear"), std::string::npos);
  for (int bad : {0, 1, 3, 12, 512}) {
    s = spec(DitherMethod::ordered);
    s.matrix = bad;
    EXPECT_NE(message(s).find("--matrix"), std::string::npos) << bad;
  }
  s = spec(DitherMethod::blue_noise);
  s.noise_size = 129;
  EXPECT_NE(message(s).find("--noise-size"), std::string::npos);
  s = spec(DitherMethod::halftone);
  s.levels = 3;
  EXPECT_NE(message(s).find("--cell"), std::string::npos);
  s.levels = 2;
  s.cell = 17;
  EXPECT_NE(message(s).find("--cell"), std::string::npos);
  s.cell = 16;
  EXPECT_TRUE(check_spec(s));
  s.diffuse_cells = true;
  EXPECT_FALSE(check_spec(s));
  s.diffuse_cells = false;
  s.cell = 6;
  s.cell_order = CellOrder::dispersed;
  EXPECT_NE(message(s).find("power of two"), std::string::npos);
  // A refused spec leaves the image alone.
  Image image = testing::colour_field(9, 7, 3);
  const Image before = image;
  EXPECT_FALSE(dither(image, s));
  EXPECT_EQ(image, before);
}

TEST(DitherMethods, SpecRunsExactlyTheNamedFunction) {
  const Image source = testing::colour_field(37, 23, 11);
  for (int levels : {2, 3, 5}) {
    for (DitherMethod m : dither_methods()) {
      DitherSpec spec;
      spec.method = m;
      spec.levels = m == DitherMethod::halftone ? 2 : levels;
      spec.seed = 7;
      spec.matrix = 4;
      spec.noise_size = 16;
      spec.cell = 3;
      Image expected = source;
      switch (m) {
        case DitherMethod::threshold:
          ASSERT_TRUE(threshold(expected, spec.levels));
          break;
        case DitherMethod::halftone:
          ASSERT_TRUE(halftone(expected, 3, CellOrder::clustered, 7));
          break;
        case DitherMethod::ordered:
          ASSERT_TRUE(ordered_dither(expected, *bayer_matrix(4), spec.levels));
          break;
        case DitherMethod::random:
          ASSERT_TRUE(random_dither(expected, 7, spec.levels));
          break;
        case DitherMethod::blue_noise:
          ASSERT_TRUE(ordered_dither(expected, *blue_noise_mask(16, 7), spec.levels));
          break;
        default: {
          DiffusionOptions options;
          options.levels = spec.levels;
          ASSERT_TRUE(error_diffuse(expected, diffusion_kernel(*method_kernel(m)), options));
        }
      }
      Image got = source;
      ASSERT_TRUE(dither(got, spec)) << method_name(m);
      EXPECT_EQ(got, expected) << method_name(m) << " levels " << levels;
    }
  }
}

TEST(DitherMethods, GreyImagesMatchTheirRgbaRoute) {
  const Image colour = testing::colour_field(29, 31, 5);
  const GrayImage grey = to_gray(colour);
  for (DitherMethod m : dither_methods()) {
    for (bool serpentine : {false, true}) {
      DitherSpec spec;
      spec.method = m;
      const bool diffusion = method_kernel(m).has_value();
      spec.serpentine = serpentine && diffusion;
      spec.linear_light = serpentine && diffusion;
      spec.levels = m == DitherMethod::halftone ? 2 : 4;
      GrayImage got = grey;
      ASSERT_TRUE(dither(got, spec)) << method_name(m);
      Image expected = to_rgba(grey);
      ASSERT_TRUE(dither(expected, spec));
      EXPECT_EQ(got, to_gray(expected)) << method_name(m);
    }
  }
}

}  // namespace
}  // namespace rastrum::halftone

// The quadric pictures through rastrum's whole GL front end (librastrum-glu.so over
// librastrum-gl.so) against Mesa's GLU over OSMesa. The two rasterizers may round an edge
// differently, so pictures are compared with the conformance corpus's measure: pixels
// that an edge shift of one pixel does not explain.
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "image_compare.hpp"
#include "mesa_pictures.hpp"
#include "render_scene.hpp"

namespace {

using glu_test::Picture;
using glu_test::QuadricCase;

// Filled and point pictures agree with Mesa's up to edge shifts (measured: none left,
// largest channel difference 1); GL leaves some pixels of line ends to the implementation,
// and rastrum's and llvmpipe's choices differ in a few (measured: 22 in all the line
// pictures together).
constexpr std::int64_t kUnexplainedFilledOrPoints = 0;
constexpr std::int64_t kUnexplainedLines = 24;

rastrum::Image to_image(const std::vector<std::uint8_t>& pixels) {
  auto image = rastrum::Image::create(glu_test::kPictureSize, glu_test::kPictureSize);
  EXPECT_TRUE(image.ok());
  for (int y = 0; y < glu_test::kPictureSize; ++y)
    for (int x = 0; x < glu_test::kPictureSize; ++x) {
      const std::uint8_t* p = &pixels[4 * (std::size_t(y) * glu_test::kPictureSize + x)];
      image->at(x, y) = rastrum::Rgba8{p[0], p[1], p[2], p[3]};
    }
  return std::move(*image);
}

TEST(GluThroughRastrumGl, QuadricPicturesAgreeWithMesaUpToEdgeShifts) {
  std::string error;
  auto context =
      glu_test::OffscreenContext::create(glu_test::kPictureSize, glu_test::kPictureSize, error);
  ASSERT_TRUE(context) << error;
  const std::vector<QuadricCase> cases = glu_test::all_mode_cases();
  const std::vector<Picture> expected = glu_test::mesa_pictures(GLU_REFERENCE_RENDER, cases);
  ASSERT_EQ(expected.size(), cases.size());
  std::int64_t unexplained_total = 0, over_8_total = 0, compared = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (cases[k].texture && !glu_test::OffscreenContext::has_textures()) continue;
    const int quadric_error = glu_test::render_case(cases[k]);
    EXPECT_EQ(quadric_error, expected[k].error) << glu_test::to_line(cases[k]);
    if (glu_test::mesa_normals_undefined(cases[k])) continue;
    const auto stats = rastrum::gl_conformance::compare_images(to_image(context->read_pixels()),
                                                               to_image(expected[k].pixels));
    ASSERT_TRUE(stats.ok());
    unexplained_total += stats->unexplained;
    over_8_total += stats->over_8;
    const bool lines = cases[k].draw_style == GLU_LINE || cases[k].draw_style == GLU_SILHOUETTE;
    ++compared;
    EXPECT_LE(stats->unexplained, lines ? kUnexplainedLines : kUnexplainedFilledOrPoints)
        << glu_test::to_line(cases[k]);
  }
  EXPECT_GT(compared, 300);
  RecordProperty("unexplained_pixels", std::to_string(unexplained_total));
  RecordProperty("pixels_over_8", std::to_string(over_8_total));
}

}  // namespace

// rastrum's GLU against Mesa's per pixel: the quadric cases drawn here through OSMesa with
// rastrum's GLU, and by the reference program with Mesa's GLU, in the same scene.
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "mesa_pictures.hpp"
#include "render_scene.hpp"

namespace {

using glu_test::differing_pixels;
using glu_test::mesa_pictures;
using glu_test::Picture;
using glu_test::QuadricCase;

// The picture context of this process; the process stops when OSMesa refuses it, since
// no picture test can run without one.
glu_test::OffscreenContext& context() {
  static std::string error;
  static auto instance =
      glu_test::OffscreenContext::create(glu_test::kPictureSize, glu_test::kPictureSize, error);
  if (!instance) {
    std::fprintf(stderr, "glu_tests: %s\n", error.c_str());
    std::abort();
  }
  return *instance;
}

Picture own_picture(const QuadricCase& q) {
  glu_test::OffscreenContext& target = context();  // made current before drawing
  Picture picture;
  picture.error = glu_test::render_case(q);
  picture.pixels = target.read_pixels();
  return picture;
}

std::size_t background_pixels(const std::vector<std::uint8_t>& pixels) {
  const std::vector<std::uint8_t> background = [] {
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    return context().read_pixels();
  }();
  return pixels.size() / 4 - differing_pixels(pixels, background);
}

TEST(GluQuadricPictures, EveryStyleNormalModeOrientationAndTextureMatchesMesaPerPixel) {
  const std::vector<QuadricCase> cases = glu_test::all_mode_cases();
  const std::vector<Picture> expected = mesa_pictures(GLU_REFERENCE_RENDER, cases);
  ASSERT_EQ(expected.size(), cases.size());
  std::size_t drawn = 0, compared = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Picture actual = own_picture(cases[k]);
    EXPECT_EQ(actual.error, expected[k].error) << glu_test::to_line(cases[k]);
    // Where Mesa's normals are undefined its lit pictures are too; the call-stream test
    // checks those cases' geometry.
    if (!glu_test::mesa_normals_undefined(cases[k])) {
      ++compared;
      EXPECT_EQ(differing_pixels(actual.pixels, expected[k].pixels), 0u)
          << glu_test::to_line(cases[k]);
    }
    if (background_pixels(actual.pixels) < actual.pixels.size() / 4) ++drawn;
  }
  // Most cases draw something (zero-size and culled ones may not).
  EXPECT_GT(drawn, cases.size() * 3 / 4);
  EXPECT_GT(compared, cases.size() * 3 / 4);
}

TEST(GluQuadricPictures, RefusedArgumentsReportInvalidValueAndDrawNothing) {
  const std::vector<QuadricCase> cases = glu_test::invalid_cases();
  const std::vector<Picture> expected = mesa_pictures(GLU_REFERENCE_RENDER, cases);
  ASSERT_EQ(expected.size(), cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Picture actual = own_picture(cases[k]);
    EXPECT_EQ(actual.error, GLU_INVALID_VALUE) << glu_test::to_line(cases[k]);
    EXPECT_EQ(expected[k].error, GLU_INVALID_VALUE) << glu_test::to_line(cases[k]);
    EXPECT_EQ(background_pixels(actual.pixels), actual.pixels.size() / 4)
        << glu_test::to_line(cases[k]);
  }
}

}  // namespace

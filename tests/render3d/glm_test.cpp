// transform3d's OpenGL and GLU matrix builders against glm, an independent implementation of
// the same formulas (right-handed, depth from -1 to 1 as in GL), element by element over
// thousands of seeded random inputs. glm stores matrices column-major: g[c][r] is row r,
// column c.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "rastrum/render3d/transform3d.hpp"
#include "support/splitmix.hpp"

namespace rastrum::render3d {
namespace {

using test_support::Rng;

constexpr int kTrials = 4000;

// max |ours - glm| over the 16 elements, relative to the larger entry (at least 1).
double relative_difference(const Mat4& ours, const glm::dmat4& g) {
  double worst = 0, scale = 1;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      worst = std::max(worst, std::abs(ours.m[r][c] - g[c][r]));
      scale = std::max({scale, std::abs(ours.m[r][c]), std::abs(g[c][r])});
    }
  return worst / scale;
}

glm::dmat4 to_glm(const Mat4& m) {
  glm::dmat4 g(0.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      g[c][r] = m.m[r][c];
  return g;
}

glm::dvec3 random_dvec3(Rng& rng, double range) {
  return {rng.uniform(-range, range), rng.uniform(-range, range), rng.uniform(-range, range)};
}

// A rigid motion followed by a positive scale: a well-conditioned invertible matrix.
Mat4 random_placement(Rng& rng) {
  for (;;) {
    const glm::dvec3 axis = random_dvec3(rng, 1);
    if (glm::length(axis) < 0.1) continue;
    const Mat4 r = gl_rotate(rng.uniform(-360, 360), axis.x, axis.y, axis.z).value();
    return gl_translate(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)) * r *
           gl_scale(rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2));
  }
}

TEST(GlmBuilders, Translate) {
  Rng rng{1};
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 t = random_dvec3(rng, 1000);
    const glm::dmat4 g = glm::translate(glm::dmat4(1.0), t);
    ASSERT_EQ(relative_difference(gl_translate(t.x, t.y, t.z), g), 0.0) << i;
  }
}

TEST(GlmBuilders, Scale) {
  Rng rng{2};
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 s = random_dvec3(rng, 100);
    const glm::dmat4 g = glm::scale(glm::dmat4(1.0), s);
    ASSERT_EQ(relative_difference(gl_scale(s.x, s.y, s.z), g), 0.0) << i;
  }
}

TEST(GlmBuilders, Rotate) {
  Rng rng{3};
  for (int i = 0; i < kTrials; ++i) {
    const double angle = rng.uniform(-720, 720);
    // Axes of any length (both normalise), including very short and long ones.
    const glm::dvec3 axis = random_dvec3(rng, 1) * std::exp2(rng.uniform(-20, 20));
    if (glm::length(axis) == 0) continue;
    const glm::dmat4 g = glm::rotate(glm::dmat4(1.0), glm::radians(angle), axis);
    const Result<Mat4> ours = gl_rotate(angle, axis.x, axis.y, axis.z);
    ASSERT_TRUE(ours.ok());
    ASSERT_LT(relative_difference(*ours, g), 1e-14) << i;
  }
}

TEST(GlmBuilders, Frustum) {
  Rng rng{4};
  for (int i = 0; i < kTrials; ++i) {
    const double l = rng.uniform(-10, 0), r = l + rng.uniform(0.01, 20);
    const double b = rng.uniform(-10, 0), t = b + rng.uniform(0.01, 20);
    const double n = rng.uniform(0.01, 10), f = n + rng.uniform(0.01, 1000);
    const Result<Mat4> ours = gl_frustum(l, r, b, t, n, f);
    ASSERT_TRUE(ours.ok());
    ASSERT_LT(relative_difference(*ours, glm::frustum(l, r, b, t, n, f)), 1e-14) << i;
  }
}

TEST(GlmBuilders, Ortho) {
  Rng rng{5};
  for (int i = 0; i < kTrials; ++i) {
    const double l = rng.uniform(-100, 100), r = l + rng.uniform(0.01, 100) * (i % 2 ? 1 : -1);
    const double b = rng.uniform(-100, 100), t = b + rng.uniform(0.01, 100);
    const double n = rng.uniform(-100, 100), f = n + rng.uniform(0.01, 100) * (i % 3 ? 1 : -1);
    const Result<Mat4> ours = gl_ortho(l, r, b, t, n, f);
    ASSERT_TRUE(ours.ok());
    ASSERT_LT(relative_difference(*ours, glm::ortho(l, r, b, t, n, f)), 1e-14) << i;
  }
}

TEST(GlmBuilders, Perspective) {
  Rng rng{6};
  for (int i = 0; i < kTrials; ++i) {
    const double fovy = rng.uniform(0.5, 179.5), aspect = rng.uniform(0.1, 10);
    const double n = rng.uniform(0.01, 10), f = n + rng.uniform(0.01, 1000);
    const Result<Mat4> ours = glu_perspective(fovy, aspect, n, f);
    ASSERT_TRUE(ours.ok());
    const glm::dmat4 g = glm::perspective(glm::radians(fovy), aspect, n, f);
    ASSERT_LT(relative_difference(*ours, g), 1e-13) << i;
  }
}

TEST(GlmBuilders, LookAt) {
  Rng rng{7};
  int done = 0;
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 eye = random_dvec3(rng, 50), center = random_dvec3(rng, 50);
    const glm::dvec3 up = random_dvec3(rng, 1);
    const glm::dvec3 forward = center - eye;
    // Keep away from up parallel to the view direction, where both are ill-defined.
    if (glm::length(forward) < 1e-3 || glm::length(up) < 0.1 ||
        glm::length(glm::cross(glm::normalize(forward), glm::normalize(up))) < 1e-3)
      continue;
    const Result<Mat4> ours =
        glu_look_at({eye.x, eye.y, eye.z}, {center.x, center.y, center.z}, {up.x, up.y, up.z});
    ASSERT_TRUE(ours.ok());
    ASSERT_LT(relative_difference(*ours, glm::lookAt(eye, center, up)), 1e-11) << i;
    ++done;
  }
  EXPECT_GT(done, kTrials * 9 / 10);
}

TEST(GlmBuilders, InverseOfPlacementsAndProjections) {
  Rng rng{8};
  for (int i = 0; i < kTrials; ++i) {
    Mat4 m = random_placement(rng);
    if (i % 2 == 1)
      m = glu_perspective(rng.uniform(10, 120), rng.uniform(0.5, 2), 1, 10).value() * m;
    const std::optional<Mat4> ours = inverse(m);
    ASSERT_TRUE(ours.has_value());
    ASSERT_LT(relative_difference(*ours, glm::inverse(to_glm(m))), 1e-12) << i;
  }
}

TEST(GlmBuilders, InverseOfGeneralMatrices) {
  Rng rng{9};
  int done = 0;
  for (int i = 0; i < kTrials; ++i) {
    Mat4 m;
    for (auto& row : m.m)
      for (double& e : row)
        e = rng.uniform(-1, 1);
    // Well enough conditioned that the two evaluations (cofactors both, in a different
    // order) agree to 1e-11 relative.
    if (std::abs(determinant(m)) < 0.05) continue;
    const std::optional<Mat4> ours = inverse(m);
    ASSERT_TRUE(ours.has_value());
    ASSERT_LT(relative_difference(*ours, glm::inverse(to_glm(m))), 1e-11) << i;
    ++done;
  }
  EXPECT_GT(done, kTrials / 2);
}

TEST(GlmBuilders, LookAtIsTheInverseOfTheCameraPlacement) {
  // The camera's world matrix C has columns s, u, -F (its axes) and the eye (its origin);
  // gluLookAt is C^-1, so the modelview of a model placed by M is C^-1 M.
  Rng rng{10};
  int done = 0;
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 eye = random_dvec3(rng, 20), center = random_dvec3(rng, 20);
    const glm::dvec3 up = random_dvec3(rng, 1);
    if (glm::length(center - eye) < 1e-2 || glm::length(up) < 0.1) continue;
    const glm::dvec3 f = glm::normalize(center - eye);
    if (glm::length(glm::cross(f, glm::normalize(up))) < 1e-2) continue;
    const glm::dvec3 s = glm::normalize(glm::cross(f, up));
    const glm::dvec3 u = glm::cross(s, f);
    glm::dmat4 camera(1.0);
    camera[0] = glm::dvec4(s, 0);
    camera[1] = glm::dvec4(u, 0);
    camera[2] = glm::dvec4(-f, 0);
    camera[3] = glm::dvec4(eye, 1);
    const Mat4 view =
        glu_look_at({eye.x, eye.y, eye.z}, {center.x, center.y, center.z}, {up.x, up.y, up.z})
            .value();
    ASSERT_LT(relative_difference(view, glm::inverse(camera)), 1e-12) << i;
    const Mat4 model = random_placement(rng);
    ASSERT_LT(relative_difference(view * model, glm::inverse(camera) * to_glm(model)), 1e-12) << i;
    ++done;
  }
  EXPECT_GT(done, kTrials * 9 / 10);
}

TEST(GlmBuilders, ProductsComposeAsGlMultMatrix) {
  // glTranslate then glRotate then glScale on the modelview stack is T R S, as in glm's
  // chained calls.
  Rng rng{11};
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 t = random_dvec3(rng, 10), axis = random_dvec3(rng, 1) + glm::dvec3(2, 0, 0);
    const glm::dvec3 s = random_dvec3(rng, 3);
    const double angle = rng.uniform(-180, 180);
    glm::dmat4 g = glm::translate(glm::dmat4(1.0), t);
    g = glm::rotate(g, glm::radians(angle), axis);
    g = glm::scale(g, s);
    const Mat4 ours = gl_translate(t.x, t.y, t.z) *
                      gl_rotate(angle, axis.x, axis.y, axis.z).value() * gl_scale(s.x, s.y, s.z);
    ASSERT_LT(relative_difference(ours, g), 1e-13) << i;
  }
}

}  // namespace
}  // namespace rastrum::render3d

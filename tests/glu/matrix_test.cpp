// gluPerspective, gluLookAt, gluOrtho2D and gluPickMatrix read back from GL against their
// closed forms; gluProject, gluUnProject and gluUnProject4 against exact rational
// arithmetic and as round trips over seeded inputs; degenerate inputs.
#include <GL/glu.h>
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "render_scene.hpp"
#include "support/splitmix.hpp"

namespace {

using Matrix = std::array<double, 16>;  // column-major, as GL

constexpr double kPi = 3.14159265358979323846;

class GluMatrix : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = glu_test::OffscreenContext::create(8, 8, error);
    ASSERT_TRUE(context_) << error;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  static Matrix modelview() {
    Matrix m{};
    glGetDoublev(GL_MODELVIEW_MATRIX, m.data());
    return m;
  }
  std::unique_ptr<glu_test::OffscreenContext> context_;
};

// GL keeps matrices in single precision: compare to a float's relative precision.
void expect_matrix_near(const Matrix& actual, const Matrix& expected, const std::string& what) {
  for (int k = 0; k < 16; ++k) {
    const double tolerance = 4e-7 * std::max(1.0, std::fabs(expected[k]));
    EXPECT_NEAR(actual[k], expected[k], tolerance) << what << " element " << k;
  }
}

Matrix identity() {
  Matrix m{};
  m[0] = m[5] = m[10] = m[15] = 1.0;
  return m;
}

TEST_F(GluMatrix, PerspectiveIsTheClosedFormFrustum) {
  rastrum::test_support::Rng rng{11};
  for (int k = 0; k < 500; ++k) {
    const double fovy = rng.uniform(1.0, 170.0), aspect = rng.uniform(0.2, 5.0);
    const double z_near = rng.uniform(0.01, 5.0), z_far = z_near + rng.uniform(0.5, 100.0);
    glLoadIdentity();
    gluPerspective(fovy, aspect, z_near, z_far);
    const double f = 1.0 / std::tan(fovy * kPi / 360.0);
    Matrix expected{};
    expected[0] = f / aspect;
    expected[5] = f;
    expected[10] = (z_far + z_near) / (z_near - z_far);
    expected[11] = -1.0;
    expected[14] = 2.0 * z_far * z_near / (z_near - z_far);
    expect_matrix_near(modelview(), expected, "perspective " + std::to_string(k));
  }
}

TEST_F(GluMatrix, DegeneratePerspectiveLeavesTheMatrixAlone) {
  gluPerspective(60.0, 1.0, 2.0, 2.0);   // zNear == zFar
  gluPerspective(60.0, 0.0, 1.0, 2.0);   // no aspect
  gluPerspective(0.0, 1.0, 1.0, 2.0);    // no field of view
  gluPerspective(360.0, 1.0, 1.0, 2.0);  // sin(pi) is not zero in double: a finite matrix
  const Matrix m = modelview();
  for (double value : m)
    EXPECT_TRUE(std::isfinite(value));
  glLoadIdentity();
  gluPerspective(60.0, 1.0, 2.0, 2.0);
  expect_matrix_near(modelview(), identity(), "zNear == zFar");
}

TEST_F(GluMatrix, LookAtMovesTheEyeToTheOriginLookingDownMinusZ) {
  rastrum::test_support::Rng rng{12};
  for (int k = 0; k < 500; ++k) {
    double eye[3], center[3], up[3];
    for (int i = 0; i < 3; ++i) {
      eye[i] = rng.uniform(-10, 10);
      center[i] = rng.uniform(-10, 10);
      up[i] = rng.uniform(-1, 1);
    }
    glLoadIdentity();
    gluLookAt(eye[0], eye[1], eye[2], center[0], center[1], center[2], up[0], up[1], up[2]);
    const Matrix m = modelview();
    // Closed form: rows s, u, -f of the orthonormal frame, then the translation by -eye.
    double f[3], s[3], u[3];
    for (int i = 0; i < 3; ++i)
      f[i] = center[i] - eye[i];
    const double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (double& c : f)
      c /= fl;
    s[0] = f[1] * up[2] - f[2] * up[1];
    s[1] = f[2] * up[0] - f[0] * up[2];
    s[2] = f[0] * up[1] - f[1] * up[0];
    const double sl = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (sl < 1e-3) continue;  // up nearly along the view: ill-conditioned in single precision
    for (double& c : s)
      c /= sl;
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    Matrix expected = identity();
    for (int i = 0; i < 3; ++i) {
      expected[4 * i + 0] = s[i];
      expected[4 * i + 1] = u[i];
      expected[4 * i + 2] = -f[i];
    }
    for (int row = 0; row < 3; ++row)
      expected[12 + row] =
          -(expected[row] * eye[0] + expected[4 + row] * eye[1] + expected[8 + row] * eye[2]);
    const double scale = 1e-6 / (sl * sl);
    for (int i = 0; i < 16; ++i)
      EXPECT_NEAR(m[i], expected[i], scale * std::max(1.0, std::fabs(expected[i]) * 20))
          << "look-at " << k << " element " << i;
  }
}

TEST_F(GluMatrix, LookAtWithTheEyeOnTheCentreOrUpAlongTheViewStaysFinite) {
  gluLookAt(1, 2, 3, 1, 2, 3, 0, 1, 0);
  for (double value : modelview())
    EXPECT_TRUE(std::isfinite(value));
  glLoadIdentity();
  gluLookAt(0, 0, 0, 0, 0, -5, 0, 0, 1);
  for (double value : modelview())
    EXPECT_TRUE(std::isfinite(value));
}

TEST_F(GluMatrix, Ortho2DIsGlOrthoWithUnitDepth) {
  rastrum::test_support::Rng rng{13};
  for (int k = 0; k < 200; ++k) {
    const double l = rng.uniform(-100, 100), r = l + rng.uniform(0.1, 100);
    const double b = rng.uniform(-100, 100), t = b - rng.uniform(0.1, 100);
    glLoadIdentity();
    gluOrtho2D(l, r, b, t);
    Matrix expected = identity();
    expected[0] = 2 / (r - l);
    expected[5] = 2 / (t - b);
    expected[10] = -1;
    expected[12] = -(r + l) / (r - l);
    expected[13] = -(t + b) / (t - b);
    // GL rounds the bounds to single precision before the differences: the error grows
    // with each axis's condition (|l| + |r|) / |r - l|.
    const double kx = (std::fabs(l) + std::fabs(r)) / std::fabs(r - l);
    const double ky = (std::fabs(b) + std::fabs(t)) / std::fabs(t - b);
    const Matrix m = modelview();
    for (int i = 0; i < 16; ++i) {
      const double condition = (i == 0 || i == 12) ? kx : (i == 5 || i == 13) ? ky : 1.0;
      EXPECT_NEAR(m[i], expected[i], 4e-7 * condition * (1 + std::fabs(expected[i])))
          << "ortho2d " << k << " element " << i;
    }
  }
}

TEST_F(GluMatrix, PickMatrixMapsThePickRegionOntoTheClipCube) {
  rastrum::test_support::Rng rng{14};
  for (int k = 0; k < 300; ++k) {
    GLint viewport[4] = {GLint(rng.below(50)), GLint(rng.below(50)), GLint(rng.below(400)) + 10,
                         GLint(rng.below(400)) + 10};
    const double x = viewport[0] + rng.uniform(0, viewport[2]);
    const double y = viewport[1] + rng.uniform(0, viewport[3]);
    const double dx = rng.uniform(1, 20), dy = rng.uniform(1, 20);
    glLoadIdentity();
    gluPickMatrix(x, y, dx, dy, viewport);
    const Matrix m = modelview();
    // A window point (wx, wy) has normalized coordinates 2 (w - v0) / v2 - 1; the pick
    // matrix takes x - dx / 2 to -1 and x + dx / 2 to +1 (and likewise in y).
    for (int corner = 0; corner < 4; ++corner) {
      const double wx = x + (corner & 1 ? 0.5 : -0.5) * dx;
      const double wy = y + (corner & 2 ? 0.5 : -0.5) * dy;
      const double nx = 2 * (wx - viewport[0]) / viewport[2] - 1;
      const double ny = 2 * (wy - viewport[1]) / viewport[3] - 1;
      const double px = m[0] * nx + m[4] * ny + m[12];
      const double py = m[1] * nx + m[5] * ny + m[13];
      EXPECT_NEAR(px, corner & 1 ? 1.0 : -1.0, 1e-4) << k;
      EXPECT_NEAR(py, corner & 2 ? 1.0 : -1.0, 1e-4) << k;
    }
    EXPECT_NEAR(m[10], 1.0, 0.0);
    EXPECT_NEAR(m[15], 1.0, 0.0);
  }
  // An empty pick region leaves the matrix alone.
  glLoadIdentity();
  GLint viewport[4] = {0, 0, 100, 100};
  gluPickMatrix(50, 50, 0, 5, viewport);
  gluPickMatrix(50, 50, 5, -1, viewport);
  gluPickMatrix(50, 50, 5, 5, nullptr);
  expect_matrix_near(modelview(), identity(), "empty pick region");
}

// --- projection against exact arithmetic ------------------------------------------------

Matrix random_projection(rastrum::test_support::Rng& rng) {
  // A frustum or an orthographic box times a random affine model matrix: invertible.
  Matrix p{};
  const double n = rng.uniform(0.5, 2), f = n + rng.uniform(1, 50);
  const double w = rng.uniform(0.2, 2), h = rng.uniform(0.2, 2);
  if (rng.below(2)) {
    p[0] = n / w;
    p[5] = n / h;
    p[10] = -(f + n) / (f - n);
    p[11] = -1;
    p[14] = -2 * f * n / (f - n);
  } else {
    p[0] = 1 / w;
    p[5] = 1 / h;
    p[10] = -2 / (f - n);
    p[14] = -(f + n) / (f - n);
    p[15] = 1;
  }
  return p;
}

Matrix random_model(rastrum::test_support::Rng& rng) {
  Matrix m = identity();
  for (int column = 0; column < 3; ++column)
    for (int row = 0; row < 3; ++row)
      m[4 * column + row] += rng.uniform(-0.4, 0.4);
  m[12] = rng.uniform(-1, 1);
  m[13] = rng.uniform(-1, 1);
  m[14] = rng.uniform(-8, -3);
  return m;
}

std::array<mpq_class, 4> exact_product(const Matrix& a, const std::array<mpq_class, 4>& v) {
  std::array<mpq_class, 4> out;
  for (int row = 0; row < 4; ++row) {
    out[row] = 0;
    for (int k = 0; k < 4; ++k)
      out[row] += mpq_class(a[4 * k + row]) * v[k];
  }
  return out;
}

TEST(GluProject, AgreesWithExactArithmetic) {
  rastrum::test_support::Rng rng{21};
  for (int k = 0; k < 3000; ++k) {
    const Matrix model = random_model(rng), proj = random_projection(rng);
    const GLint view[4] = {GLint(rng.below(100)) - 50, GLint(rng.below(100)),
                           GLint(rng.below(1000)) + 1, GLint(rng.below(1000)) + 1};
    const double obj[3] = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    double win[3];
    ASSERT_EQ(gluProject(obj[0], obj[1], obj[2], model.data(), proj.data(), view, &win[0], &win[1],
                         &win[2]),
              GL_TRUE);
    const auto clip = exact_product(
        proj, exact_product(
                  model, {mpq_class(obj[0]), mpq_class(obj[1]), mpq_class(obj[2]), mpq_class(1)}));
    ASSERT_NE(sgn(clip[3]), 0);
    const mpq_class half(1, 2);
    const mpq_class ex = view[0] + view[2] * (clip[0] / clip[3] * half + half);
    const mpq_class ey = view[1] + view[3] * (clip[1] / clip[3] * half + half);
    const mpq_class ez = clip[2] / clip[3] * half + half;
    const double expected[3] = {ex.get_d(), ey.get_d(), ez.get_d()};
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(win[i], expected[i], 1e-9 * std::max(1.0, std::fabs(expected[i])))
          << k << " axis " << i;
  }
}

TEST(GluProject, UnProjectUndoesProject) {
  rastrum::test_support::Rng rng{22};
  for (int k = 0; k < 5000; ++k) {
    const Matrix model = random_model(rng), proj = random_projection(rng);
    const GLint view[4] = {GLint(rng.below(100)), GLint(rng.below(100)), GLint(rng.below(1000)) + 1,
                           GLint(rng.below(1000)) + 1};
    const double obj[3] = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    double win[3], back[3];
    ASSERT_TRUE(gluProject(obj[0], obj[1], obj[2], model.data(), proj.data(), view, &win[0],
                           &win[1], &win[2]));
    ASSERT_TRUE(gluUnProject(win[0], win[1], win[2], model.data(), proj.data(), view, &back[0],
                             &back[1], &back[2]));
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(back[i], obj[i], 1e-7) << k << " axis " << i;
    // gluUnProject4 with clip w 1 and the default depth range is gluUnProject, homogeneous.
    double four[4];
    ASSERT_TRUE(gluUnProject4(win[0], win[1], win[2], 1.0, model.data(), proj.data(), view, 0.0,
                              1.0, &four[0], &four[1], &four[2], &four[3]));
    ASSERT_NE(four[3], 0.0);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(four[i] / four[3], obj[i], 1e-7) << k;
  }
}

TEST(GluProject, UnProject4FollowsTheSpecificationsFormula) {
  rastrum::test_support::Rng rng{23};
  for (int k = 0; k < 1000; ++k) {
    const Matrix model = random_model(rng), proj = random_projection(rng);
    const GLint view[4] = {GLint(rng.below(100)), GLint(rng.below(100)), GLint(rng.below(1000)) + 1,
                           GLint(rng.below(1000)) + 1};
    const double win[3] = {rng.uniform(0, 1200), rng.uniform(0, 1200), rng.uniform(0.2, 0.8)};
    const double clip_w = rng.uniform(-3, 3), near_val = rng.uniform(0, 0.2),
                 far_val = rng.uniform(0.8, 1);
    double obj[4];
    ASSERT_TRUE(gluUnProject4(win[0], win[1], win[2], clip_w, model.data(), proj.data(), view,
                              near_val, far_val, &obj[0], &obj[1], &obj[2], &obj[3]));
    // proj * model * obj must give back the normalized window coordinates and clip_w.
    const auto back =
        exact_product(proj, exact_product(model, {mpq_class(obj[0]), mpq_class(obj[1]),
                                                  mpq_class(obj[2]), mpq_class(obj[3])}));
    const double expected[4] = {2 * (win[0] - view[0]) / view[2] - 1,
                                2 * (win[1] - view[1]) / view[3] - 1,
                                2 * (win[2] - near_val) / (far_val - near_val) - 1, clip_w};
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(back[i].get_d(), expected[i], 1e-8 * std::max(1.0, std::fabs(expected[i])))
          << k << " component " << i;
  }
}

TEST(GluProject, DegenerateInputsReturnFalse) {
  const Matrix model = identity();
  Matrix singular = identity();
  singular[10] = 0;
  const GLint view[4] = {0, 0, 100, 100};
  const GLint empty_view[4] = {0, 0, 0, 100};
  double x = 7, y = 7, z = 7, w = 7;
  // Clip w of zero: a point on the eye plane of a perspective projection.
  Matrix proj{};
  proj[0] = proj[5] = 1;
  proj[10] = -1;
  proj[11] = -1;
  proj[14] = -0.2;
  EXPECT_FALSE(gluProject(0.5, 0.5, 0.0, model.data(), proj.data(), view, &x, &y, &z));
  EXPECT_FALSE(gluUnProject(1, 2, 0.5, singular.data(), model.data(), view, &x, &y, &z));
  EXPECT_FALSE(gluUnProject(1, 2, 0.5, model.data(), model.data(), empty_view, &x, &y, &z));
  EXPECT_FALSE(
      gluUnProject4(1, 2, 0.5, 1, singular.data(), model.data(), view, 0, 1, &x, &y, &z, &w));
  EXPECT_FALSE(
      gluUnProject4(1, 2, 0.5, 1, model.data(), model.data(), view, 0.5, 0.5, &x, &y, &z, &w));
  EXPECT_FALSE(gluProject(1, 2, 3, nullptr, model.data(), view, &x, &y, &z));
  EXPECT_FALSE(gluUnProject(1, 2, 3, model.data(), model.data(), nullptr, &x, &y, &z));
  EXPECT_EQ(x, 7.0);  // outputs untouched on failure
  // A matrix of NaNs is not invertible.
  Matrix nan_matrix{};
  nan_matrix.fill(std::nan(""));
  EXPECT_FALSE(gluUnProject(1, 2, 0.5, nan_matrix.data(), model.data(), view, &x, &y, &z));
}

}  // namespace

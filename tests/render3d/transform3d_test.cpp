#include "rastrum/render3d/transform3d.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "rastrum/render3d/matrix_stack.hpp"
#include "support/splitmix.hpp"

namespace rastrum::render3d {
namespace {

using test_support::Rng;

constexpr double kPi = std::numbers::pi;

double max_abs_difference(const Mat4& a, const Mat4& b) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      worst = std::max(worst, std::abs(a.m[i][j] - b.m[i][j]));
  return worst;
}

double distance(Point3d a, Point3d b) {
  return length(a - b);
}

Vec3d random_vector(Rng& rng, double range) {
  return {rng.uniform(-range, range), rng.uniform(-range, range), rng.uniform(-range, range)};
}

Point3d random_point(Rng& rng, double range) {
  Vec3d v = random_vector(rng, range);
  return {v.x, v.y, v.z};
}

Vec3d random_unit(Rng& rng) {
  for (;;) {
    Vec3d v = random_vector(rng, 1.0);
    double len2 = dot(v, v);
    if (len2 > 0.01 && len2 <= 1.0) return normalize(v);
  }
}

// Matrix with all entries given row by row, written out independently of the library.
Mat4 rows(std::array<std::array<double, 4>, 4> entries) {
  Mat4 m;
  m.m = entries;
  return m;
}

TEST(Mat4Ops, ColumnMajorMatchesOpenGlOrder) {
  Mat4 t = gl_translate(1, 2, 3);
  auto e = to_column_major(t);
  // OpenGL keeps the translation in elements 12, 13, 14.
  EXPECT_EQ(e[12], 1);
  EXPECT_EQ(e[13], 2);
  EXPECT_EQ(e[14], 3);
  EXPECT_EQ(from_column_major(e), t);
  Rng rng{11};
  Mat4 m;
  for (auto& row : m.m)
    for (double& x : row)
      x = rng.uniform(-5, 5);
  EXPECT_EQ(from_column_major(to_column_major(m)), m);
  EXPECT_EQ(to_column_major(m.transposed()), to_column_major(from_column_major([&] {
              std::array<double, 16> r{};
              for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j)
                  r[i * 4 + j] = m.m[i][j];
              return r;
            }())));
}

TEST(Mat4Ops, ApplyVec4MatchesPointAndVectorApply) {
  Rng rng{12};
  for (int trial = 0; trial < 2000; ++trial) {
    Mat4 m;
    for (int i = 0; i < 3; ++i)
      for (auto& x : m.m[i])
        x = rng.uniform(-3, 3);
    Point3d p = random_point(rng, 10);
    Vec3d v = random_vector(rng, 10);
    Point3d via_h = project(apply(m, homogeneous(p)));
    Point3d direct = m.apply(p);
    EXPECT_NEAR(distance(via_h, direct), 0.0, 1e-12);
    Vec4 hv = apply(m, homogeneous(v));
    Vec3d dv = m.apply(v);
    EXPECT_EQ(hv.w, 0.0);
    EXPECT_NEAR(length(Vec3d{hv.x, hv.y, hv.z} - dv), 0.0, 1e-12);
  }
}

TEST(Mat4Ops, DeterminantOfTriangularIsDiagonalProduct) {
  Mat4 m = rows({{{2, 7, -1, 3}, {0, -3, 4, 5}, {0, 0, 0.5, 9}, {0, 0, 0, 4}}});
  EXPECT_DOUBLE_EQ(determinant(m), 2 * -3 * 0.5 * 4);
  EXPECT_DOUBLE_EQ(determinant(m.transposed()), 2 * -3 * 0.5 * 4);
}

TEST(Mat4Ops, InverseTimesMatrixIsIdentityOnRandomWellConditioned) {
  Rng rng{13};
  for (int trial = 0; trial < 5000; ++trial) {
    // Diagonally dominant, so well conditioned.
    Mat4 m;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        m.m[i][j] = rng.uniform(-1, 1) + (i == j ? 5.0 : 0.0);
    auto inv = inverse(m);
    ASSERT_TRUE(inv.has_value());
    EXPECT_LT(max_abs_difference(*inv * m, Mat4::identity()), 1e-13);
    EXPECT_LT(max_abs_difference(m * *inv, Mat4::identity()), 1e-13);
  }
}

TEST(Mat4Ops, InverseOfSingularIsNullopt) {
  Mat4 m = rows({{{1, 2, 3, 4}, {2, 4, 6, 8}, {0, 1, 0, 1}, {5, 0, 0, 1}}});
  EXPECT_FALSE(inverse(m).has_value());
  Mat4 zero = rows({});
  EXPECT_FALSE(inverse(zero).has_value());
  // Exactly representable integer matrices with equal rows after a swap.
  EXPECT_FALSE(inverse(rows({{{1, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 1}}})));
}

TEST(Mat4Ops, InverseOfExactIntegerMatrix) {
  // det = 1 unimodular matrix: its inverse is integer and recovered exactly.
  Mat4 m = rows({{{1, 2, 0, 0}, {0, 1, 3, 0}, {0, 0, 1, 4}, {0, 0, 0, 1}}});
  Mat4 expected = rows({{{1, -2, 6, -24}, {0, 1, -3, 12}, {0, 0, 1, -4}, {0, 0, 0, 1}}});
  auto inv = inverse(m);
  ASSERT_TRUE(inv);
  EXPECT_EQ(*inv, expected);
}

// Exact inverse by Gauss-Jordan elimination over the rationals; nullopt when singular.
std::optional<std::array<std::array<mpq_class, 4>, 4>> exact_inverse(const Mat4& m) {
  std::array<std::array<mpq_class, 8>, 4> aug;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 8; ++j)
      aug[i][j] = j < 4 ? mpq_class(m.m[i][j]) : mpq_class(i == j - 4);
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    while (pivot < 4 && aug[pivot][col] == 0)
      ++pivot;
    if (pivot == 4) return std::nullopt;
    std::swap(aug[col], aug[pivot]);
    mpq_class scale = aug[col][col];
    for (auto& x : aug[col])
      x /= scale;
    for (int i = 0; i < 4; ++i) {
      if (i == col || aug[i][col] == 0) continue;
      mpq_class factor = aug[i][col];
      for (int j = 0; j < 8; ++j)
        aug[i][j] -= factor * aug[col][j];
    }
  }
  std::array<std::array<mpq_class, 4>, 4> inv;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      inv[i][j] = aug[i][j + 4];
  return inv;
}

TEST(Mat4Ops, InverseMatchesExactRationalInverseOnIntegerMatrices) {
  Rng rng{31};
  int singular = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Mat4 m;
    for (auto& row : m.m)
      for (double& x : row)
        x = double(int(rng.below(7)) - 3);
    // Every fourth matrix gets a dependent row, so singular ones are well represented.
    if (trial % 4 == 0)
      for (int j = 0; j < 4; ++j)
        m.m[3][j] = m.m[0][j] - 2 * m.m[1][j];
    auto exact = exact_inverse(m);
    auto got = inverse(m);
    // Small integers: every cofactor and the determinant are exact in doubles.
    ASSERT_EQ(exact.has_value(), got.has_value());
    if (!exact) {
      ++singular;
      continue;
    }
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double want = (*exact)[i][j].get_d();
        EXPECT_NEAR(got->m[i][j], want, 1e-14 * std::max(1.0, std::abs(want)));
      }
  }
  EXPECT_GT(singular, 750);
}

TEST(CrossMatrix, TimesVectorEqualsCrossProduct) {
  Rng rng{14};
  for (int trial = 0; trial < 5000; ++trial) {
    Vec3d v = random_vector(rng, 10), w = random_vector(rng, 10);
    Vec3d expected{v.y * w.z - v.z * w.y, v.z * w.x - v.x * w.z, v.x * w.y - v.y * w.x};
    Vec3d got = cross_matrix(v).apply(w);
    EXPECT_NEAR(length(got - expected), 0.0, 1e-12);
    EXPECT_NEAR(dot(got, v), 0.0, 1e-10);
    EXPECT_NEAR(dot(got, w), 0.0, 1e-10);
  }
}

TEST(Builders, TranslationAndScaling) {
  Rng rng{15};
  for (int trial = 0; trial < 2000; ++trial) {
    Vec3d t = random_vector(rng, 100);
    Point3d p = random_point(rng, 100);
    Vec3d v = random_vector(rng, 100);
    Point3d moved = translation(t).apply(p);
    EXPECT_EQ(moved, (Point3d{p.x + t.x, p.y + t.y, p.z + t.z}));
    EXPECT_EQ(translation(t).apply(v), v);  // vectors ignore translation
    EXPECT_EQ(gl_translate(t.x, t.y, t.z), translation(t));
    double s = rng.uniform(-4, 4);
    EXPECT_EQ(scaling(s).apply(p), (Point3d{s * p.x, s * p.y, s * p.z}));
    double a = rng.uniform(-4, 4), b = rng.uniform(-4, 4), c = rng.uniform(-4, 4);
    EXPECT_EQ(gl_scale(a, b, c).apply(p), (Point3d{a * p.x, b * p.y, c * p.z}));
  }
}

TEST(Builders, ScalingAlongUnitVector) {
  Rng rng{16};
  for (int trial = 0; trial < 3000; ++trial) {
    Vec3d u = random_unit(rng);
    double k = rng.uniform(-3, 3);
    Mat4 m = scaling_along(u, k);
    Vec3d w = random_vector(rng, 10);
    // Split w into the part along u and the rest: only the first is scaled by k.
    Vec3d along = dot(w, u) * u;
    Vec3d expected = (w - along) + k * along;
    EXPECT_NEAR(length(m.apply(w) - expected), 0.0, 1e-12);
  }
  // Along a coordinate axis it is a non-uniform scaling: diag(k, 1, 1).
  Mat4 along_x = scaling_along({1, 0, 0}, 2.5);
  EXPECT_EQ(along_x, scaling(2.5, 1, 1));
}

TEST(Builders, RotationClosedFormAboutZ) {
  Rng rng{17};
  for (int trial = 0; trial < 2000; ++trial) {
    double theta = rng.uniform(-2 * kPi, 2 * kPi);
    Mat4 r = rotation({0, 0, 0}, {0, 0, 1}, theta);
    Mat4 expected = rows({{{std::cos(theta), -std::sin(theta), 0, 0},
                           {std::sin(theta), std::cos(theta), 0, 0},
                           {0, 0, 1, 0},
                           {0, 0, 0, 1}}});
    EXPECT_LT(max_abs_difference(r, expected), 1e-15);
  }
}

TEST(Builders, RotationPreservesLengthsAxisAndInverts) {
  Rng rng{18};
  for (int trial = 0; trial < 3000; ++trial) {
    Point3d o = random_point(rng, 10);
    Vec3d u = random_unit(rng);
    double theta = rng.uniform(-kPi, kPi);
    Mat4 r = rotation(o, u, theta);
    Point3d p = random_point(rng, 10), q = random_point(rng, 10);
    EXPECT_NEAR(distance(r.apply(p), r.apply(q)), distance(p, q), 1e-11);
    // Points on the axis stay.
    double s = rng.uniform(-5, 5);
    Point3d on_axis = o + s * u;
    EXPECT_NEAR(distance(r.apply(on_axis), on_axis), 0.0, 1e-11);
    // The component along the axis does not change.
    EXPECT_NEAR(dot(r.apply(p) - o, u), dot(p - o, u), 1e-11);
    // The perpendicular component turns by theta (the angle's cosine).
    Vec3d before = (p - o) - dot(p - o, u) * u;
    Vec3d after = (r.apply(p) - o) - dot(r.apply(p) - o, u) * u;
    double len2 = dot(before, before);
    if (len2 > 1e-3) {
      EXPECT_NEAR(dot(before, after) / len2, std::cos(theta), 1e-10);
      EXPECT_NEAR(dot(cross(before, after), u) / len2, std::sin(theta), 1e-10);
    }
    EXPECT_LT(max_abs_difference(r * rotation(o, u, -theta), Mat4::identity()), 1e-12);
    EXPECT_NEAR(determinant(r), 1.0, 1e-12);
  }
}

TEST(Builders, MirrorTwiceIsIdentityAndFixesPlane) {
  Rng rng{19};
  for (int trial = 0; trial < 3000; ++trial) {
    Point3d o = random_point(rng, 10);
    Vec3d n = random_unit(rng);
    Mat4 m = mirror(o, n);
    EXPECT_LT(max_abs_difference(m * m, Mat4::identity()), 1e-12);
    Vec3d in_plane = cross(n, random_vector(rng, 5));
    Point3d on_plane = o + in_plane;
    EXPECT_NEAR(distance(m.apply(on_plane), on_plane), 0.0, 1e-11);
    Point3d p = random_point(rng, 10);
    double h = dot(p - o, n);
    Point3d expected = p - (2 * h) * n;
    EXPECT_NEAR(distance(m.apply(p), expected), 0.0, 1e-11);
    EXPECT_NEAR(determinant(m), -1.0, 1e-12);
  }
}

TEST(Builders, OrthographicProjectionOntoPlaneIsIdempotent) {
  Rng rng{20};
  for (int trial = 0; trial < 3000; ++trial) {
    Point3d o = random_point(rng, 10);
    Vec3d n = rng.uniform(0.5, 3) * random_unit(rng);  // any length
    Mat4 m = orthographic_projection(o, n);
    Point3d p = random_point(rng, 10);
    Point3d image = m.apply(p);
    EXPECT_NEAR(dot(image - o, n), 0.0, 1e-10);            // on the plane
    EXPECT_NEAR(length(cross(p - image, n)), 0.0, 1e-10);  // moved along n
    EXPECT_LT(max_abs_difference(m * m, m), 1e-12);        // idempotent
    EXPECT_NEAR(distance(m.apply(image), image), 0.0, 1e-10);
  }
}

TEST(Builders, PerspectiveProjectionMatchesSimilarTriangles) {
  // Eye on the z axis at distance d from the plane z = 0: x' = x d / (d - z).
  const double d = 4.0;
  auto m = perspective_projection({0, 0, d}, {0, 0, 0}, {0, 0, 1});
  ASSERT_TRUE(m);
  Rng rng{21};
  for (int trial = 0; trial < 3000; ++trial) {
    Point3d p{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 3)};
    Point3d image = project(apply(*m, homogeneous(p)));
    EXPECT_NEAR(image.x, p.x * d / (d - p.z), 1e-11);
    EXPECT_NEAR(image.y, p.y * d / (d - p.z), 1e-11);
    EXPECT_NEAR(image.z, 0.0, 1e-11);
  }
}

TEST(Builders, PerspectiveProjectionGeneralPlanes) {
  Rng rng{22};
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Point3d o = random_point(rng, 5);
    Vec3d n = rng.uniform(0.5, 2) * random_unit(rng);
    Point3d e = o + rng.uniform(1, 5) * n + random_vector(rng, 2);
    auto m = perspective_projection(e, o, n);
    ASSERT_TRUE(m);
    Point3d p = random_point(rng, 5);
    double w = dot(p - e, n);
    if (std::abs(w) < 0.1) continue;
    ++checked;
    Point3d image = project(apply(*m, homogeneous(p)));
    EXPECT_NEAR(dot(image - o, n), 0.0, 1e-8);                                // on the plane
    EXPECT_NEAR(length(cross(image - e, p - e)) / length(p - e), 0.0, 1e-8);  // on line e p
    // Idempotent: points of the plane stay.
    Point3d again = project(apply(*m, homogeneous(image)));
    EXPECT_NEAR(distance(again, image), 0.0, 1e-8);
  }
  EXPECT_GT(checked, 2000);
  EXPECT_FALSE(perspective_projection({1, 2, 0}, {0, 0, 0}, {0, 0, 1}));  // eye on plane
  EXPECT_FALSE(perspective_projection({1, 2, 3}, {0, 0, 0}, {0, 0, 0}));  // no normal
}

TEST(OpenGl, RotateMatchesSpecificationMatrix) {
  Rng rng{23};
  for (int trial = 0; trial < 3000; ++trial) {
    double angle = rng.uniform(-360, 360);
    Vec3d axis = random_vector(rng, 5);
    if (dot(axis, axis) < 1e-6) continue;
    auto r = gl_rotate(angle, axis.x, axis.y, axis.z);
    ASSERT_TRUE(r);
    // The GL 1.5 specification: R = u u^T + cos(a) (I - u u^T) + sin(a) S.
    double len = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    double x = axis.x / len, y = axis.y / len, z = axis.z / len;
    double c = std::cos(angle * kPi / 180), s = std::sin(angle * kPi / 180);
    Mat4 expected =
        rows({{{x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s, 0},
               {y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s, 0},
               {x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c, 0},
               {0, 0, 0, 1}}});
    EXPECT_LT(max_abs_difference(*r, expected), 1e-14);
  }
  EXPECT_FALSE(gl_rotate(30, 0, 0, 0));
  EXPECT_FALSE(gl_rotate(30, std::nan(""), 0, 1));
}

TEST(OpenGl, FrustumEntries) {
  Rng rng{24};
  for (int trial = 0; trial < 3000; ++trial) {
    double l = rng.uniform(-5, -0.1), r = rng.uniform(0.1, 5);
    double b = rng.uniform(-5, -0.1), t = rng.uniform(0.1, 5);
    double n = rng.uniform(0.01, 5), f = n + rng.uniform(0.1, 100);
    auto m = gl_frustum(l, r, b, t, n, f);
    ASSERT_TRUE(m);
    Mat4 expected = rows({{{2 * n / (r - l), 0, (r + l) / (r - l), 0},
                           {0, 2 * n / (t - b), (t + b) / (t - b), 0},
                           {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)},
                           {0, 0, -1, 0}}});
    EXPECT_LT(max_abs_difference(*m, expected), 1e-12);
    // The near-plane corners map to the NDC cube corners, far ones to z = 1.
    Point3d near_corner = project(apply(*m, {l, b, -n, 1}));
    EXPECT_NEAR(near_corner.x, -1, 1e-9);
    EXPECT_NEAR(near_corner.y, -1, 1e-9);
    EXPECT_NEAR(near_corner.z, -1, 1e-9);
    Point3d far_corner = project(apply(*m, {r * f / n, t * f / n, -f, 1}));
    EXPECT_NEAR(far_corner.x, 1, 1e-9);
    EXPECT_NEAR(far_corner.y, 1, 1e-9);
    EXPECT_NEAR(far_corner.z, 1, 1e-9);
  }
  EXPECT_FALSE(gl_frustum(-1, 1, -1, 1, 0, 10));
  EXPECT_FALSE(gl_frustum(-1, 1, -1, 1, -1, 10));
  EXPECT_FALSE(gl_frustum(-1, 1, -1, 1, 1, 0));
  EXPECT_FALSE(gl_frustum(1, 1, -1, 1, 1, 10));
  EXPECT_FALSE(gl_frustum(-1, 1, 2, 2, 1, 10));
  EXPECT_FALSE(gl_frustum(-1, 1, -1, 1, 3, 3));
}

TEST(OpenGl, OrthoEntries) {
  Rng rng{25};
  for (int trial = 0; trial < 3000; ++trial) {
    double l = rng.uniform(-5, 5), r = l + rng.uniform(0.1, 5);
    double b = rng.uniform(-5, 5), t = b + rng.uniform(0.1, 5);
    double n = rng.uniform(-5, 5), f = n + rng.uniform(0.1, 50);
    auto m = gl_ortho(l, r, b, t, n, f);
    ASSERT_TRUE(m);
    Mat4 expected = rows({{{2 / (r - l), 0, 0, -(r + l) / (r - l)},
                           {0, 2 / (t - b), 0, -(t + b) / (t - b)},
                           {0, 0, -2 / (f - n), -(f + n) / (f - n)},
                           {0, 0, 0, 1}}});
    EXPECT_LT(max_abs_difference(*m, expected), 1e-12);
    Point3d low = m->apply(Point3d{l, b, -n});
    EXPECT_NEAR(distance(low, {-1, -1, -1}), 0, 1e-9);
    Point3d high = m->apply(Point3d{r, t, -f});
    EXPECT_NEAR(distance(high, {1, 1, 1}), 0, 1e-9);
  }
  EXPECT_FALSE(gl_ortho(1, 1, 0, 1, 0, 1));
  EXPECT_FALSE(gl_ortho(0, 1, 2, 2, 0, 1));
  EXPECT_FALSE(gl_ortho(0, 1, 0, 1, 5, 5));
  EXPECT_TRUE(gl_ortho(0, 1, 0, 1, -1, 1));  // negative near is allowed
}

TEST(OpenGl, PerspectiveIsSymmetricFrustum) {
  Rng rng{26};
  for (int trial = 0; trial < 3000; ++trial) {
    double fovy = rng.uniform(1, 179);
    double aspect = rng.uniform(0.2, 5);
    double n = rng.uniform(0.01, 5), f = n + rng.uniform(0.1, 100);
    auto m = glu_perspective(fovy, aspect, n, f);
    ASSERT_TRUE(m);
    double g = std::cos(fovy * kPi / 360) / std::sin(fovy * kPi / 360);  // cot(fovy / 2)
    Mat4 expected = rows({{{g / aspect, 0, 0, 0},
                           {0, g, 0, 0},
                           {0, 0, (f + n) / (n - f), 2 * f * n / (n - f)},
                           {0, 0, -1, 0}}});
    EXPECT_LT(max_abs_difference(*m, expected), 1e-10 * std::max(1.0, g));
    // The same as glFrustum with top = n tan(fovy/2), right = top * aspect.
    double top = n / g, right = top * aspect;
    auto frustum = gl_frustum(-right, right, -top, top, n, f);
    ASSERT_TRUE(frustum);
    EXPECT_LT(max_abs_difference(*m, *frustum), 1e-9 * std::max(1.0, g));
  }
  EXPECT_FALSE(glu_perspective(0, 1, 1, 10));
  EXPECT_FALSE(glu_perspective(180, 1, 1, 10));
  EXPECT_FALSE(glu_perspective(60, 0, 1, 10));
  EXPECT_FALSE(glu_perspective(60, 1, 0, 10));
  EXPECT_FALSE(glu_perspective(60, 1, 2, 2));
}

TEST(OpenGl, LookAtMapsEyeToOriginAndCenterOntoMinusZ) {
  Rng rng{27};
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Point3d eye = random_point(rng, 20), center = random_point(rng, 20);
    Vec3d up = random_vector(rng, 3);
    Vec3d view = center - eye;
    if (length(view) < 0.1 || length(cross(view, up)) < 0.1 * length(view) * length(up)) continue;
    ++checked;
    auto m = glu_look_at(eye, center, up);
    ASSERT_TRUE(m);
    EXPECT_NEAR(distance(m->apply(eye), {0, 0, 0}), 0.0, 1e-11);
    Point3d c = m->apply(center);
    EXPECT_NEAR(c.x, 0.0, 1e-10);
    EXPECT_NEAR(c.y, 0.0, 1e-10);
    EXPECT_NEAR(c.z, -length(view), 1e-10);
    // Up maps into the y-z plane with a positive y part; the map is a rigid motion.
    Vec3d up_image = m->apply(up);
    EXPECT_NEAR(up_image.x, 0.0, 1e-10);
    EXPECT_GT(up_image.y, 0.0);
    EXPECT_NEAR(determinant(*m), 1.0, 1e-12);
    Mat4 upper = *m;
    upper.m[0][3] = upper.m[1][3] = upper.m[2][3] = 0;
    EXPECT_LT(max_abs_difference(upper * upper.transposed(), Mat4::identity()), 1e-12);
  }
  EXPECT_GT(checked, 2000);
  EXPECT_FALSE(glu_look_at({1, 2, 3}, {1, 2, 3}, {0, 1, 0}));
  EXPECT_FALSE(glu_look_at({0, 0, 0}, {0, 5, 0}, {0, 1, 0}));
  EXPECT_FALSE(glu_look_at({0, 0, 0}, {0, 0, -1}, {0, 0, 0}));
}

TEST(OpenGl, ViewportAndDepthRange) {
  Viewport vp{10, 20, 640, 480};
  DepthRange dr{0.25, 0.75};
  EXPECT_EQ(ndc_to_window({-1, -1, -1}, vp, dr), (Point3d{10, 20, 0.25}));
  EXPECT_EQ(ndc_to_window({1, 1, 1}, vp, dr), (Point3d{650, 500, 0.75}));
  EXPECT_EQ(ndc_to_window({0, 0, 0}, vp, dr), (Point3d{330, 260, 0.5}));
  Rng rng{28};
  for (int trial = 0; trial < 2000; ++trial) {
    Point3d ndc = random_point(rng, 1);
    Viewport v{rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(1, 4000),
               rng.uniform(1, 4000)};
    DepthRange d{rng.unit(), rng.unit()};
    Point3d w = ndc_to_window(ndc, v, d);
    // Affine interpolation between the window edges.
    double sx = (ndc.x + 1) / 2, sy = (ndc.y + 1) / 2, sz = (ndc.z + 1) / 2;
    EXPECT_NEAR(w.x, v.x0 + sx * v.width, 1e-9);
    EXPECT_NEAR(w.y, v.y0 + sy * v.height, 1e-9);
    EXPECT_NEAR(w.z, d.near_value + sz * (d.far_value - d.near_value), 1e-12);
  }
}

TEST(MatrixStackTest, PushCopiesPopRestoresMultPostMultiplies) {
  MatrixStack stack(MatrixStack::kModelviewDepth);
  EXPECT_EQ(stack.top(), Mat4::identity());
  Mat4 t = gl_translate(1, 2, 3);
  Mat4 s = gl_scale(2, 2, 2);
  stack.mult(t);
  ASSERT_TRUE(stack.push());
  EXPECT_EQ(stack.top(), t);
  stack.mult(s);
  EXPECT_EQ(stack.top(), t * s);
  // Post-multiplication applies the later matrix first: scale, then translate.
  EXPECT_EQ(stack.top().apply(Point3d{1, 1, 1}), (Point3d{3, 4, 5}));
  ASSERT_TRUE(stack.pop());
  EXPECT_EQ(stack.top(), t);
  stack.load(s);
  EXPECT_EQ(stack.top(), s);
  stack.load_identity();
  EXPECT_EQ(stack.top(), Mat4::identity());
}

TEST(MatrixStackTest, OverflowAndUnderflowLeaveStackUnchanged) {
  for (std::size_t limit : {MatrixStack::kProjectionDepth, MatrixStack::kModelviewDepth}) {
    MatrixStack stack(limit);
    EXPECT_FALSE(stack.pop());
    EXPECT_EQ(stack.depth(), 1u);
    EXPECT_EQ(stack.top(), Mat4::identity());
    for (std::size_t i = 1; i < limit; ++i) {
      stack.mult(gl_translate(double(i), 0, 0));
      ASSERT_TRUE(stack.push());
    }
    EXPECT_EQ(stack.depth(), limit);
    Mat4 before = stack.top();
    Status overflow = stack.push();
    EXPECT_FALSE(overflow);
    EXPECT_NE(overflow.message().find("overflow"), std::string::npos);
    EXPECT_EQ(stack.depth(), limit);
    EXPECT_EQ(stack.top(), before);
    for (std::size_t i = 1; i < limit; ++i)
      ASSERT_TRUE(stack.pop());
    Status underflow = stack.pop();
    EXPECT_FALSE(underflow);
    EXPECT_NE(underflow.message().find("underflow"), std::string::npos);
    EXPECT_EQ(stack.depth(), 1u);
  }
}

TEST(MatrixStackTest, RandomOperationsMatchModel) {
  Rng rng{29};
  MatrixStack stack(5);
  std::vector<Mat4> model{Mat4::identity()};
  for (int step = 0; step < 5000; ++step) {
    switch (rng.below(4)) {
      case 0: {
        bool ok = static_cast<bool>(stack.push());
        EXPECT_EQ(ok, model.size() < 5);
        if (ok) model.push_back(model.back());
        break;
      }
      case 1: {
        bool ok = static_cast<bool>(stack.pop());
        EXPECT_EQ(ok, model.size() > 1);
        if (ok) model.pop_back();
        break;
      }
      case 2: {
        Mat4 m = gl_translate(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        stack.mult(m);
        model.back() = model.back() * m;
        break;
      }
      default: {
        Mat4 m = gl_scale(rng.uniform(0.5, 2), 1, 1);
        stack.load(m);
        model.back() = m;
      }
    }
    ASSERT_EQ(stack.depth(), model.size());
    ASSERT_EQ(stack.top(), model.back());
  }
}

}  // namespace
}  // namespace rastrum::render3d

#include "rastrum/geometry/transform2d.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/transform2d_p.hpp"
#include "rastrum/core/predicates.hpp"
#include "rastrum/geometry/polygon2.hpp"

namespace rastrum::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Random {
  std::mt19937_64 engine;
  explicit Random(std::uint64_t seed) : engine(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
  Point2d point(double extent = 100) {
    return {uniform(-extent, extent), uniform(-extent, extent)};
  }
  Vec2d vector(double extent = 10) {
    for (;;) {
      Vec2d v{uniform(-extent, extent), uniform(-extent, extent)};
      if (length(v) > 1e-3 * extent) return v;
    }
  }
  Point2d integer_point(int extent) {
    return {double(integer(-extent, extent)), double(integer(-extent, extent))};
  }
};

double distance(Point2d a, Point2d b) {
  return length(a - b);
}

// Largest difference between entries.
double max_difference(const Mat3& a, const Mat3& b) {
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      worst = std::fmax(worst, std::fabs(a(i, j) - b(i, j)));
  return worst;
}

void expect_near(Point2d actual, Point2d expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
}

// ---- closed forms -------------------------------------------------------------------------

TEST(Transform2d, TranslationMovesPointsNotVectors) {
  const Mat3 t = translation({3, -4});
  EXPECT_EQ(t, Mat3::affine(1, 0, 3, 0, 1, -4));
  EXPECT_EQ(apply(t, Point2d{1, 2}), (Point2d{4, -2}));
  EXPECT_EQ(apply(t, Vec2d{1, 2}), (Vec2d{1, 2}));
}

TEST(Transform2d, RotationClosedForm) {
  Random random(1);
  for (int trial = 0; trial < 5000; ++trial) {
    const double degrees = random.uniform(-720, 720);
    const Point2d about = random.point(), p = random.point();
    // The notes' form: about + cos(t) q + sin(t) perp(q), q = p - about.
    const double t = degrees * M_PI / 180;
    const Vec2d q = p - about;
    const Point2d expected = about + std::cos(t) * q + std::sin(t) * perp(q);
    expect_near(apply(rotation(degrees, about), p), expected, 1e-11);
  }
  EXPECT_EQ(rotation(90), Mat3::affine(0, -1, 0, 1, 0, 0));
  EXPECT_EQ(rotation(-90), Mat3::affine(0, 1, 0, -1, 0, 0));
  EXPECT_EQ(rotation(180), Mat3::affine(-1, 0, 0, 0, -1, 0));
  EXPECT_EQ(rotation(450), rotation(90));
  EXPECT_EQ(rotation(-270), rotation(90));
  EXPECT_EQ(rotation(1e20 * 360), rotation(0));  // huge multiples of 360 reduce exactly
  // About a point: the centre stays, (about + (1, 0)) goes to (about + (0, 1)).
  EXPECT_EQ(apply(rotation(90, {2, 3}), Point2d{2, 3}), (Point2d{2, 3}));
  EXPECT_EQ(apply(rotation(90, {2, 3}), Point2d{3, 3}), (Point2d{2, 4}));
  EXPECT_EQ(rotation(90, {2, 3}), Mat3::affine(0, -1, 5, 1, 0, 1));
}

TEST(Transform2d, QuarterTurnsAreExact) {
  Random random(2);
  const Mat3 quarter = rotation(90);
  EXPECT_EQ(quarter * quarter * quarter * quarter, Mat3::identity());
  for (int trial = 0; trial < 2000; ++trial) {
    const Point2d about = random.integer_point(1 << 20);
    const Mat3 r = rotation(90 * random.integer(-8, 8), about);
    const Mat3 turn = rotation(90, about);
    EXPECT_EQ(turn * turn * turn * turn, Mat3::identity());
    // A multiple of 90 degrees moves integer points to integer points exactly.
    const Point2d p = random.integer_point(1 << 20);
    const Point2d image = apply(r, p);
    EXPECT_EQ(image.x, std::round(image.x));
    EXPECT_EQ(image.y, std::round(image.y));
    EXPECT_EQ(distance(image, about), distance(p, about));
  }
}

TEST(Transform2d, ScalingAboutAPoint) {
  Random random(3);
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec2d s = random.vector(4);
    const Point2d about = random.point(), p = random.point();
    const Point2d expected{about.x + s.x * (p.x - about.x), about.y + s.y * (p.y - about.y)};
    expect_near(apply(scaling(s, about), p), expected, 1e-11);
    expect_near(apply(scaling(s, about), about), about, 1e-12);
  }
  EXPECT_EQ(scaling({2, 2}, {1, 1}), Mat3::affine(2, 0, -1, 0, 2, -1));
}

TEST(Transform2d, ScalingAlongAVector) {
  Random random(4);
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec2d v = random.vector();
    const double factor = random.uniform(-3, 3);
    const Point2d about = random.point(), p = random.point();
    auto m = scaling_along(v, factor, about);
    ASSERT_TRUE(m.ok());
    // The projection form: q = p - about splits into q.u u and the rest.
    const Vec2d u = (1 / length(v)) * v, q = p - about;
    const Vec2d along = dot(q, u) * u, across = q - along;
    const Vec2d moved = apply(*m, p) - about;
    EXPECT_NEAR(dot(moved, u), factor * dot(q, u), 1e-10);
    EXPECT_NEAR(cross(u, moved), cross(u, across), 1e-10);
    // The notes' R S R^-1 form gives the same matrix.
    const double degrees = std::atan2(v.y, v.x) * 180 / M_PI;
    const Mat3 rsr =
        about_point(rotation(degrees) * scaling({factor, 1}) * rotation(-degrees), about);
    EXPECT_LT(max_difference(*m, rsr), 1e-11);
  }
  // Along an axis it is the plain non-uniform scaling, exactly.
  EXPECT_EQ(*scaling_along({5, 0}, 0.1, {0, 0}), scaling({0.1, 1}));
  EXPECT_EQ(*scaling_along({0, -2}, 3, {1, 1}), scaling({1, 3}, {1, 1}));
  // Scaling along (1, 1) by 2 is not scaling x and y by 2: (1, -1) stays.
  EXPECT_EQ(apply(*scaling_along({1, 1}, 2), Vec2d{1, -1}), (Vec2d{1, -1}));
  EXPECT_EQ(apply(*scaling_along({1, 1}, 2), Vec2d{1, 1}), (Vec2d{2, 2}));
}

TEST(Transform2d, ShearClosedForm) {
  Random random(5);
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec2d v = random.vector();
    const double k = random.uniform(-3, 3);
    const Point2d about = random.point(), p = random.point();
    auto m = shear(v, k, about);
    ASSERT_TRUE(m.ok());
    const Vec2d u = (1 / length(v)) * v;
    const double signed_distance = dot(perp(u), p - about);  // positive on the left of v
    expect_near(apply(*m, p), p + (k * signed_distance) * u, 1e-10);
  }
  // The scene format's example: along (1, 0), x' = x + k (y - about.y).
  EXPECT_EQ(*shear({1, 0}, 0.5, {0, 2}), Mat3::affine(1, 0.5, -1, 0, 1, 0));
  EXPECT_EQ(*shear({0, 3}, 2), Mat3::affine(1, 0, 0, -2, 1, 0));  // left of (0, 1) is -x
}

TEST(Transform2d, ReflectionClosedForm) {
  Random random(6);
  for (int trial = 0; trial < 5000; ++trial) {
    const Point2d p0 = random.point(), p1 = p0 + random.vector(), p = random.point();
    auto m = reflection(p0, p1);
    ASSERT_TRUE(m.ok());
    // p' = p0 + 2 (q.u) u - q: the foot of the perpendicular is the midpoint of p and p'.
    const Vec2d u = p1 - p0, q = p - p0;
    const Point2d expected = p0 + (2 * dot(q, u) / dot(u, u)) * u - q;
    expect_near(apply(*m, p), expected, 1e-10);
  }
  EXPECT_EQ(*reflection({0, 0}, {1, 0}), scaling({1, -1}));
  EXPECT_EQ(*reflection({0, 0}, {3, 3}), Mat3::affine(0, 1, 0, 1, 0, 0));
  EXPECT_EQ(*reflection({2, 0}, {2, 7}), Mat3::affine(-1, 0, 4, 0, 1, 0));
  // Points so far apart that their difference overflows still give the line.
  auto far = reflection({-1e308, -1e308}, {1e308, 1e308});
  ASSERT_TRUE(far.ok());
  EXPECT_EQ(*far, Mat3::affine(0, 1, 0, 1, 0, 0));
}

TEST(Transform2d, BadInputIsRefused) {
  EXPECT_FALSE(scaling_along({0, 0}, 2).ok());
  EXPECT_FALSE(scaling_along({kNaN, 1}, 2).ok());
  EXPECT_FALSE(scaling_along({1, 1}, kInf).ok());
  EXPECT_FALSE(shear({0, 0}, 1).ok());
  EXPECT_FALSE(shear({1, 0}, 1, {kInf, 0}).ok());
  EXPECT_FALSE(reflection({1, 2}, {1, 2}).ok());
  EXPECT_FALSE(reflection({1, 2}, {kNaN, 2}).ok());
  EXPECT_NE(shear({0, 0}, 1).error().message.find("zero vector"), std::string::npos);
  EXPECT_NE(reflection({1, 2}, {1, 2}).error().message.find("equal"), std::string::npos);
  // Tiny directions are directions.
  EXPECT_EQ(*shear({1e-320, 0}, 1), Mat3::affine(1, 1, 0, 0, 1, 0));
  // The plain constructors pass non-finite input through.
  EXPECT_FALSE(is_finite(rotation(kNaN)));
  EXPECT_FALSE(is_finite(rotation(kInf)));
  EXPECT_FALSE(is_finite(translation({kInf, 0})));
  EXPECT_TRUE(is_finite(rotation(33)));
}

// ---- properties ----------------------------------------------------------------------------

TEST(Transform2d, RotationsAndReflectionsKeepDistances) {
  Random random(7);
  for (int trial = 0; trial < 5000; ++trial) {
    const Mat3 r = rotation(random.uniform(-360, 360), random.point());
    const Mat3 f = *reflection(random.point(), random.point());
    const Point2d a = random.point(), b = random.point();
    EXPECT_NEAR(distance(apply(r, a), apply(r, b)), distance(a, b), 1e-11);
    EXPECT_NEAR(distance(apply(f, a), apply(f, b)), distance(a, b), 1e-11);
    EXPECT_NEAR(r.determinant(), 1, 1e-14);
    EXPECT_NEAR(f.determinant(), -1, 1e-14);
  }
}

TEST(Transform2d, ShearsKeepAreas) {
  Random random(8);
  for (int trial = 0; trial < 5000; ++trial) {
    const Mat3 m = *shear(random.vector(), random.uniform(-5, 5), random.point());
    EXPECT_NEAR(m.determinant(), 1, 1e-13);
    Ring triangle{random.point(), random.point(), random.point()};
    const double before = signed_area(triangle);
    for (Point2d& p : triangle)
      p = apply(m, p);
    EXPECT_NEAR(signed_area(triangle), before, 1e-9 * (1 + std::fabs(before)));
  }
  // Along an axis the determinant is exactly 1.
  EXPECT_EQ(shear({1, 0}, 0.3)->determinant(), 1);
}

TEST(Transform2d, AreaWeightIsTheDeterminant) {
  Random random(9);
  for (int trial = 0; trial < 3000; ++trial) {
    const Mat3 m =
        Mat3::affine(random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-9, 9),
                     random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-9, 9));
    Ring polygon;
    for (int k = 0; k < 6; ++k)
      polygon.push_back(random.point(10));
    const double before = signed_area(polygon);
    for (Point2d& p : polygon)
      p = apply(m, p);
    EXPECT_NEAR(signed_area(polygon), m.determinant() * before, 1e-9 * (1 + std::fabs(before)));
    EXPECT_NEAR(std::fabs(signed_area(polygon)), area_scale(m) * std::fabs(before),
                1e-9 * (1 + std::fabs(before)));
  }
}

TEST(Transform2d, ReflectingTwiceIsTheIdentity) {
  Random random(10);
  for (int trial = 0; trial < 5000; ++trial) {
    const Mat3 f = *reflection(random.point(), random.point());
    EXPECT_LT(max_difference(f * f, Mat3::identity()), 1e-12);
  }
  // Exactly, for lines along the axes and diagonals through integer points.
  for (int trial = 0; trial < 2000; ++trial) {
    const Point2d p0 = random.integer_point(1000);
    const std::array<Vec2d, 4> directions{{{1, 0}, {0, 1}, {1, 1}, {1, -1}}};
    const Mat3 f = *reflection(p0, p0 + double(random.integer(1, 9)) * directions[trial % 4]);
    EXPECT_EQ(f * f, Mat3::identity());
  }
}

TEST(Transform2d, CompositionOrderMatchesTheSceneFormat) {
  // translate [10, 0] then rotate 90: (0, 0) -> (10, 0) -> (0, 10).
  const Mat3 t = translation({10, 0}), r = rotation(90);
  const std::array<Mat3, 2> translate_then_rotate{t, r}, rotate_then_translate{r, t};
  EXPECT_EQ(apply(compose(translate_then_rotate), Point2d{0, 0}), (Point2d{0, 10}));
  EXPECT_EQ(apply(compose(rotate_then_translate), Point2d{0, 0}), (Point2d{10, 0}));
  EXPECT_NE(compose(translate_then_rotate), compose(rotate_then_translate));
  EXPECT_EQ(compose(translate_then_rotate), r * t);
  EXPECT_EQ(then(t, r), r * t);
  EXPECT_EQ(compose({}), Mat3::identity());
  // Composing equals applying one after another.
  Random random(11);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<Mat3> ops;
    for (int k = 0; k < 5; ++k) {
      switch (random.integer(0, 4)) {
        case 0:
          ops.push_back(translation(random.vector()));
          break;
        case 1:
          ops.push_back(rotation(random.uniform(-180, 180), random.point(10)));
          break;
        case 2:
          ops.push_back(scaling(random.vector(2), random.point(10)));
          break;
        case 3:
          ops.push_back(*shear(random.vector(), random.uniform(-1, 1), random.point(10)));
          break;
        default:
          ops.push_back(*reflection(random.point(10), random.point(10)));
          break;
      }
    }
    Point2d p = random.point(10);
    const Point2d composed = apply(compose(ops), p);
    for (const Mat3& m : ops)
      p = apply(m, p);
    expect_near(composed, p, 1e-9 * (1 + length(p - Point2d{0, 0})));
  }
}

TEST(Transform2d, AboutPointIsConjugationByTranslation) {
  const Mat3 m = Mat3::affine(2, 1, 0, 0, 3, 0);
  const Mat3 expected = translation({4, 5}) * m * translation({-4, -5});
  EXPECT_EQ(about_point(m, {4, 5}), expected);
  EXPECT_EQ(apply(about_point(m, {4, 5}), Point2d{4, 5}), (Point2d{4, 5}));
}

// ---- the three-point map -------------------------------------------------------------------

// Independent oracle: Gaussian elimination of [x y 1] [a b c]^T = x' over the rationals.
std::array<mpq_class, 6> exact_map(std::span<const Point2d, 3> from,
                                   std::span<const Point2d, 3> to) {
  std::array<mpq_class, 6> result;
  for (int axis = 0; axis < 2; ++axis) {
    mpq_class m[3][4];
    for (int i = 0; i < 3; ++i) {
      m[i][0] = from[i].x;
      m[i][1] = from[i].y;
      m[i][2] = 1;
      m[i][3] = axis == 0 ? to[i].x : to[i].y;
    }
    for (int col = 0; col < 3; ++col) {
      int pivot = col;
      while (m[pivot][col] == 0)
        ++pivot;
      for (int j = 0; j < 4; ++j)
        std::swap(m[col][j], m[pivot][j]);
      for (int i = 0; i < 3; ++i) {
        if (i == col) continue;
        const mpq_class factor = m[i][col] / m[col][col];
        for (int j = 0; j < 4; ++j)
          m[i][j] -= factor * m[col][j];
      }
    }
    for (int k = 0; k < 3; ++k)
      result[3 * axis + k] = m[k][3] / m[k][k];
  }
  return result;
}

// Whether v is a double nearest to q.
bool is_nearest(double v, const mpq_class& q) {
  const mpq_class error = abs(mpq_class(v) - q);
  for (double neighbour : {std::nextafter(v, -kInf), std::nextafter(v, kInf)})
    if (std::isfinite(neighbour) && abs(mpq_class(neighbour) - q) < error) return false;
  return true;
}

void expect_correctly_rounded(std::span<const Point2d, 3> from, std::span<const Point2d, 3> to) {
  auto m = affine_from_points(from, to);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const auto exact = exact_map(from, to);
  const double computed[6] = {(*m)(0, 0), (*m)(0, 1), (*m)(0, 2),
                              (*m)(1, 0), (*m)(1, 1), (*m)(1, 2)};
  for (int k = 0; k < 6; ++k)
    EXPECT_TRUE(is_nearest(computed[k], exact[k])) << "coefficient " << k;
  EXPECT_TRUE(is_affine(*m));
}

TEST(AffineFromPoints, ReproducesItsPoints) {
  Random random(12);
  for (int trial = 0; trial < 5000; ++trial) {
    const std::array<Point2d, 3> from{random.point(), random.point(), random.point()};
    const std::array<Point2d, 3> to{random.point(), random.point(), random.point()};
    auto m = affine_from_points(from, to);
    ASSERT_TRUE(m.ok());
    // The residual grows with the map's size: bound it by the coefficients' magnitude.
    double size = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j)
        size = std::fmax(size, std::fabs((*m)(i, j)));
    for (int i = 0; i < 3; ++i)
      expect_near(apply(*m, from[i]), to[i], 1e-12 * 400 * (1 + size));
  }
}

TEST(AffineFromPoints, CoefficientsAreCorrectlyRounded) {
  Random random(13);
  for (int trial = 0; trial < 3000; ++trial) {
    std::array<Point2d, 3> from, to;
    const bool integers = trial % 2 == 0;
    for (int i = 0; i < 3; ++i) {
      from[i] = integers ? random.integer_point(1000) : random.point();
      to[i] = integers ? random.integer_point(1000) : random.point();
    }
    if (orient2d(from[0], from[1], from[2]) == 0) continue;
    expect_correctly_rounded(from, to);
  }
}

TEST(AffineFromPoints, RepresentableSolutionsAreExact) {
  Random random(14);
  for (int trial = 0; trial < 3000; ++trial) {
    // A map with small dyadic coefficients, applied to integer points: the images are exact
    // and the solution is representable, so it must come back exactly.
    const Mat3 map = Mat3::affine(random.integer(-64, 64) / 8.0, random.integer(-64, 64) / 8.0,
                                  random.integer(-100, 100), random.integer(-64, 64) / 8.0,
                                  random.integer(-64, 64) / 8.0, random.integer(-100, 100));
    std::array<Point2d, 3> from{random.integer_point(500), random.integer_point(500),
                                random.integer_point(500)};
    if (orient2d(from[0], from[1], from[2]) == 0) continue;
    std::array<Point2d, 3> to;
    for (int i = 0; i < 3; ++i)
      to[i] = apply(map, from[i]);
    auto m = affine_from_points(from, to);
    ASSERT_TRUE(m.ok());
    EXPECT_EQ(*m, map);
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(apply(*m, from[i]), to[i]);
  }
}

TEST(AffineFromPoints, CollinearPointsAreAnError) {
  const std::array<Point2d, 3> to{{{0, 0}, {1, 0}, {0, 1}}};
  const std::array<Point2d, 3> line{{{0, 0}, {1, 1}, {2, 2}}};
  auto m = affine_from_points(line, to);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("collinear"), std::string::npos);
  const std::array<Point2d, 3> repeated{{{1, 1}, {1, 1}, {3, 4}}};
  EXPECT_FALSE(affine_from_points(repeated, to).ok());
  const std::array<Point2d, 3> bad{{{0, 0}, {kNaN, 0}, {0, 1}}};
  EXPECT_NE(affine_from_points(bad, to).error().message.find("from[1]"), std::string::npos);
  EXPECT_NE(affine_from_points(to, bad).error().message.find("to[1]"), std::string::npos);
}

TEST(AffineFromPoints, NearlyCollinearPointsSucceed) {
  const std::array<Point2d, 3> to{{{0, 0}, {1, 0}, {0, 1}}};
  // Off the line by one ulp.
  const std::array<Point2d, 3> hair{{{0, 0}, {1, 1}, {2, std::nextafter(2.0, 3.0)}}};
  expect_correctly_rounded(hair, to);
  // On y = 3x as decimals, but not as the doubles nearest to them.
  const std::array<Point2d, 3> decimals{{{0.1, 0.3}, {0.2, 0.6}, {0.3, 0.9}}};
  ASSERT_NE(orient2d(decimals[0], decimals[1], decimals[2]), 0);
  expect_correctly_rounded(decimals, to);
  // Random points pushed a few ulps off a line.
  Random random(15);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Point2d a = random.point(), b = random.point();
    const double t = random.uniform(-2, 2);
    Point2d c = a + t * (b - a);
    c.y = std::nextafter(c.y, random.integer(0, 1) ? kInf : -kInf);
    const std::array<Point2d, 3> from{a, b, c};
    if (orient2d(a, b, c) == 0) {
      EXPECT_FALSE(affine_from_points(from, to).ok());
      continue;
    }
    expect_correctly_rounded(from, to);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(AffineFromPoints, FastPathAgreesWithRationals) {
  // The exact-in-doubles path must give the rational path's bits whenever it answers.
  Random random(21);
  int fast = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::array<Point2d, 6> points;
    const int kind = trial % 4;
    for (Point2d& p : points) {
      switch (kind) {
        case 0:  // integers up to 2^16: every step provably exact
          p = random.integer_point(1 << 16);
          break;
        case 1:  // halves and quarters
          p = {random.integer(-4000, 4000) / 4.0, random.integer(-4000, 4000) / 4.0};
          break;
        case 2:  // large integers: some products are inexact
          p = {double(random.integer(-(1 << 30), 1 << 30)) * (1 << 10),
               double(random.integer(-(1 << 30), 1 << 30))};
          break;
        default:  // arbitrary doubles
          p = random.point();
          break;
      }
    }
    const std::span<const Point2d, 3> from(points.data(), 3), to(points.data() + 3, 3);
    if (orient2d(from[0], from[1], from[2]) == 0) continue;
    auto reference = detail::affine_from_points_rational(from, to);
    ASSERT_TRUE(reference.ok());
    auto quick = detail::affine_from_points_in_doubles(from, to);
    if (kind <= 1) {
      EXPECT_TRUE(quick.has_value()) << trial;
    }
    if (!quick) continue;
    ++fast;
    EXPECT_EQ(*quick, *reference) << trial;
    EXPECT_EQ(*affine_from_points(from, to), *reference);
  }
  EXPECT_GE(fast, 10000);  // all the grid cases; the large integers and arbitrary doubles decline
  // Decimal fractions are not on a grid the doubles can multiply exactly.
  const std::array<Point2d, 3> from{{{0.1, 0.3}, {0.7, 0.2}, {0.3, 0.9}}};
  const std::array<Point2d, 3> to{{{0.5, 0.1}, {0.2, 0.6}, {0.4, 0.4}}};
  EXPECT_FALSE(detail::affine_from_points_in_doubles(from, to).has_value());
  EXPECT_EQ(*affine_from_points(from, to), *detail::affine_from_points_rational(from, to));
}

TEST(AffineFromPoints, HugeCoefficientsAreAnError) {
  const std::array<Point2d, 3> from{{{0, 0}, {1e-300, 0}, {0, 1e-300}}};
  const std::array<Point2d, 3> to{{{0, 0}, {1e300, 0}, {0, 1e300}}};
  auto m = affine_from_points(from, to);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("too large"), std::string::npos);
}

// ---- inverse, decomposition, classification ------------------------------------------------

Mat3 random_affine(Random& random) {
  return Mat3::affine(random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(-50, 50),
                      random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(-50, 50));
}

TEST(Transform2d, InverseUndoesTheMap) {
  Random random(16);
  for (int trial = 0; trial < 5000; ++trial) {
    const Mat3 m = random_affine(random);
    auto inv = inverse(m);
    ASSERT_TRUE(inv.ok());
    EXPECT_TRUE(is_affine(*inv));
    const Point2d p = random.point();
    const double condition = 1 + 1 / std::fabs(m.determinant());
    expect_near(apply(*inv, apply(m, p)), p, 1e-11 * condition * 100);
  }
  EXPECT_EQ(*inverse(rotation(90, {2, 3})), rotation(-90, {2, 3}));
  EXPECT_EQ(*inverse(scaling({2, 4}, {1, 1})), scaling({0.5, 0.25}, {1, 1}));
  EXPECT_FALSE(inverse(Mat3::affine(1, 2, 3, 2, 4, 5)).ok());  // rows dependent
  EXPECT_FALSE(inverse(*scaling_along({1, 1}, 0)).ok());       // a projection
  EXPECT_FALSE(inverse(translation({kNaN, 0})).ok());
  // A projective matrix.
  Mat3 projective = Mat3::affine(2, 0, 1, 0, 1, 0);
  projective.m[2] = {0.5, 0, 1};
  auto inv = inverse(projective);
  ASSERT_TRUE(inv.ok());
  EXPECT_LT(max_difference(*inv * projective, Mat3::identity()), 1e-14);
}

TEST(Transform2d, DecomposeRecomposes) {
  Random random(17);
  for (int trial = 0; trial < 5000; ++trial) {
    Mat3 m = random_affine(random);
    if (trial % 5 == 1) m.m[0][0] = m.m[1][0] = 0;                   // singular, first column zero
    if (trial % 5 == 2) m = m * *scaling_along(random.vector(), 0);  // singular, rank one
    const AffineParts parts = decompose(m);
    EXPECT_GE(parts.scale.x, 0);
    EXPECT_GT(parts.rotation_degrees, -180 - 1e-12);
    EXPECT_LE(parts.rotation_degrees, 180);
    EXPECT_EQ(parts.reflection, classify(m, 0).determinant < 0);
    EXPECT_LT(max_difference(recompose(parts), m), 1e-13 * 100);
  }
}

TEST(Transform2d, DecomposeNamesTheParts) {
  const AffineParts r = decompose(rotation(90, {1, 0}));
  EXPECT_EQ(r.rotation_degrees, 90);
  EXPECT_EQ(r.scale, (Vec2d{1, 1}));
  EXPECT_EQ(r.shear, 0);
  EXPECT_EQ(r.translation, (Vec2d{1, -1}));
  const AffineParts s = decompose(*shear({1, 0}, 0.75));
  EXPECT_EQ(s.shear, 0.75);
  EXPECT_EQ(s.rotation_degrees, 0);
  const AffineParts f = decompose(*reflection({0, 0}, {0, 1}));  // x -> -x
  EXPECT_TRUE(f.reflection);
  EXPECT_LT(f.scale.y, 0);
  const Mat3 built = translation({3, 4}) * rotation(30) * scaling({2, 0.5}) * *shear({1, 0}, -0.25);
  const AffineParts b = decompose(built);
  EXPECT_NEAR(b.rotation_degrees, 30, 1e-12);
  EXPECT_NEAR(b.scale.x, 2, 1e-14);
  EXPECT_NEAR(b.scale.y, 0.5, 1e-14);
  EXPECT_NEAR(b.shear, -0.25, 1e-14);
  EXPECT_EQ(b.translation, (Vec2d{3, 4}));
}

TEST(Transform2d, ClassifyKnownMaps) {
  const AffineClass identity = classify(Mat3::identity(), 0);
  EXPECT_TRUE(identity.identity && identity.translation_only && identity.rigid &&
              identity.similarity && identity.conformal && identity.area_preserving &&
              identity.orientation_preserving);
  EXPECT_FALSE(identity.singular);

  const AffineClass moved = classify(translation({1, 2}));
  EXPECT_TRUE(moved.translation_only && moved.rigid && moved.conformal);
  EXPECT_FALSE(moved.identity);

  const AffineClass turned = classify(rotation(33, {5, 5}));
  EXPECT_TRUE(turned.rigid && turned.similarity && turned.conformal && turned.area_preserving &&
              turned.orientation_preserving);
  EXPECT_FALSE(turned.translation_only);
  EXPECT_NEAR(turned.scale, 1, 1e-15);

  const AffineClass mirrored = classify(*reflection({0, 1}, {3, 2}));
  EXPECT_TRUE(mirrored.rigid && mirrored.similarity && mirrored.area_preserving);
  EXPECT_FALSE(mirrored.conformal || mirrored.orientation_preserving);
  EXPECT_NEAR(mirrored.determinant, -1, 1e-15);

  const AffineClass grown = classify(scaling({2, 2}, {1, 1}));
  EXPECT_TRUE(grown.similarity && grown.conformal && grown.orientation_preserving);
  EXPECT_FALSE(grown.rigid || grown.area_preserving);
  EXPECT_EQ(grown.area_scale, 4);
  EXPECT_EQ(grown.scale, 2);

  // A similarity with a reflection keeps angles but reverses orientation.
  const AffineClass flipped_growth = classify(scaling({3, -3}));
  EXPECT_TRUE(flipped_growth.similarity);
  EXPECT_FALSE(flipped_growth.conformal || flipped_growth.orientation_preserving);
  EXPECT_EQ(flipped_growth.area_scale, 9);

  const AffineClass sheared = classify(*shear({1, 2}, 0.7));
  EXPECT_TRUE(sheared.area_preserving && sheared.orientation_preserving);
  EXPECT_FALSE(sheared.similarity || sheared.conformal || sheared.rigid);

  const AffineClass stretched = classify(*scaling_along({1, 1}, 3));
  EXPECT_FALSE(stretched.similarity || stretched.area_preserving);
  EXPECT_NEAR(stretched.area_scale, 3, 1e-15);

  const AffineClass projection = classify(*scaling_along({1, 1}, 0));
  EXPECT_TRUE(projection.singular);
  EXPECT_FALSE(projection.similarity || projection.orientation_preserving);
  EXPECT_TRUE(classify(Mat3::affine(0, 0, 1, 0, 0, 1)).singular);

  Mat3 perspective;
  perspective.m[2] = {0.1, 0, 1};
  const AffineClass projective = classify(perspective);
  EXPECT_FALSE(projective.affine || projective.conformal || projective.identity);

  // Tolerance: a shear by 1e-9 is rigid at tolerance 1e-8, not at 1e-12.
  const Mat3 rounded = Mat3::affine(1, 1e-9, 0, 0, 1, 0);
  EXPECT_TRUE(classify(rounded, 1e-8).rigid);
  EXPECT_FALSE(classify(rounded, 1e-12).rigid);
}

TEST(Transform2d, ClassifyAgreesWithMeasuredAngles) {
  // Over random maps: `similarity` holds exactly when the map keeps the angle between
  // random pairs of vectors; `conformal` when it also keeps the signed angle.
  Random random(18);
  for (int trial = 0; trial < 3000; ++trial) {
    Mat3 m;
    switch (trial % 3) {
      case 0:
        m = random_affine(random);
        break;
      case 1:
        m = rotation(random.uniform(-180, 180), random.point()) * scaling({2.5, 2.5});
        break;
      default:
        m = *reflection(random.point(), random.point()) * scaling({0.5, 0.5});
        break;
    }
    const AffineClass kind = classify(m, 1e-9);
    bool keeps_angles = true, keeps_signed_angles = true;
    for (int k = 0; k < 8; ++k) {
      const Vec2d u = random.vector(), v = random.vector();
      const Vec2d mu = apply(m, u), mv = apply(m, v);
      const double before = std::atan2(cross(u, v), dot(u, v));
      const double after = std::atan2(cross(mu, mv), dot(mu, mv));
      keeps_angles = keeps_angles && std::fabs(std::fabs(after) - std::fabs(before)) < 1e-9;
      keeps_signed_angles = keeps_signed_angles && std::fabs(after - before) < 1e-9;
    }
    EXPECT_EQ(kind.similarity, keeps_angles) << trial;
    EXPECT_EQ(kind.conformal, keeps_signed_angles) << trial;
  }
}

// ---- the notes' open question: is every conformal map affine? ------------------------------

// Jacobian of a map of the plane by central differences, as the linear part of a Mat3.
template <class F>
Mat3 jacobian(F f, Point2d p) {
  const double h = 1e-6;
  const Vec2d dx = (1 / (2 * h)) * (f(p + Vec2d{h, 0}) - f(p - Vec2d{h, 0}));
  const Vec2d dy = (1 / (2 * h)) * (f(p + Vec2d{0, h}) - f(p - Vec2d{0, h}));
  return Mat3::affine(dx.x, dy.x, 0, dx.y, dy.y, 0);
}

TEST(ConformalMaps, SquareAndExponentialKeepAnglesButAreNotAffine) {
  // z -> z^2 and z -> exp(z) on the complex plane.
  auto square = [](Point2d p) { return Point2d{p.x * p.x - p.y * p.y, 2 * p.x * p.y}; };
  auto exponential = [](Point2d p) {
    return Point2d{std::exp(p.x) * std::cos(p.y), std::exp(p.x) * std::sin(p.y)};
  };
  Random random(19);
  for (int trial = 0; trial < 2000; ++trial) {
    const Point2d p = random.point(2);
    if (length(p - Point2d{0, 0}) < 0.1) continue;  // z^2 is not conformal at 0
    for (int which = 0; which < 2; ++which) {
      const Mat3 j = which == 0 ? jacobian(square, p) : jacobian(exponential, p);
      // Locally conformal: the linear approximation keeps angles and orientation.
      const AffineClass local = classify(j, 1e-6);
      EXPECT_TRUE(local.conformal) << which;
      // Not affine: an affine map's Jacobian is the same everywhere, and the affine map
      // through three images misses a fourth.
      const Point2d q = random.point(2);
      const Mat3 jq = which == 0 ? jacobian(square, q) : jacobian(exponential, q);
      EXPECT_GT(max_difference(j, jq), 1e-3 * length(p - q));
      const std::array<Point2d, 3> from{p, p + Vec2d{0.5, 0}, p + Vec2d{0, 0.5}};
      std::array<Point2d, 3> to;
      for (int i = 0; i < 3; ++i)
        to[i] = which == 0 ? square(from[i]) : exponential(from[i]);
      auto through_three = affine_from_points(from, to);
      ASSERT_TRUE(through_three.ok());
      const Point2d fourth = p + Vec2d{0.5, 0.5};
      const Point2d actual = which == 0 ? square(fourth) : exponential(fourth);
      EXPECT_GT(distance(apply(*through_three, fourth), actual), 1e-3);
    }
  }
  // And the converse direction of the question: affine maps need not be conformal.
  EXPECT_FALSE(classify(*shear({1, 0}, 1)).conformal);
}

TEST(Transform2d, DotAndPerpendicular) {
  Random random(20);
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec2d v = random.vector(), w = random.vector();
    const Vec2d iv{std::round(v.x * 1000), std::round(v.y * 1000)};
    EXPECT_EQ(dot(iv, perp(iv)), 0);  // perpendicular
    EXPECT_EQ(perp(perp(iv)), -iv);   // two quarter turns
    EXPECT_EQ(perp(iv), apply(rotation(90), iv));
    EXPECT_NEAR(dot(v, w),
                length(v) * length(w) * std::cos(std::atan2(w.y, w.x) - std::atan2(v.y, v.x)),
                1e-9);
    EXPECT_NEAR(cross(v, w), dot(perp(v), w), 1e-12);
  }
}

}  // namespace
}  // namespace rastrum::geometry

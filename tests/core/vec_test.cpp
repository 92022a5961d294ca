#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rastrum/core/color.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum {
namespace {

TEST(Vec, PointAndVectorAlgebra) {
  Point2d p{1, 2}, q{4, 6};
  Vec2d v = q - p;
  EXPECT_EQ(v, (Vec2d{3, 4}));
  EXPECT_EQ(p + v, q);
  EXPECT_EQ(length(v), 5);
  EXPECT_EQ(dot(v, perp(v)), 0);
  EXPECT_EQ(perp(Vec2d{1, 0}), (Vec2d{0, 1}));  // a quarter turn counter-clockwise
  EXPECT_EQ(cross(Vec2d{1, 0}, Vec2d{0, 1}), 1);
  Vec3d x{1, 0, 0}, y{0, 1, 0};
  EXPECT_EQ(cross(x, y), (Vec3d{0, 0, 1}));
  EXPECT_EQ(dot(cross(Vec3d{1, 2, 3}, Vec3d{-4, 5, 0.5}), Vec3d{1, 2, 3}), 0);
}

TEST(Mat3, AffineCompositionMatchesSequentialApplication) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int t = 0; t < 1000; ++t) {
    Mat3 a = Mat3::affine(u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
    Mat3 b = Mat3::affine(u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
    Point2d p{u(rng), u(rng)};
    Point2d seq = a.apply(b.apply(p)), comp = (a * b).apply(p);
    EXPECT_NEAR(seq.x, comp.x, 1e-12);
    EXPECT_NEAR(seq.y, comp.y, 1e-12);
    EXPECT_NEAR((a * b).determinant(), a.determinant() * b.determinant(), 1e-9);
    // Vectors ignore translation.
    Vec2d v{u(rng), u(rng)};
    Vec2d av = a.apply(v);
    Point2d d = a.apply(Point2d{0, 0} + v);
    Point2d o = a.apply(Point2d{0, 0});
    EXPECT_NEAR(av.x, d.x - o.x, 1e-12);
    EXPECT_NEAR(av.y, d.y - o.y, 1e-12);
  }
  EXPECT_EQ(Mat3::identity() * Mat3::affine(1, 2, 3, 4, 5, 6), Mat3::affine(1, 2, 3, 4, 5, 6));
}

TEST(Mat4, ProductAndTranspose) {
  Mat4 t;
  t.m[0][3] = 2, t.m[1][3] = 3, t.m[2][3] = 4;  // translation
  EXPECT_EQ(t.apply(Point3d{1, 1, 1}), (Point3d{3, 4, 5}));
  EXPECT_EQ(t.apply(Vec3d{1, 1, 1}), (Vec3d{1, 1, 1}));
  EXPECT_EQ((t * Mat4::identity()), t);
  EXPECT_EQ(t.transposed().transposed(), t);
  Mat4 p;  // w = z: a perspective divide
  p.m[3] = {0, 0, 1, 0};
  EXPECT_EQ(p.apply(Point3d{2, 4, 2}), (Point3d{1, 2, 1}));
}

TEST(Color, SourceOverBlending) {
  Rgba8 dst{0, 0, 0, 255};
  EXPECT_EQ(blend_over({255, 255, 255, 255}, dst), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(blend_over({255, 255, 255, 0}, dst), dst);
  EXPECT_EQ(blend_over({255, 0, 100, 128}, dst), (Rgba8{128, 0, 50, 255}));
  // Brute force against the real-valued formula over many inputs.
  for (int a = 1; a < 255; a += 7)
    for (int s = 0; s < 256; s += 15)
      for (int d = 0; d < 256; d += 17) {
        Rgba8 r =
            blend_over({std::uint8_t(s), 0, 0, std::uint8_t(a)}, {std::uint8_t(d), 0, 0, 255});
        double want = (s * a + d * (255.0 - a)) / 255.0;
        EXPECT_LE(std::fabs(r.r - want), 0.5 + 1e-9) << s << " " << d << " " << a;
        EXPECT_EQ(r.a, 255);
      }
  EXPECT_EQ(to_rgba8(to_float(Rgba8{1, 2, 3, 4})), (Rgba8{1, 2, 3, 4}));
}

}  // namespace
}  // namespace rastrum

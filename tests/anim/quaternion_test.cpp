// Quaternions against render3d's glRotate matrix and glm, matrix round trips (angles near
// 180 degrees included), slerp's unit length, constant angular speed, shortest arc and
// endpoints, and dual quaternions of rigid transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rastrum/anim/quaternion.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::anim {
namespace {

constexpr double kPi = std::numbers::pi;

Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  return normalized({g(rng), g(rng), g(rng), g(rng)});
}

Vec3d random_axis(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  return {g(rng), g(rng), g(rng)};
}

double max_diff(const Mat4& a, const Mat4& b) {
  double d = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      d = std::max(d, std::abs(a.m[r][c] - b.m[r][c]));
  return d;
}

// The angle between two unit quaternions as 4-vectors, stable near 0 and pi:
// 2 atan2(|a - b|, |a + b|).
double arc(const Quat& a, const Quat& b) {
  const Quat d{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
  const Quat s{a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
  return 2 * std::atan2(norm(d), norm(s));
}

Quat negated(const Quat& q) {
  return {-q.w, -q.x, -q.y, -q.z};
}

// The same rotation: q2 = +-q1.
double rotation_distance(const Quat& a, const Quat& b) {
  return std::min(norm({a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}),
                  norm({a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}));
}

TEST(Quaternion, FromAxisAngleIsGlRotate) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> deg(-720, 720);
  for (int i = 0; i < 5000; ++i) {
    const Vec3d axis = random_axis(rng);
    const double a = deg(rng);
    const auto gl = render3d::gl_rotate(a, axis.x, axis.y, axis.z);
    ASSERT_TRUE(gl.ok());
    const Quat q = from_axis_angle(a, axis);
    EXPECT_NEAR(norm(q), 1, 1e-14);
    ASSERT_LT(max_diff(to_matrix(q), *gl), 1e-13) << a;
    // rotate() agrees with the matrix.
    const Vec3d v = random_axis(rng);
    const Vec3d r = rotate(q, v), m = gl->apply(v);
    ASSERT_NEAR(r.x, m.x, 1e-12);
    ASSERT_NEAR(r.y, m.y, 1e-12);
    ASSERT_NEAR(r.z, m.z, 1e-12);
  }
  EXPECT_EQ(from_axis_angle(30, {0, 0, 0}), Quat{});
}

TEST(Quaternion, MatrixAgreesWithGlm) {
  std::mt19937 rng(2);
  for (int i = 0; i < 2000; ++i) {
    const Quat q = random_rotation(rng);
    const glm::dmat3 g = glm::mat3_cast(glm::dquat(q.w, q.x, q.y, q.z));
    const Mat4 m = to_matrix(q);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(m.m[r][c], g[c][r], 1e-14);
    // The Hamilton product is composition: (a b) v = a (b v).
    const Quat b = random_rotation(rng);
    ASSERT_LT(max_diff(to_matrix(q * b), to_matrix(q) * to_matrix(b)), 1e-14);
  }
}

TEST(Quaternion, FromRotationMatrixRoundTrips) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> small(0, 1e-3);
  std::uniform_real_distribution<double> tiny_exp(-12, -2);
  double worst = 0;
  for (int i = 0; i < 6000; ++i) {
    Quat q;
    if (i % 3 == 0) {
      q = random_rotation(rng);
    } else if (i % 3 == 1) {
      // Within 10^-12 .. 10^-2 radians of a half turn, about a random axis.
      const double eps = std::pow(10.0, tiny_exp(rng));
      q = from_axis_angle((kPi - eps) * 180 / kPi, random_axis(rng));
    } else {
      // Exact half turns and small angles, where the trace is extreme.
      q = i % 2 ? from_axis_angle(180, random_axis(rng))
                : from_axis_angle(small(rng) * 180 / kPi, random_axis(rng));
    }
    const Mat4 m = to_matrix(q);
    const Quat back = from_rotation_matrix(m);
    EXPECT_NEAR(norm(back), 1, 1e-14);
    worst = std::max(worst, rotation_distance(q, back));
    ASSERT_LT(max_diff(to_matrix(back), m), 1e-13) << i;
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(Quaternion, FromRotationMatrixAxisAlignedHalfTurns) {
  for (const Vec3d axis : {Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}, Vec3d{1, 1, 0}}) {
    const Quat q = from_axis_angle(180, axis);
    EXPECT_LT(rotation_distance(from_rotation_matrix(to_matrix(q)), q), 1e-15);
  }
  EXPECT_EQ(from_rotation_matrix(Mat4::identity()), Quat{});
}

TEST(Slerp, UnitLengthAndConstantAngularSpeed) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 5000; ++i) {
    const Quat a = random_rotation(rng);
    const Quat b = random_rotation(rng);
    const Quat bb = dot(a, b) < 0 ? negated(b) : b;  // the shortest arc's end
    const double total = arc(a, bb);
    for (int s = 0; s < 4; ++s) {
      const double u = unit(rng);
      const Quat q = slerp(a, b, u);
      ASSERT_NEAR(norm(q), 1, 1e-14);
      // Constant speed: the arc from a is u times the whole arc, and the rest to b.
      ASSERT_NEAR(arc(a, q), u * total, 1e-12) << i;
      ASSERT_NEAR(arc(q, bb), (1 - u) * total, 1e-12) << i;
    }
  }
}

TEST(Slerp, TakesTheShortestArc) {
  std::mt19937 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const Quat a = random_rotation(rng);
    Quat b = random_rotation(rng);
    if (dot(a, b) > 0) b = negated(b);  // b on the far hemisphere
    // The path through -b: never more than a quarter turn of the 4-sphere from a, so the
    // rotation turns by at most 180 degrees.
    for (double u : {0.25, 0.5, 0.75}) {
      const Quat q = slerp(a, b, u);
      ASSERT_GE(dot(a, q), 0);
      ASSERT_LT(rotation_distance(q, slerp(a, negated(b), u)), 1e-14);
      ASSERT_LE(arc(a, q), kPi / 2 + 1e-12);
    }
  }
}

TEST(Slerp, EndpointsAreTheInputs) {
  std::mt19937 rng(6);
  for (int i = 0; i < 2000; ++i) {
    const Quat a = random_rotation(rng);
    const Quat b = random_rotation(rng);
    const Quat q0 = slerp(a, b, 0), q1 = slerp(a, b, 1);
    ASSERT_LT(norm({q0.w - a.w, q0.x - a.x, q0.y - a.y, q0.z - a.z}), 1e-14);
    const Quat bb = dot(a, b) < 0 ? negated(b) : b;
    ASSERT_LT(norm({q1.w - bb.w, q1.x - bb.x, q1.y - bb.y, q1.z - bb.z}), 1e-14);
  }
}

TEST(Slerp, NearlyEqualInputsFallBackToNormalisedLerp) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> tiny_exp(-9, -2);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const Quat a = random_rotation(rng);
    // b a few hundredths of a radian or less from a (dot > 0.9995 for the smaller ones).
    const double angle = std::pow(10.0, tiny_exp(rng));
    const Quat b = from_axis_angle(angle * 180 / kPi, random_axis(rng)) * a;
    const double total = arc(a, b);
    const double u = unit(rng);
    const Quat q = slerp(a, b, u);
    ASSERT_NEAR(norm(q), 1, 1e-14);
    // Normalised lerp leaves the constant-speed arc by about total^3 u (1 - u) (1 - 2u) / 6,
    // below total^3 / 4 (and rounding).
    ASSERT_NEAR(arc(a, q), u * total, total * total * total / 4 + 1e-14) << angle;
    // Finite and no worse than the neighbours for equal inputs.
    const Quat same = slerp(a, a, u);
    ASSERT_LT(norm({same.w - a.w, same.x - a.x, same.y - a.y, same.z - a.z}), 1e-15);
  }
}

TEST(DualQuaternion, ToMatrixOfRigidIsTheRigidMatrix) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> t(-10, 10);
  for (int i = 0; i < 3000; ++i) {
    const Quat q = random_rotation(rng);
    const Vec3d tr{t(rng), t(rng), t(rng)};
    const Mat4 expected = render3d::translation(tr) * to_matrix(q);
    const DualQuat dq = dual_from_rigid(q, tr);
    ASSERT_LT(max_diff(to_matrix(dq), expected), 1e-13);
    // -dq is the same motion; a scaled dual quaternion too (to_matrix divides by |real|).
    const DualQuat neg{negated(dq.real), negated(dq.dual)};
    ASSERT_LT(max_diff(to_matrix(neg), expected), 1e-13);
    const DualQuat scaled{{3 * dq.real.w, 3 * dq.real.x, 3 * dq.real.y, 3 * dq.real.z},
                          {3 * dq.dual.w, 3 * dq.dual.x, 3 * dq.dual.y, 3 * dq.dual.z}};
    ASSERT_LT(max_diff(to_matrix(scaled), expected), 1e-13);
  }
}

}  // namespace
}  // namespace rastrum::anim

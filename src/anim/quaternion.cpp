// Quaternion arithmetic, slerp and dual quaternions.
#include "rastrum/anim/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rastrum::anim {

Quat operator*(const Quat& a, const Quat& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quat conjugate(const Quat& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

double dot(const Quat& a, const Quat& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

double norm(const Quat& q) {
  return std::sqrt(dot(q, q));
}

Quat normalized(const Quat& q) {
  const double n = norm(q);
  if (!(n > 0) || !std::isfinite(n)) return {};
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

Quat from_axis_angle(double degrees, Vec3d axis) {
  const double length = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  if (!(length > 0)) return {};
  const double half = degrees * std::numbers::pi / 360;
  const double s = std::sin(half) / length;
  return {std::cos(half), axis.x * s, axis.y * s, axis.z * s};
}

Quat from_rotation_matrix(const Mat4& m) {
  // Shepperd: take the largest of 4w^2, 4x^2, 4y^2, 4z^2 as the divisor, never a small one.
  const double trace = m.m[0][0] + m.m[1][1] + m.m[2][2];
  Quat q;
  if (trace >= m.m[0][0] && trace >= m.m[1][1] && trace >= m.m[2][2]) {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + trace));
    q = {s / 4, (m.m[2][1] - m.m[1][2]) / s, (m.m[0][2] - m.m[2][0]) / s,
         (m.m[1][0] - m.m[0][1]) / s};
  } else if (m.m[0][0] >= m.m[1][1] && m.m[0][0] >= m.m[2][2]) {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + m.m[0][0] - m.m[1][1] - m.m[2][2]));
    q = {(m.m[2][1] - m.m[1][2]) / s, s / 4, (m.m[0][1] + m.m[1][0]) / s,
         (m.m[0][2] + m.m[2][0]) / s};
  } else if (m.m[1][1] >= m.m[2][2]) {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + m.m[1][1] - m.m[0][0] - m.m[2][2]));
    q = {(m.m[0][2] - m.m[2][0]) / s, (m.m[0][1] + m.m[1][0]) / s, s / 4,
         (m.m[1][2] + m.m[2][1]) / s};
  } else {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + m.m[2][2] - m.m[0][0] - m.m[1][1]));
    q = {(m.m[1][0] - m.m[0][1]) / s, (m.m[0][2] + m.m[2][0]) / s, (m.m[1][2] + m.m[2][1]) / s,
         s / 4};
  }
  return normalized(q);
}

Mat4 to_matrix(const Quat& q) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Mat4 r;
  r.m[0] = {1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy), 0};
  r.m[1] = {2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx), 0};
  r.m[2] = {2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy), 0};
  return r;
}

Vec3d rotate(const Quat& q, Vec3d v) {
  // v + 2 u x (u x v + w v), with u the vector part: two cross products, no matrix.
  const Vec3d u{q.x, q.y, q.z};
  auto cross = [](Vec3d a, Vec3d b) {
    return Vec3d{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  const Vec3d t = cross(u, v) + q.w * v;
  return v + 2.0 * cross(u, t);
}

Quat slerp(const Quat& a, const Quat& b_in, double u) {
  Quat b = b_in;
  double c = dot(a, b);
  if (c < 0) {
    b = {-b.w, -b.x, -b.y, -b.z};
    c = -c;
  }
  double ka, kb;
  if (c > 0.9995) {
    // sin(theta) is tiny: lerp, normalised below, is within 1e-7 of the arc.
    ka = 1 - u;
    kb = u;
  } else {
    const double theta = std::acos(std::min(c, 1.0));
    const double s = std::sin(theta);
    ka = std::sin((1 - u) * theta) / s;
    kb = std::sin(u * theta) / s;
  }
  return normalized(
      {ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z});
}

DualQuat dual_from_rigid(const Quat& rotation, Vec3d t) {
  const Quat d = Quat{0, t.x, t.y, t.z} * rotation;
  return {rotation, {0.5 * d.w, 0.5 * d.x, 0.5 * d.y, 0.5 * d.z}};
}

Mat4 to_matrix(const DualQuat& dq) {
  const double n = norm(dq.real);
  if (!(n > 0)) return Mat4::identity();
  const Quat r{dq.real.w / n, dq.real.x / n, dq.real.y / n, dq.real.z / n};
  const Quat d{dq.dual.w / n, dq.dual.x / n, dq.dual.y / n, dq.dual.z / n};
  // t = 2 d conj(r); the scalar part of d conj(r) is dropped, which removes the component
  // of d along r that a blend leaves behind.
  const Quat t = d * conjugate(r);
  Mat4 m = to_matrix(r);
  m.m[0][3] = 2 * t.x;
  m.m[1][3] = 2 * t.y;
  m.m[2][3] = 2 * t.z;
  return m;
}

}  // namespace rastrum::anim

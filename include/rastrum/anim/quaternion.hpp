// Unit quaternions for rotations: conversions, products and spherical linear
// interpolation (slerp), and dual quaternions for rigid transforms (dual-quaternion
// skinning blends these).
#pragma once

#include "rastrum/core/vec.hpp"

namespace rastrum::anim {

// w + x i + y j + z k. A rotation by angle a about the unit axis u is
// (cos(a/2), sin(a/2) u); q and -q are the same rotation.
struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
  friend constexpr bool operator==(const Quat&, const Quat&) = default;
};

Quat operator*(const Quat& a, const Quat& b);  // the Hamilton product: b first, then a
Quat conjugate(const Quat& q);
double dot(const Quat& a, const Quat& b);
double norm(const Quat& q);
// q / |q|; the identity for a zero (or non-finite) quaternion.
Quat normalized(const Quat& q);

// The rotation by `degrees` counter-clockwise about `axis` (nonzero; normalised here), as
// glRotate; the identity for a zero axis.
Quat from_axis_angle(double degrees, Vec3d axis);
// The rotation part of a matrix whose upper 3x3 block is a rotation (orthonormal,
// determinant +1), by Shepperd's method (stable for every angle).
Quat from_rotation_matrix(const Mat4& m);
Mat4 to_matrix(const Quat& unit);
Vec3d rotate(const Quat& unit, Vec3d v);

// The shortest-arc spherical interpolation between unit quaternions a (u = 0) and b
// (u = 1): b is negated first when dot(a, b) < 0. The result has unit length and turns
// at constant angular speed in u; nearly equal inputs fall back to normalised linear
// interpolation, where slerp's formula loses precision.
Quat slerp(const Quat& a, const Quat& b, double u);

// A rigid transform x -> R x + t as a dual quaternion real + eps dual, with
// dual = 0.5 (0, t) real.
struct DualQuat {
  Quat real{1, 0, 0, 0};
  Quat dual{0, 0, 0, 0};
};
DualQuat dual_from_rigid(const Quat& rotation, Vec3d translation);
// The rigid transform a unit dual quaternion stands for, as a matrix. Blends
// (sum w_i q_i) are divided by |real| first, as dual-quaternion skinning does.
Mat4 to_matrix(const DualQuat& dq);

}  // namespace rastrum::anim

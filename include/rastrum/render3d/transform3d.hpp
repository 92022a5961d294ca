// Transformations of 3D space as 4x4 homogeneous matrices, and OpenGL's fixed-function
// matrices (GL 1.5 glTranslate, glRotate, glScale, glFrustum, glOrtho; GLU gluPerspective,
// gluLookAt; glViewport, glDepthRange).
//
// Conventions: double precision, column vectors, p' = M p. `Mat4::m[r][c]` is row r,
// column c of the mathematical matrix. OpenGL stores the same matrix column-major
// (element c * 4 + r); `to_column_major` and `from_column_major` convert. Vec3d, Point3d
// and Mat4 (with *, identity, transposed, apply) are the core types of core/vec.hpp.
// Post-multiplying (M * T, as glMultMatrix does) applies T first.
#pragma once

#include <array>
#include <optional>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::render3d {

// Homogeneous coordinates (x, y, z, w): w = 1 for a point, 0 for a direction.
struct Vec4 {
  double x{}, y{}, z{}, w{};
  friend constexpr bool operator==(Vec4, Vec4) = default;
};

constexpr Vec4 homogeneous(Point3d p) {
  return {p.x, p.y, p.z, 1.0};
}
constexpr Vec4 homogeneous(Vec3d v) {
  return {v.x, v.y, v.z, 0.0};
}
// (x/w, y/w, z/w): the perspective divide.
constexpr Point3d project(Vec4 h) {
  return {h.x / h.w, h.y / h.w, h.z / h.w};
}

// M h, all four rows.
Vec4 apply(const Mat4& m, Vec4 h);

// OpenGL's memory order: element c * 4 + r holds row r, column c.
std::array<double, 16> to_column_major(const Mat4& m);
Mat4 from_column_major(const std::array<double, 16>& elements);

double determinant(const Mat4& m);
// adj(M) / det(M) from the cofactors; nullopt when det(M) is zero or the result is not
// finite.
std::optional<Mat4> inverse(const Mat4& m);

// The notes' "special matrix" of v: cross_matrix(v) w == cross(v, w), i.e.
// [[0, -vz, vy], [vz, 0, -vx], [-vy, vx, 0]] in the upper 3x3.
Mat4 cross_matrix(Vec3d v);

// Upper 3x3 is I, last column (t, 1).
Mat4 translation(Vec3d t);
// diag(s, s, s, 1).
Mat4 scaling(double s);
// diag(sx, sy, sz, 1).
Mat4 scaling(double sx, double sy, double sz);
// Scale by k along the unit vector u, fixing the plane through the origin normal to u:
// I + (k - 1) u u^T.
Mat4 scaling_along(Vec3d unit_direction, double k);
// Rotation by theta radians (right-handed about the direction) about the axis through
// `point` with unit direction u. Rodrigues: R = cos(theta) I + sin(theta) [u]x +
// (1 - cos(theta)) u u^T, conjugated by the translation to `point`.
Mat4 rotation(Point3d point, Vec3d unit_direction, double theta);
// Mirror in the plane through `point` with unit normal n: q' = q - 2 ((q - o) . n) n,
// which is scaling_along(n, -1) about the plane.
Mat4 mirror(Point3d point, Vec3d unit_normal);
// Orthogonal projection onto the plane through `point` with normal n (any nonzero length):
// q' = q - ((q - o) . n / n . n) n.
Mat4 orthographic_projection(Point3d point, Vec3d normal);
// Central projection from the eye e onto the plane through o with normal n: q maps to the
// point where line e q meets the plane, e + (d / ((q - e) . n)) (q - e) with
// d = (o - e) . n. Homogeneous form: upper 3x3 d I + e n^T, last column
// (-(o . n) e, -e . n), bottom row (n^T, -e . n), so w = (q - e) . n; divide by w
// (`project`). Points whose line to e is parallel to the plane get w = 0 (no image).
// Errors: e on the plane, n zero.
Result<Mat4> perspective_projection(Point3d eye, Point3d point, Vec3d normal);

// glTranslate(x, y, z).
Mat4 gl_translate(double x, double y, double z);
// glRotate(angle_deg, x, y, z): the axis is normalised; error when it is zero or not finite.
Result<Mat4> gl_rotate(double angle_deg, double x, double y, double z);
// glScale(x, y, z).
Mat4 gl_scale(double x, double y, double z);
// glFrustum: [[2n/(r-l), 0, A, 0], [0, 2n/(t-b), B, 0], [0, 0, C, D], [0, 0, -1, 0]] with
// A = (r+l)/(r-l), B = (t+b)/(t-b), C = -(f+n)/(f-n), D = -2fn/(f-n).
// Errors: n <= 0, f <= 0, l == r, b == t, n == f.
Result<Mat4> gl_frustum(double l, double r, double b, double t, double n, double f);
// glOrtho: diag(2/(r-l), 2/(t-b), -2/(f-n), 1) with last column
// (-(r+l)/(r-l), -(t+b)/(t-b), -(f+n)/(f-n), 1). Errors: l == r, b == t, n == f.
Result<Mat4> gl_ortho(double l, double r, double b, double t, double n, double f);
// gluPerspective: with g = cot(fovy/2), [[g/aspect, 0, 0, 0], [0, g, 0, 0],
// [0, 0, (f+n)/(n-f), 2fn/(n-f)], [0, 0, -1, 0]]. Errors: fovy outside (0, 180),
// aspect == 0, n <= 0, f <= 0, n == f.
Result<Mat4> glu_perspective(double fovy_deg, double aspect, double n, double f);
// gluLookAt: F = normalize(center - eye), s = normalize(F x up), u = s x F; rows
// (s, 0), (u, 0), (-F, 0), (0, 0, 0, 1) times glTranslate(-eye). Errors: eye == center,
// up parallel to the view direction.
Result<Mat4> glu_look_at(Point3d eye, Point3d center, Vec3d up);

// glViewport(x0, y0, width, height) applied to normalised device coordinates:
// x_w = (x_ndc + 1) width / 2 + x0, y_w = (y_ndc + 1) height / 2 + y0.
struct Viewport {
  double x0 = 0, y0 = 0, width = 0, height = 0;
};
// glDepthRange(n, f): z_w = (f - n) / 2 z_ndc + (n + f) / 2.
struct DepthRange {
  double near_value = 0, far_value = 1;
};
Point3d ndc_to_window(Point3d ndc, const Viewport& viewport, const DepthRange& depth);

}  // namespace rastrum::render3d

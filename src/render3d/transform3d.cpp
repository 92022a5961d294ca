#include "rastrum/render3d/transform3d.hpp"

#include <cmath>
#include <numbers>

namespace rastrum::render3d {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Mat4 zero_matrix() {
  Mat4 r;
  for (auto& row : r.m)
    row.fill(0.0);
  return r;
}

// The affine map whose upper 3x3 is scalar * I + outer_scale * a b^T.
Mat4 linear_part(double scalar, double outer_scale, Vec3d a, Vec3d b) {
  const std::array<double, 3> av{a.x, a.y, a.z};
  const std::array<double, 3> bv{b.x, b.y, b.z};
  Mat4 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.m[i][j] = (i == j ? scalar : 0.0) + outer_scale * av[i] * bv[j];
  return r;
}

// Conjugates a linear map by the translation to `origin`: T(o) L T(-o).
Mat4 about_point(const Mat4& linear, Point3d origin) {
  const Vec3d o{origin.x, origin.y, origin.z};
  return translation(o) * linear * translation(-o);
}

// The 3x3 minor of m without row `row` and column `col`.
double minor3(const Mat4& m, int row, int col) {
  std::array<int, 3> rows{}, cols{};
  for (int i = 0, k = 0; i < 4; ++i)
    if (i != row) rows[k++] = i;
  for (int j = 0, k = 0; j < 4; ++j)
    if (j != col) cols[k++] = j;
  auto e = [&](int i, int j) { return m.m[rows[i]][cols[j]]; };
  return e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) -
         e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0)) +
         e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0));
}

double cofactor(const Mat4& m, int row, int col) {
  const double sign = ((row + col) % 2 == 0) ? 1.0 : -1.0;
  return sign * minor3(m, row, col);
}

}  // namespace

Vec4 apply(const Mat4& m, Vec4 h) {
  const std::array<double, 4> in{h.x, h.y, h.z, h.w};
  std::array<double, 4> out{};
  for (int i = 0; i < 4; ++i)
    out[i] = m.m[i][0] * in[0] + m.m[i][1] * in[1] + m.m[i][2] * in[2] + m.m[i][3] * in[3];
  return {out[0], out[1], out[2], out[3]};
}

std::array<double, 16> to_column_major(const Mat4& m) {
  std::array<double, 16> e{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      e[c * 4 + r] = m.m[r][c];
  return e;
}

Mat4 from_column_major(const std::array<double, 16>& elements) {
  Mat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      m.m[r][c] = elements[c * 4 + r];
  return m;
}

double determinant(const Mat4& m) {
  double det = 0.0;
  for (int j = 0; j < 4; ++j)
    det += m.m[0][j] * cofactor(m, 0, j);
  return det;
}

std::optional<Mat4> inverse(const Mat4& m) {
  Mat4 adjugate;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      adjugate.m[j][i] = cofactor(m, i, j);
  double det = 0.0;
  for (int j = 0; j < 4; ++j)
    det += m.m[0][j] * adjugate.m[j][0];
  if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
  const double inv_det = 1.0 / det;
  for (auto& row : adjugate.m)
    for (double& x : row) {
      x *= inv_det;
      if (!std::isfinite(x)) return std::nullopt;
    }
  return adjugate;
}

Mat4 cross_matrix(Vec3d v) {
  Mat4 r = zero_matrix();
  r.m[0][1] = -v.z;
  r.m[0][2] = v.y;
  r.m[1][0] = v.z;
  r.m[1][2] = -v.x;
  r.m[2][0] = -v.y;
  r.m[2][1] = v.x;
  r.m[3][3] = 1.0;
  return r;
}

Mat4 translation(Vec3d t) {
  Mat4 r;
  r.m[0][3] = t.x;
  r.m[1][3] = t.y;
  r.m[2][3] = t.z;
  return r;
}

Mat4 scaling(double s) {
  return scaling(s, s, s);
}

Mat4 scaling(double sx, double sy, double sz) {
  Mat4 r;
  r.m[0][0] = sx;
  r.m[1][1] = sy;
  r.m[2][2] = sz;
  return r;
}

Mat4 scaling_along(Vec3d unit_direction, double k) {
  return linear_part(1.0, k - 1.0, unit_direction, unit_direction);
}

Mat4 rotation(Point3d point, Vec3d unit_direction, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Mat4 r = linear_part(c, 1.0 - c, unit_direction, unit_direction);
  const Mat4 k = cross_matrix(unit_direction);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.m[i][j] += s * k.m[i][j];
  return about_point(r, point);
}

Mat4 mirror(Point3d point, Vec3d unit_normal) {
  return about_point(scaling_along(unit_normal, -1.0), point);
}

Mat4 orthographic_projection(Point3d point, Vec3d normal) {
  return about_point(linear_part(1.0, -1.0 / dot(normal, normal), normal, normal), point);
}

Result<Mat4> perspective_projection(Point3d eye, Point3d point, Vec3d normal) {
  if (dot(normal, normal) == 0.0) return make_error("perspective_projection: zero plane normal");
  const Vec3d e{eye.x, eye.y, eye.z};
  const Vec3d o{point.x, point.y, point.z};
  const double d = dot(o - e, normal);
  if (d == 0.0) return make_error("perspective_projection: the eye lies on the plane");
  Mat4 r = linear_part(d, 1.0, e, normal);
  const double on = dot(o, normal);
  r.m[0][3] = -on * e.x;
  r.m[1][3] = -on * e.y;
  r.m[2][3] = -on * e.z;
  r.m[3] = {normal.x, normal.y, normal.z, -dot(e, normal)};
  return r;
}

Mat4 gl_translate(double x, double y, double z) {
  return translation({x, y, z});
}

Result<Mat4> gl_rotate(double angle_deg, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0.0) || !std::isfinite(len))
    return make_error("gl_rotate: the axis must be nonzero and finite");
  return rotation({0, 0, 0}, {x / len, y / len, z / len}, angle_deg * kDegree);
}

Mat4 gl_scale(double x, double y, double z) {
  return scaling(x, y, z);
}

Result<Mat4> gl_frustum(double l, double r, double b, double t, double n, double f) {
  if (!(n > 0.0) || !(f > 0.0)) return make_error("gl_frustum: near and far must be positive");
  if (l == r || b == t || n == f)
    return make_error("gl_frustum: left == right, bottom == top or near == far");
  Mat4 m = zero_matrix();
  m.m[0][0] = 2.0 * n / (r - l);
  m.m[0][2] = (r + l) / (r - l);
  m.m[1][1] = 2.0 * n / (t - b);
  m.m[1][2] = (t + b) / (t - b);
  m.m[2][2] = -(f + n) / (f - n);
  m.m[2][3] = -2.0 * f * n / (f - n);
  m.m[3][2] = -1.0;
  return m;
}

Result<Mat4> gl_ortho(double l, double r, double b, double t, double n, double f) {
  if (l == r || b == t || n == f)
    return make_error("gl_ortho: left == right, bottom == top or near == far");
  Mat4 m;
  m.m[0][0] = 2.0 / (r - l);
  m.m[1][1] = 2.0 / (t - b);
  m.m[2][2] = -2.0 / (f - n);
  m.m[0][3] = -(r + l) / (r - l);
  m.m[1][3] = -(t + b) / (t - b);
  m.m[2][3] = -(f + n) / (f - n);
  return m;
}

Result<Mat4> glu_perspective(double fovy_deg, double aspect, double n, double f) {
  if (!(fovy_deg > 0.0 && fovy_deg < 180.0))
    return make_error("glu_perspective: fovy must lie in (0, 180) degrees");
  if (aspect == 0.0 || !std::isfinite(aspect))
    return make_error("glu_perspective: aspect must be nonzero and finite");
  if (!(n > 0.0) || !(f > 0.0) || n == f)
    return make_error("glu_perspective: near and far must be positive and differ");
  const double g = 1.0 / std::tan(fovy_deg * kDegree / 2.0);
  Mat4 m = zero_matrix();
  m.m[0][0] = g / aspect;
  m.m[1][1] = g;
  m.m[2][2] = (f + n) / (n - f);
  m.m[2][3] = 2.0 * f * n / (n - f);
  m.m[3][2] = -1.0;
  return m;
}

Result<Mat4> glu_look_at(Point3d eye, Point3d center, Vec3d up) {
  const Vec3d view = center - eye;
  if (dot(view, view) == 0.0) return make_error("glu_look_at: eye and center coincide");
  const Vec3d forward = normalize(view);
  const Vec3d side_raw = cross(forward, up);
  if (!(dot(side_raw, side_raw) > 0.0))
    return make_error("glu_look_at: up is zero or parallel to the view direction");
  const Vec3d side = normalize(side_raw);
  const Vec3d true_up = cross(side, forward);
  Mat4 rot;
  rot.m[0] = {side.x, side.y, side.z, 0.0};
  rot.m[1] = {true_up.x, true_up.y, true_up.z, 0.0};
  rot.m[2] = {-forward.x, -forward.y, -forward.z, 0.0};
  return rot * translation({-eye.x, -eye.y, -eye.z});
}

Point3d ndc_to_window(Point3d ndc, const Viewport& viewport, const DepthRange& depth) {
  return {(ndc.x + 1.0) * viewport.width / 2.0 + viewport.x0,
          (ndc.y + 1.0) * viewport.height / 2.0 + viewport.y0,
          (depth.far_value - depth.near_value) / 2.0 * ndc.z +
              (depth.near_value + depth.far_value) / 2.0};
}

}  // namespace rastrum::render3d

// Points and vectors are different types: a point minus a point is a vector, a point plus
// a vector is a point, and points cannot be added. Matrices act on both (a vector ignores
// translation).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace rastrum {

template <class T>
struct Vec2 {
  T x{}, y{};
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
  friend constexpr Vec2 operator*(T s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, T s) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2, Vec2) = default;
};

template <class T>
struct Point2 {
  T x{}, y{};
  friend constexpr Point2 operator+(Point2 p, Vec2<T> v) { return {p.x + v.x, p.y + v.y}; }
  friend constexpr Point2 operator-(Point2 p, Vec2<T> v) { return {p.x - v.x, p.y - v.y}; }
  friend constexpr Vec2<T> operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr bool operator==(Point2, Point2) = default;
};

template <class T>
struct Vec3 {
  T x{}, y{}, z{};
  friend constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
  friend constexpr Vec3 operator*(T s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
  friend constexpr Vec3 operator*(Vec3 a, T s) { return {s * a.x, s * a.y, s * a.z}; }
  friend constexpr bool operator==(Vec3, Vec3) = default;
};

template <class T>
struct Point3 {
  T x{}, y{}, z{};
  friend constexpr Point3 operator+(Point3 p, Vec3<T> v) {
    return {p.x + v.x, p.y + v.y, p.z + v.z};
  }
  friend constexpr Point3 operator-(Point3 p, Vec3<T> v) {
    return {p.x - v.x, p.y - v.y, p.z - v.z};
  }
  friend constexpr Vec3<T> operator-(Point3 a, Point3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
  }
  friend constexpr bool operator==(Point3, Point3) = default;
};

using Vec2d = Vec2<double>;
using Point2d = Point2<double>;
using Vec3d = Vec3<double>;
using Point3d = Point3<double>;
// Integer pixel-grid points; 64-bit so that differences of 32-bit coordinates never overflow.
using Point2i = Point2<std::int64_t>;

template <class T>
constexpr T dot(Vec2<T> a, Vec2<T> b) {
  return a.x * b.x + a.y * b.y;
}
template <class T>
constexpr T dot(Vec3<T> a, Vec3<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// The notes' 2D "cross product": the vector turned a quarter counter-clockwise.
template <class T>
constexpr Vec2<T> perp(Vec2<T> v) {
  return {-v.y, v.x};
}
// z of the 3D cross product of (a, 0) and (b, 0): twice the signed triangle area.
template <class T>
constexpr T cross(Vec2<T> a, Vec2<T> b) {
  return a.x * b.y - a.y * b.x;
}
template <class T>
constexpr Vec3<T> cross(Vec3<T> a, Vec3<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T length(Vec2<T> v) {
  return std::hypot(v.x, v.y);
}
template <class T>
T length(Vec3<T> v) {
  return std::sqrt(dot(v, v));
}
template <class T>
Vec3<T> normalize(Vec3<T> v) {
  return (T(1) / length(v)) * v;
}

// 3x3 matrix, row-major, for 2D homogeneous transforms: [x' y' 1] = M [x y 1].
struct Mat3 {
  std::array<std::array<double, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

  static constexpr Mat3 identity() { return {}; }
  // x' = a x + b y + c, y' = d x + e y + f (the scene format's "matrix" op).
  static constexpr Mat3 affine(double a, double b, double c, double d, double e, double f) {
    Mat3 r;
    r.m = {{{a, b, c}, {d, e, f}, {0, 0, 1}}};
    return r;
  }
  constexpr double operator()(int r, int c) const { return m[r][c]; }
  friend constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    return r;
  }
  constexpr Point2d apply(Point2d p) const {
    double w = m[2][0] * p.x + m[2][1] * p.y + m[2][2];
    return {(m[0][0] * p.x + m[0][1] * p.y + m[0][2]) / w,
            (m[1][0] * p.x + m[1][1] * p.y + m[1][2]) / w};
  }
  constexpr Vec2d apply(Vec2d v) const {
    return {m[0][0] * v.x + m[0][1] * v.y, m[1][0] * v.x + m[1][1] * v.y};
  }
  constexpr double determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
  friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

// 4x4 matrix, row-major, for 3D homogeneous transforms (column vectors, as OpenGL).
struct Mat4 {
  std::array<std::array<double, 4>, 4> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};

  static constexpr Mat4 identity() { return {}; }
  constexpr double operator()(int r, int c) const { return m[r][c]; }
  friend constexpr Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double s = 0;
        for (int k = 0; k < 4; ++k)
          s += a.m[i][k] * b.m[k][j];
        r.m[i][j] = s;
      }
    return r;
  }
  // Applies to a point and returns homogeneous coordinates (x, y, z, w) without dividing.
  constexpr std::array<double, 4> apply_homogeneous(Point3d p) const {
    std::array<double, 4> r{};
    for (int i = 0; i < 4; ++i)
      r[i] = m[i][0] * p.x + m[i][1] * p.y + m[i][2] * p.z + m[i][3];
    return r;
  }
  constexpr Point3d apply(Point3d p) const {
    auto h = apply_homogeneous(p);
    return {h[0] / h[3], h[1] / h[3], h[2] / h[3]};
  }
  constexpr Vec3d apply(Vec3d v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  constexpr Mat4 transposed() const {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        r.m[i][j] = m[j][i];
    return r;
  }
  friend constexpr bool operator==(const Mat4&, const Mat4&) = default;
};

}  // namespace rastrum

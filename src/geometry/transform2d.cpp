#include "rastrum/geometry/transform2d.hpp"

#include <gmp.h>

#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "geometry/transform2d_p.hpp"
#include "rastrum/core/predicates.hpp"

namespace rastrum::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(double v) {
  return std::isfinite(v);
}
bool finite(Vec2d v) {
  return finite(v.x) && finite(v.y);
}
bool finite(Point2d p) {
  return finite(p.x) && finite(p.y);
}

// a * b - c * d with one rounding error at most a few ulps (Kahan's algorithm with fma).
double difference_of_products(double a, double b, double c, double d) {
  const double cd = c * d;
  const double cd_error = std::fma(-c, d, cd);
  return std::fma(a, b, -cd) + cd_error;
}

struct CosSin {
  double c, s;
};

// cos and sin of an angle in degrees. The reduction to [-45, 45] degrees is exact (fmod is
// exact, and the remainder r - 90 q is a multiple of ulp(r) no larger than r), so multiples of
// 90 degrees give exactly 0 and +-1.
CosSin cos_sin_degrees(double degrees) {
  if (!finite(degrees)) return {kNaN, kNaN};
  const double reduced = std::fmod(degrees, 360.0);
  const double quarters = std::nearbyint(reduced / 90.0);
  const double rest = reduced - 90.0 * quarters;
  const double radians = rest * (M_PI / 180.0);
  const double c = std::cos(radians), s = std::sin(radians);
  switch (((static_cast<int>(quarters) % 4) + 4) % 4) {
    case 0:
      return {c, s};
    case 1:
      return {-s, c};
    case 2:
      return {-c, -s};
    default:
      return {s, -c};
  }
}

Mat3 linear(double a, double b, double d, double e) {
  return Mat3::affine(a, b, 0, d, e, 0);
}

// The direction divided by its largest component, so that its squared length lies in [1, 2]
// and neither overflows nor underflows. Fails for a zero or non-finite direction.
Result<Vec2d> scaled_direction(Vec2d direction, const char* what) {
  if (!finite(direction))
    return make_error(std::string(what) + ": the direction has a non-finite component");
  const double largest = std::fmax(std::fabs(direction.x), std::fabs(direction.y));
  if (largest == 0) return make_error(std::string(what) + ": the direction is the zero vector");
  return Vec2d{direction.x / largest, direction.y / largest};
}

// GMP rational with automatic clearing.
class Rational {
 public:
  Rational() { mpq_init(q_); }
  explicit Rational(double v) {
    mpq_init(q_);
    mpq_set_d(q_, v);  // exact for every finite double
  }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  ~Rational() { mpq_clear(q_); }
  mpq_ptr get() { return q_; }
  mpq_srcptr get() const { return q_; }

 private:
  mpq_t q_;
};

// |q - candidate|, exactly.
void distance(mpq_srcptr q, double candidate, Rational& out) {
  Rational c(candidate);
  mpq_sub(out.get(), q, c.get());
  mpq_abs(out.get(), out.get());
}

bool even_significand(double v) {
  return (std::bit_cast<std::uint64_t>(v) & 1) == 0;
}

// The double nearest to q, ties to even; false when that is outside the finite range.
bool nearest_double(mpq_srcptr q, double& out) {
  // The largest finite double plus half its ulp: from there on, rounding gives infinity.
  Rational limit(DBL_MAX), half_ulp(0x1p970), magnitude;
  mpq_add(limit.get(), limit.get(), half_ulp.get());
  mpq_abs(magnitude.get(), q);
  if (mpq_cmp(magnitude.get(), limit.get()) >= 0) return false;
  // mpq_get_d truncates towards zero, so the nearest double is it or a neighbour.
  const double guess = mpq_get_d(q);
  double best = guess;
  Rational best_distance, candidate_distance;
  distance(q, best, best_distance);
  for (double candidate : {std::nextafter(guess, -DBL_MAX), std::nextafter(guess, DBL_MAX)}) {
    distance(q, candidate, candidate_distance);
    const int order = mpq_cmp(candidate_distance.get(), best_distance.get());
    if (order < 0 || (order == 0 && even_significand(candidate) && !even_significand(best))) {
      best = candidate;
      mpq_set(best_distance.get(), candidate_distance.get());
    }
  }
  out = best;
  return true;
}

// An angle from atan2, in degrees, moved into (-180, 180] (atan2 gives -pi for a -0 sine,
// and pi times 180 / pi may round above 180).
double normalized_degrees(double degrees) {
  if (degrees <= -180) return degrees + 360;
  return std::fmin(degrees, 180.0);
}

const char* kAxisName[2] = {"x", "y"};

}  // namespace

Mat3 translation(Vec2d d) {
  return Mat3::affine(1, 0, d.x, 0, 1, d.y);
}

Mat3 about_point(const Mat3& m, Point2d about) {
  return translation({about.x, about.y}) * m * translation({-about.x, -about.y});
}

Mat3 rotation(double degrees, Point2d about) {
  const auto [c, s] = cos_sin_degrees(degrees);
  return about_point(linear(c, -s, s, c), about);
}

Mat3 scaling(Vec2d factors, Point2d about) {
  return about_point(linear(factors.x, 0, 0, factors.y), about);
}

Result<Mat3> scaling_along(Vec2d direction, double factor, Point2d about) {
  auto u = scaled_direction(direction, "scale_along");
  if (!u) return u.error();
  if (!finite(factor) || !finite(about))
    return make_error("scale_along: the factor or the point `about` is not finite");
  // factor * (u u^T) / |u|^2 + (w w^T) / |u|^2 with w = perp(u): the two projections.
  const double ux = u->x, uy = u->y, length2 = dot(*u, *u);
  const Mat3 m = linear((factor * ux * ux + uy * uy) / length2, (factor - 1) * ux * uy / length2,
                        (factor - 1) * ux * uy / length2, (factor * uy * uy + ux * ux) / length2);
  return about_point(m, about);
}

Result<Mat3> shear(Vec2d direction, double factor, Point2d about) {
  auto u = scaled_direction(direction, "shear");
  if (!u) return u.error();
  if (!finite(factor) || !finite(about))
    return make_error("shear: the factor or the point `about` is not finite");
  // I + factor * u perp(u)^T / |u|^2: the displacement is along u, its size the component
  // along perp(u).
  const double ux = u->x, uy = u->y, k = factor / dot(*u, *u);
  const Mat3 m = linear(1 - k * ux * uy, k * ux * ux, -k * uy * uy, 1 + k * ux * uy);
  return about_point(m, about);
}

Result<Mat3> reflection(Point2d p0, Point2d p1) {
  if (!finite(p0) || !finite(p1)) return make_error("reflect: a point is not finite");
  if (p0 == p1) return make_error("reflect: the two points are equal, so they give no line");
  Vec2d along = p1 - p0;
  // Far apart points overflow the difference; half of it has the same direction.
  if (!finite(along)) along = Vec2d{p1.x / 2 - p0.x / 2, p1.y / 2 - p0.y / 2};
  auto u = scaled_direction(along, "reflect");
  if (!u) return u.error();
  // (u u^T - w w^T) / |u|^2 with w = perp(u): keep the part along the line, negate the rest.
  const double ux = u->x, uy = u->y, length2 = dot(*u, *u);
  const double cross_term = 2 * ux * uy / length2;
  const Mat3 m =
      linear((ux * ux - uy * uy) / length2, cross_term, cross_term, (uy * uy - ux * ux) / length2);
  return about_point(m, p0);
}

namespace {

Status check_three_points(std::span<const Point2d, 3> from, std::span<const Point2d, 3> to) {
  for (int i = 0; i < 3; ++i) {
    if (!finite(from[i]))
      return make_error("map: from[" + std::to_string(i) + "] is not a finite point");
    if (!finite(to[i]))
      return make_error("map: to[" + std::to_string(i) + "] is not a finite point");
  }
  if (orient2d(from[0], from[1], from[2]) == 0)
    return make_error(
        "map: the three `from` points are collinear, so no affine map takes them "
        "to three given points");
  return {};
}

// Inputs in [2^-200, 2^200] (or zero) keep every product below of at most three factors
// and its rounding error in the normal range, so the error terms below are exact.
bool grid_magnitude(double v) {
  const double m = std::fabs(v);
  return m == 0 || (m >= 0x1p-200 && m <= 0x1p200);
}

// a + b rounded, and whether that is exact (Knuth's two-sum error term is zero).
bool exact_sum(double a, double b, double& sum) {
  sum = a + b;
  const double b_part = sum - a;
  const double a_part = sum - b_part;
  return (a - a_part) + (b - b_part) == 0;
}

bool exact_product(double a, double b, double& product) {
  product = a * b;
  return std::fma(a, b, -product) == 0;
}

}  // namespace

namespace detail {

std::optional<Mat3> affine_from_points_in_doubles(std::span<const Point2d, 3> from,
                                                  std::span<const Point2d, 3> to) {
  for (int i = 0; i < 3; ++i)
    if (!grid_magnitude(from[i].x) || !grid_magnitude(from[i].y) || !grid_magnitude(to[i].x) ||
        !grid_magnitude(to[i].y))
      return std::nullopt;
  // The same Cramer's rule as the rational path, each step checked to be exact; then every
  // coefficient is one division, which IEEE arithmetic rounds to nearest, ties to even.
  bool exact = true;
  auto sub = [&exact](double a, double b) {
    double r;
    exact = exact_sum(a, -b, r) && exact;
    return r;
  };
  auto mul = [&exact](double a, double b) {
    double r;
    exact = exact_product(a, b, r) && exact;
    return r;
  };
  const double e1x = sub(from[1].x, from[0].x), e1y = sub(from[1].y, from[0].y);
  const double e2x = sub(from[2].x, from[0].x), e2y = sub(from[2].y, from[0].y);
  const double det = sub(mul(e1x, e2y), mul(e1y, e2x));
  std::array<double, 6> coefficients{};
  for (int axis = 0; axis < 2; ++axis) {
    auto coordinate = [axis](Point2d p) { return axis == 0 ? p.x : p.y; };
    const double t0 = coordinate(to[0]);
    const double g1 = sub(coordinate(to[1]), t0), g2 = sub(coordinate(to[2]), t0);
    const double a_numerator = sub(mul(g1, e2y), mul(g2, e1y));
    const double b_numerator = sub(mul(g2, e1x), mul(g1, e2x));
    // c = t0 - a f0.x - b f0.y over the common denominator.
    const double c_numerator =
        sub(sub(mul(t0, det), mul(a_numerator, from[0].x)), mul(b_numerator, from[0].y));
    coefficients[3 * axis] = a_numerator / det;
    coefficients[3 * axis + 1] = b_numerator / det;
    coefficients[3 * axis + 2] = c_numerator / det;
  }
  if (!exact || det == 0) return std::nullopt;
  const Mat3 m = Mat3::affine(coefficients[0], coefficients[1], coefficients[2], coefficients[3],
                              coefficients[4], coefficients[5]);
  if (!is_finite(m)) return std::nullopt;  // the rational path reports the overflow
  return m;
}

Result<Mat3> affine_from_points_rational(std::span<const Point2d, 3> from,
                                         std::span<const Point2d, 3> to) {
  if (Status valid = check_three_points(from, to); !valid) return valid.error();
  // Cramer's rule in exact rationals. With e1 = f1 - f0, e2 = f2 - f0 and D = cross(e1, e2),
  // the linear row (a, b) for each output axis solves a e_i.x + b e_i.y = g_i, the
  // differences of the targets; then c = t0 - a f0.x - b f0.y.
  Rational f0x(from[0].x), f0y(from[0].y), e1x(from[1].x), e1y(from[1].y), e2x(from[2].x),
      e2y(from[2].y), det, t1, t2;
  mpq_sub(e1x.get(), e1x.get(), f0x.get());
  mpq_sub(e1y.get(), e1y.get(), f0y.get());
  mpq_sub(e2x.get(), e2x.get(), f0x.get());
  mpq_sub(e2y.get(), e2y.get(), f0y.get());
  mpq_mul(t1.get(), e1x.get(), e2y.get());
  mpq_mul(t2.get(), e1y.get(), e2x.get());
  mpq_sub(det.get(), t1.get(), t2.get());

  std::array<double, 6> coefficients{};
  for (int axis = 0; axis < 2; ++axis) {
    auto coordinate = [axis](Point2d p) { return axis == 0 ? p.x : p.y; };
    Rational t0(coordinate(to[0])), g1(coordinate(to[1])), g2(coordinate(to[2])), a, b, c;
    mpq_sub(g1.get(), g1.get(), t0.get());
    mpq_sub(g2.get(), g2.get(), t0.get());
    // a = (g1 e2.y - g2 e1.y) / D, b = (g2 e1.x - g1 e2.x) / D.
    mpq_mul(t1.get(), g1.get(), e2y.get());
    mpq_mul(t2.get(), g2.get(), e1y.get());
    mpq_sub(a.get(), t1.get(), t2.get());
    mpq_div(a.get(), a.get(), det.get());
    mpq_mul(t1.get(), g2.get(), e1x.get());
    mpq_mul(t2.get(), g1.get(), e2x.get());
    mpq_sub(b.get(), t1.get(), t2.get());
    mpq_div(b.get(), b.get(), det.get());
    mpq_mul(t1.get(), a.get(), f0x.get());
    mpq_mul(t2.get(), b.get(), f0y.get());
    mpq_sub(c.get(), t0.get(), t1.get());
    mpq_sub(c.get(), c.get(), t2.get());
    const Rational* exact[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      if (!nearest_double(exact[k]->get(), coefficients[3 * axis + k]))
        return make_error(std::string("map: the coefficient of ") + "xy1"[k] + " in " +
                          kAxisName[axis] + "' is too large for a double");
    }
  }
  return Mat3::affine(coefficients[0], coefficients[1], coefficients[2], coefficients[3],
                      coefficients[4], coefficients[5]);
}

}  // namespace detail

Result<Mat3> affine_from_points(std::span<const Point2d, 3> from, std::span<const Point2d, 3> to) {
  if (Status valid = check_three_points(from, to); !valid) return valid.error();
  // Integer and other grid coordinates are solved exactly in doubles; the rest in rationals.
  if (auto fast = detail::affine_from_points_in_doubles(from, to)) return *fast;
  return detail::affine_from_points_rational(from, to);
}

Mat3 compose(std::span<const Mat3> in_order_of_application) {
  Mat3 product = Mat3::identity();
  for (const Mat3& m : in_order_of_application)
    product = m * product;
  return product;
}

Mat3 then(const Mat3& first, const Mat3& second) {
  return second * first;
}

Point2d apply(const Mat3& m, Point2d p) {
  return m.apply(p);
}

Vec2d apply(const Mat3& m, Vec2d v) {
  return m.apply(v);
}

bool is_affine(const Mat3& m) {
  return m(2, 0) == 0 && m(2, 1) == 0 && m(2, 2) == 1;
}

bool is_finite(const Mat3& m) {
  for (const auto& row : m.m)
    for (double v : row)
      if (!finite(v)) return false;
  return true;
}

Result<Mat3> inverse(const Mat3& m) {
  if (!is_finite(m)) return make_error("inverse: the matrix has a non-finite entry");
  if (is_affine(m)) {
    const double a = m(0, 0), b = m(0, 1), c = m(0, 2), d = m(1, 0), e = m(1, 1), f = m(1, 2);
    if (sign_of_product_difference(a, 0, e, 0, b, 0, d, 0) == 0)
      return make_error("inverse: the matrix is singular (its linear part has determinant 0)");
    const double det = difference_of_products(a, e, b, d);
    const double ia = e / det, ib = -b / det, id = -d / det, ie = a / det;
    // -L^-1 t, each component as (b f - e c) / det and (d c - a f) / det.
    const Mat3 r = Mat3::affine(ia, ib, difference_of_products(b, f, e, c) / det, id, ie,
                                difference_of_products(d, c, a, f) / det);
    if (!is_finite(r)) return make_error("inverse: the inverse does not fit in doubles");
    return r;
  }
  // General 3x3: the adjugate over the determinant.
  const auto& a = m.m;
  auto minor = [&a](int r0, int r1, int c0, int c1) {
    return difference_of_products(a[r0][c0], a[r1][c1], a[r0][c1], a[r1][c0]);
  };
  Mat3 adjugate;
  adjugate.m = {{{minor(1, 2, 1, 2), -minor(0, 2, 1, 2), minor(0, 1, 1, 2)},
                 {-minor(1, 2, 0, 2), minor(0, 2, 0, 2), -minor(0, 1, 0, 2)},
                 {minor(1, 2, 0, 1), -minor(0, 2, 0, 1), minor(0, 1, 0, 1)}}};
  const double det =
      a[0][0] * adjugate.m[0][0] + a[0][1] * adjugate.m[1][0] + a[0][2] * adjugate.m[2][0];
  if (det == 0 || !finite(det)) return make_error("inverse: the matrix is singular");
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.m[i][j] = adjugate.m[i][j] / det;
  if (!is_finite(r)) return make_error("inverse: the inverse does not fit in doubles");
  return r;
}

double area_scale(const Mat3& m) {
  return std::fabs(difference_of_products(m(0, 0), m(1, 1), m(0, 1), m(1, 0)));
}

AffineParts decompose(const Mat3& m) {
  const double a = m(0, 0), b = m(0, 1), d = m(1, 0), e = m(1, 1);
  AffineParts parts;
  parts.translation = {m(0, 2), m(1, 2)};
  const double first_length = std::hypot(a, d);
  const double det = difference_of_products(a, e, b, d);
  parts.reflection = det < 0;
  if (first_length == 0) {
    // L = [[0, b], [0, e]] = R(theta) diag(0, |v|): the rotation turns (0, 1) onto (b, e).
    const double second_length = std::hypot(b, e);
    parts.scale = {0, second_length};
    parts.rotation_degrees =
        second_length == 0 ? 0 : normalized_degrees(std::atan2(-b, e) * (180.0 / M_PI));
    parts.shear = 0;
    return parts;
  }
  // Axis-aligned first columns get their angle exactly.
  if (d == 0)
    parts.rotation_degrees = a > 0 ? 0 : 180;
  else if (a == 0)
    parts.rotation_degrees = d > 0 ? 90 : -90;
  else
    parts.rotation_degrees = std::atan2(d, a) * (180.0 / M_PI);
  // R^T L = [[sx, sx k], [0, sy]] with (cos, sin) = (a, d) / sx.
  parts.rotation_degrees = normalized_degrees(parts.rotation_degrees);
  parts.scale = {first_length, det / first_length};
  parts.shear = (a * b + d * e) / (first_length * first_length);
  return parts;
}

Mat3 recompose(const AffineParts& parts) {
  const Mat3 x_shear = Mat3::affine(1, parts.shear, 0, 0, 1, 0);
  return translation(parts.translation) * rotation(parts.rotation_degrees) * scaling(parts.scale) *
         x_shear;
}

AffineClass classify(const Mat3& m, double tolerance) {
  AffineClass result;
  if (!is_affine(m)) {
    result.affine = false;
    result.determinant = m.determinant();
    result.singular = result.determinant == 0;
    return result;
  }
  const double a = m(0, 0), b = m(0, 1), c = m(0, 2), d = m(1, 0), e = m(1, 1), f = m(1, 2);
  result.determinant = difference_of_products(a, e, b, d);
  result.area_scale = std::fabs(result.determinant);
  const int det_sign = sign_of_product_difference(a, 0, e, 0, b, 0, d, 0);
  // L = C + A: conformal part (p, q), anti-conformal part (r, s).
  const double p = (a + e) / 2, q = (d - b) / 2, r = (a - e) / 2, s = (b + d) / 2;
  const double conformal_size = std::hypot(p, q), anti_size = std::hypot(r, s);
  const double size = std::hypot(conformal_size, anti_size);  // |L| / sqrt(2)
  result.singular =
      det_sign == 0 || std::fabs(result.determinant) <= tolerance * size * size;  // |L|^2 / 2
  result.orientation_preserving = !result.singular && det_sign > 0;
  const bool keeps_orientation_and_angles = !result.singular && anti_size <= tolerance * size;
  const bool reverses_orientation_keeps_angles =
      !result.singular && conformal_size <= tolerance * size;
  result.conformal = keeps_orientation_and_angles;
  result.similarity = keeps_orientation_and_angles || reverses_orientation_keeps_angles;
  if (result.similarity) result.scale = std::sqrt(result.area_scale);
  result.rigid = result.similarity && std::fabs(size * size - 1) <= tolerance;
  result.area_preserving = std::fabs(result.area_scale - 1) <= tolerance;
  result.translation_only = std::fabs(a - 1) <= tolerance && std::fabs(b) <= tolerance &&
                            std::fabs(d) <= tolerance && std::fabs(e - 1) <= tolerance;
  result.identity =
      result.translation_only && std::fabs(c) <= tolerance && std::fabs(f) <= tolerance;
  return result;
}

}  // namespace rastrum::geometry

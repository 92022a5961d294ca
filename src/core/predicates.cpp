// Exactness in three stages.
//
// 0. A floating-point filter (Shewchuk's error bound for orient2d): when the rounded result
//    is farther from zero than its worst-case error, its sign is the exact one. This settles
//    almost every generic input in a few flops.
// 1. In doubles, when every operation can be shown to be exact: each difference is checked
//    with the error term of Knuth's two-sum (zero means the rounded difference is the exact
//    one) and each product with a fused multiply-add (a * b - fl(a * b) computed exactly).
//    Magnitudes are kept in [2^-400, 2^400] so that nothing overflows or underflows and the
//    error terms are themselves exact. Then fl(p - q) has the sign of p - q. This settles
//    integer, half-integer and other grid coordinates at the cost of a few flops.
// 2. Otherwise with GMP rationals, which hold every finite double exactly. Slow (around a
//    microsecond) but only reached when a crossing lies within a rounding error of a
//    pixel's sample point for coordinates that are not on a coarse grid.
#include "rastrum/core/predicates.hpp"

#include <gmp.h>

#include <cmath>

namespace rastrum {
namespace {

constexpr double kTiny = 0x1p-400;
constexpr double kHuge = 0x1p400;

bool safe_magnitude(double v) {
  double m = std::fabs(v);
  return m == 0 || (m >= kTiny && m <= kHuge);
}

// Rounded difference a - b, and whether it is exact.
bool exact_difference(double a, double b, double& d) {
  d = a - b;
  double bv = a - d;  // the part of b that made it into d
  double av = d + bv;
  double err = (a - av) + (bv - b);
  return err == 0 && safe_magnitude(d);
}

bool exact_product(double a, double b, double& p) {
  p = a * b;
  return std::fma(a, b, -p) == 0;
}

int sign(double v) {
  return (v > 0) - (v < 0);
}

int rational_sign(double a, double b, double c, double d, double e, double f, double g, double h) {
  mpq_t q[8], t1, t2;
  double in[8] = {a, b, c, d, e, f, g, h};
  for (int i = 0; i < 8; ++i) {
    mpq_init(q[i]);
    mpq_set_d(q[i], in[i]);  // exact for finite doubles
  }
  mpq_init(t1);
  mpq_init(t2);
  mpq_sub(q[0], q[0], q[1]);
  mpq_sub(q[2], q[2], q[3]);
  mpq_mul(t1, q[0], q[2]);
  mpq_sub(q[4], q[4], q[5]);
  mpq_sub(q[6], q[6], q[7]);
  mpq_mul(t2, q[4], q[6]);
  int s = mpq_cmp(t1, t2);
  for (auto& v : q)
    mpq_clear(v);
  mpq_clear(t1);
  mpq_clear(t2);
  return (s > 0) - (s < 0);
}

}  // namespace

int sign_of_product_difference(double a, double b, double c, double d, double e, double f, double g,
                               double h, bool* used_rationals) {
  if (used_rationals) *used_rationals = false;
  {
    const double t1 = (a - b) * (c - d), t2 = (e - f) * (g - h);
    const double det = t1 - t2, magnitude = std::fabs(t1) + std::fabs(t2);
    // (3 + 16u) u, u = 2^-53; magnitudes away from the underflow and overflow ranges.
    constexpr double kBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
    if (magnitude >= 0x1p-900 && magnitude <= 0x1p1000 && std::fabs(det) > kBound * magnitude)
      return sign(det);
  }
  bool inputs_safe = safe_magnitude(a) && safe_magnitude(b) && safe_magnitude(c) &&
                     safe_magnitude(d) && safe_magnitude(e) && safe_magnitude(f) &&
                     safe_magnitude(g) && safe_magnitude(h);
  double ab, cd, ef, gh, p, q;
  if (inputs_safe && exact_difference(a, b, ab) && exact_difference(c, d, cd) &&
      exact_difference(e, f, ef) && exact_difference(g, h, gh) && exact_product(ab, cd, p) &&
      exact_product(ef, gh, q)) {
    return sign(p - q);
  }
  if (used_rationals) *used_rationals = true;
  return rational_sign(a, b, c, d, e, f, g, h);
}

}  // namespace rastrum

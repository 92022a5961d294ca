#include "rastrum/core/predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace rastrum {
namespace {

int oracle(double a, double b, double c, double d, double e, double f, double g, double h) {
  mpq_class v = (mpq_class(a) - mpq_class(b)) * (mpq_class(c) - mpq_class(d)) -
                (mpq_class(e) - mpq_class(f)) * (mpq_class(g) - mpq_class(h));
  return sgn(v);
}

TEST(ExactPredicate, AgreesWithRationalsOnHardInputs) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-1000, 1000), pick(0, 5);
  int rational = 0;
  for (int t = 0; t < 100000; ++t) {
    double v[8];
    for (double& x : v) {
      switch (pick(rng)) {
        case 0:
          x = std::ldexp(unit(rng), exponent(rng));
          break;  // any magnitude
        case 1:
          x = std::round(unit(rng) * 100);
          break;  // integers
        case 2:
          x = std::round(unit(rng) * 200) / 2;
          break;  // halves
        case 3:
          x = std::nextafter(std::round(unit(rng) * 10), 100);
          break;  // a hair off
        case 4:
          x = unit(rng) * 1e-310;
          break;  // subnormal
        default:
          x = unit(rng) * 1e300;
          break;  // huge
      }
    }
    // Make near-zero determinants common: copy the first product into the second.
    if (t % 3 == 0) v[4] = v[0], v[5] = v[1], v[6] = v[2], v[7] = v[3];
    if (t % 3 == 1) v[4] = v[2], v[5] = v[3], v[6] = v[0], v[7] = v[1];
    bool used = false;
    ASSERT_EQ(sign_of_product_difference(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], &used),
              oracle(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]));
    rational += used;
  }
  EXPECT_GT(rational, 0);
}

TEST(ExactPredicate, GridInputsNeedNoRationals) {
  bool used = true;
  EXPECT_EQ(sign_of_product_difference(3, 1, 4, 0.5, 2, 0, 3.5, 0.25, &used), 1);
  EXPECT_FALSE(used);
  EXPECT_EQ(sign_of_product_difference(2, 0, 3, 0, 3, 0, 2, 0, &used), 0);
  EXPECT_FALSE(used);
}

}  // namespace
}  // namespace rastrum

namespace rastrum {
namespace {

TEST(Orient2d, AgreesWithRationalsNearCollinearPoints) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int t = 0; t < 20000; ++t) {
    Point2d a{unit(rng) * 1000, unit(rng) * 1000}, b{unit(rng) * 1000, unit(rng) * 1000};
    const double s = (unit(rng) + 1) / 2;
    // A point on the segment, rounded, then nudged by a few units in the last place.
    Point2d c{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
    for (int k = int(rng() % 4); k > 0; --k)
      c.x = std::nextafter(c.x, (rng() & 1) ? 1e9 : -1e9);
    const mpq_class det = (mpq_class(b.x) - mpq_class(a.x)) * (mpq_class(c.y) - mpq_class(a.y)) -
                          (mpq_class(b.y) - mpq_class(a.y)) * (mpq_class(c.x) - mpq_class(a.x));
    ASSERT_EQ(orient2d(a, b, c), sgn(det));
    ASSERT_EQ(orient2d(b, a, c), -sgn(det));
  }
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, -1}), -1);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {3, 3}), 0);
}

}  // namespace
}  // namespace rastrum

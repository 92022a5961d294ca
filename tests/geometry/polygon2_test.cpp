#include "rastrum/geometry/polygon2.hpp"

#include <gtest/gtest.h>

namespace rastrum::geometry {
namespace {

TEST(Polygon2, AreaOfSquareWithHole) {
  Polygon p{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}};
  EXPECT_DOUBLE_EQ(signed_area(p.shell), 16);
  EXPECT_DOUBLE_EQ(signed_area(p.holes[0]), -1);
  EXPECT_DOUBLE_EQ(area(p), 15);
  EXPECT_DOUBLE_EQ(area(MultiPolygon{p, p}), 30);
  EXPECT_EQ(signed_area(Ring{{0, 0}, {1, 1}}), 0);
}

}  // namespace
}  // namespace rastrum::geometry

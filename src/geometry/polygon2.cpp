#include "rastrum/geometry/polygon2.hpp"

#include <cmath>
#include <cstddef>

namespace rastrum::geometry {

double signed_area(std::span<const Point2d> ring) {
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  // Relative to the first vertex, which keeps the products small for rings far from the
  // origin.
  const Point2d o = ring[0];
  double twice = 0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Vec2 a = ring[k] - o, b = ring[k + 1] - o;
    twice += a.x * b.y - a.y * b.x;
  }
  return twice / 2;
}

double area(const Polygon& polygon) {
  double a = std::fabs(signed_area(polygon.shell));
  for (const Ring& hole : polygon.holes)
    a -= std::fabs(signed_area(hole));
  return a;
}

double area(const MultiPolygon& polygons) {
  double a = 0;
  for (const Polygon& p : polygons)
    a += area(p);
  return a;
}

}  // namespace rastrum::geometry

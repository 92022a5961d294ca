// Polygons on the plane, as the clipping algorithms take and return them.
//
// A ring is a closed chain of vertices; the edge from the last vertex back to the first is
// implied (no repeated closing point). A polygon is a shell with zero or more holes; the
// clippers return shells counter-clockwise and holes clockwise, each hole inside its
// shell. A multipolygon is a list of polygons with disjoint interiors.
#pragma once

#include <span>
#include <vector>

#include "rastrum/core/vec.hpp"

namespace rastrum::geometry {

using Ring = std::vector<Point2d>;

struct Polygon {
  Ring shell;
  std::vector<Ring> holes;
  friend bool operator==(const Polygon&, const Polygon&) = default;
};

using MultiPolygon = std::vector<Polygon>;

// Shoelace area: positive for a counter-clockwise ring.
double signed_area(std::span<const Point2d> ring);
// |shell| minus |holes|.
double area(const Polygon& polygon);
double area(const MultiPolygon& polygons);

}  // namespace rastrum::geometry

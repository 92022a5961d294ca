// Sutherland-Hodgman polygon clipping (in progress).
#include "rastrum/geometry/clip_polygon.hpp"

namespace rastrum::geometry {

Result<MultiPolygon> clip_sutherland_hodgman(const MultiPolygon&, std::span<const Point2d>,
                                             ClipOrigins*) {
  return make_error("Sutherland-Hodgman clipping is in progress");
}

}  // namespace rastrum::geometry

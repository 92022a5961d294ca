// Weiler-Atherton polygon clipping (in progress).
#include "rastrum/geometry/clip_polygon.hpp"

namespace rastrum::geometry {

Result<MultiPolygon> clip_weiler_atherton(const MultiPolygon&, const MultiPolygon&, ClipOrigins*) {
  return make_error("Weiler-Atherton clipping is in progress");
}

}  // namespace rastrum::geometry

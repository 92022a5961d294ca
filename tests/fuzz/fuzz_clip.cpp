// Fuzz target for the polygon clippers (Weiler-Atherton, and Sutherland-Hodgman when the
// window is one polygon): any bytes become a subject and a window; clipping
// must not crash or hang and must give either a clear error or a valid result (rings of 3
// or more finite vertices, shells counter-clockwise, holes clockwise, origins for every
// edge; on grid inputs also every ring simple and no more area than either input).
//
// Input: byte 0 chooses the coordinates (even: a small integer grid, odd: raw doubles),
// then records: a header byte (bit 0: window, bit 1: a hole of the last polygon, bits 2-5:
// vertex count - 3) and the vertices.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "rastrum/core/predicates.hpp"
#include "rastrum/geometry/clip_polygon.hpp"

using namespace rastrum;
using namespace rastrum::geometry;

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  bool byte(std::uint8_t& out) {
    if (size == 0) return false;
    out = *data++;
    --size;
    return true;
  }
  bool coordinate(bool raw, double& out) {
    if (!raw) {
      std::uint8_t b;
      if (!byte(b)) return false;
      out = static_cast<double>(static_cast<std::int8_t>(b)) / 4;
      return true;
    }
    if (size < sizeof(double)) return false;
    std::memcpy(&out, data, sizeof(double));
    data += sizeof(double);
    size -= sizeof(double);
    return true;
  }
};

bool rings_simple(const Ring& r) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // consecutive across the closing edge
      const Point2d a = r[i], b = r[(i + 1) % n], c = r[j], d = r[(j + 1) % n];
      const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
      const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
      if (o1 * o2 < 0 && o3 * o4 < 0) return false;  // a proper crossing
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  std::uint8_t mode;
  if (!in.byte(mode)) return 0;
  const bool raw = (mode & 1) != 0;
  MultiPolygon polygons[2];
  std::uint8_t header;
  for (int records = 0; records < 12 && in.byte(header); ++records) {
    MultiPolygon& target = polygons[header & 1];
    const int n = 3 + ((header >> 2) & 15);
    Ring ring;
    for (int k = 0; k < n; ++k) {
      Point2d p;
      if (!in.coordinate(raw, p.x) || !in.coordinate(raw, p.y)) break;
      ring.push_back(p);
    }
    if ((header & 2) && !target.empty()) {
      target.back().holes.push_back(std::move(ring));
    } else {
      target.push_back({std::move(ring), {}});
    }
  }
  // Sutherland-Hodgman takes any subject (self-intersecting too) and a convex window: a
  // clear error, or rings of 3 or more finite vertices with an origin for every edge.
  if (polygons[1].size() == 1) {
    ClipOrigins sh_origins;
    auto sh = clip_sutherland_hodgman(polygons[0], polygons[1][0].shell, &sh_origins);
    if (!sh.ok()) {
      require(!sh.error().message.empty());
    } else {
      require(sh_origins.size() == sh->size());
      for (std::size_t p = 0; p < sh->size(); ++p) {
        const Polygon& poly = (*sh)[p];
        require(sh_origins[p].size() == poly.holes.size() + 1);
        // (No orientation check: a self-intersecting or spiky ring's area may be zero.)
        for (std::size_t r = 0; r <= poly.holes.size(); ++r) {
          const Ring& ring = r == 0 ? poly.shell : poly.holes[r - 1];
          require(ring.size() >= 3 && sh_origins[p][r].size() == ring.size());
          for (const Point2d q : ring)
            require(std::isfinite(q.x) && std::isfinite(q.y));
        }
      }
    }
  }
  ClipOrigins origins;
  auto result = clip_weiler_atherton(polygons[0], polygons[1], &origins);
  if (!result.ok()) {
    require(!result.error().message.empty());
    return 0;
  }
  // On the grid the crossings are rounded far below its spacing, so the area cannot grow.
  // Raw doubles may span 1e-300 to 1e150 in one ring, where a rounded crossing on an edge
  // 1e120 long moves by more than the polygons are wide: only the structure is checked.
  if (!raw) {
    const double bound = std::fmin(area(polygons[0]), area(polygons[1]));
    require(area(*result) <= bound * (1 + 1e-9) + 1e-9);
  }
  require(origins.size() == result->size());
  for (std::size_t p = 0; p < result->size(); ++p) {
    const Polygon& poly = (*result)[p];
    require(origins[p].size() == poly.holes.size() + 1);
    require(signed_area(poly.shell) > 0);
    for (const Ring& h : poly.holes)
      require(signed_area(h) < 0);
    for (std::size_t r = 0; r <= poly.holes.size(); ++r) {
      const Ring& ring = r == 0 ? poly.shell : poly.holes[r - 1];
      require(ring.size() >= 3 && origins[p][r].size() == ring.size());
      for (const Point2d q : ring)
        require(std::isfinite(q.x) && std::isfinite(q.y));
      if (!raw) require(rings_simple(ring));
    }
  }
  return 0;
}

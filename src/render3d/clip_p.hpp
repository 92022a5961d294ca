// Clipping in homogeneous clip space, before the perspective divide (GL 1.5 section 2.12).
//
// A vertex is `stride` floats: the clip position (x, y, z, w) first, then attributes that
// are all interpolated at the same parameter as the position. Plane k of the view volume
// keeps d_k >= 0 with d = (w + x, w - x, w + y, w - y, w + z, w - z); user plane u keeps
// attribute[user_offset + u] >= 0 (the caller stores plane . eye position there).
#pragma once

#include <cstdint>
#include <vector>

namespace rastrum::render3d::detail {

inline constexpr int kFrustumPlanes = 6;
inline constexpr int kMaxUserPlanes = 6;
// Bits 0..5: the view volume's planes; bits 6..11: user planes.
using PlaneMask = std::uint32_t;

// Signed distance of a vertex to plane `plane` (>= 0 inside).
inline float plane_distance(const float* v, int plane, int user_offset) {
  switch (plane) {
    case 0:
      return v[3] + v[0];
    case 1:
      return v[3] - v[0];
    case 2:
      return v[3] + v[1];
    case 3:
      return v[3] - v[1];
    case 4:
      return v[3] + v[2];
    case 5:
      return v[3] - v[2];
    default:
      return v[user_offset + plane - kFrustumPlanes];
  }
}

// The planes a vertex lies outside of (d < 0); w <= 0 counts as outside the near plane's
// companion so that nothing behind the eye is ever divided by.
PlaneMask outcode(const float* v, PlaneMask enabled, int user_offset);

// Sutherland-Hodgman, one plane at a time: clips the convex polygon `in` (`count`
// vertices) against every plane in `planes`, writing the result to `out`. Returns the
// number of vertices left (0 when nothing is left). A new vertex on edge (a, b) is always
// computed from the edge's inside end toward its outside end, so the two polygons sharing
// an edge get bit-identical vertices on it: no cracks along clip edges.
int clip_polygon(const float* in, int count, int stride, PlaneMask planes, int user_offset,
                 std::vector<float>& out, std::vector<float>& scratch);

// The same, carrying GL's edge flags (flag k: the edge from vertex k to vertex k + 1 is a
// boundary edge): a clipped edge keeps its flag, an edge the clipping introduces along a
// plane is not a boundary edge.
int clip_polygon_with_flags(const float* in, int count, int stride, PlaneMask planes,
                            int user_offset, const std::uint8_t* flags, std::vector<float>& out,
                            std::vector<float>& scratch, std::vector<std::uint8_t>& out_flags);

// Liang-Barsky in 4D for the segment a -> b: the kept part is t0 <= t <= t1. False when
// nothing is left.
bool clip_segment(const float* a, const float* b, PlaneMask planes, int user_offset, float& t0,
                  float& t1);

}  // namespace rastrum::render3d::detail

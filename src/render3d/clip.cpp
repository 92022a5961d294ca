#include "render3d/clip_p.hpp"

#include <algorithm>
#include <cstddef>

namespace rastrum::render3d::detail {

PlaneMask outcode(const float* v, PlaneMask enabled, int user_offset) {
  const float x = v[0], y = v[1], z = v[2], w = v[3];
  // The view volume's planes without a loop: this runs once per vertex.
  PlaneMask code = PlaneMask(!(w + x >= 0)) | PlaneMask(!(w - x >= 0)) << 1 |
                   PlaneMask(!(w + y >= 0)) << 2 | PlaneMask(!(w - y >= 0)) << 3 |
                   PlaneMask(!(w + z >= 0)) << 4 | PlaneMask(!(w - z >= 0)) << 5;
  code &= enabled;
  for (int u = 0; (enabled >> kFrustumPlanes) != 0 && u < kMaxUserPlanes; ++u) {
    if ((enabled >> (kFrustumPlanes + u) & 1u) && !(v[user_offset + u] >= 0)) {
      code |= 1u << (kFrustumPlanes + u);
    }
  }
  // A vertex with w <= 0 is outside some view-volume plane unless x = y = z = w = 0; that
  // point has no image, so mark it outside the near plane.
  if (!(w > 0)) code |= 1u << 4;
  return code;
}

namespace {

void lerp_vertex(const float* from, const float* to, float t, int stride, float* out) {
  for (int k = 0; k < stride; ++k)
    out[k] = from[k] + t * (to[k] - from[k]);
}

}  // namespace

int clip_polygon(const float* in, int count, int stride, PlaneMask planes, int user_offset,
                 std::vector<float>& out, std::vector<float>& scratch) {
  const std::size_t capacity = std::size_t(count + kFrustumPlanes + kMaxUserPlanes + 1) * stride;
  out.assign(in, in + std::size_t(count) * stride);
  out.resize(capacity);
  scratch.resize(capacity);
  for (int p = 0; p < kFrustumPlanes + kMaxUserPlanes && count > 0; ++p) {
    if (!(planes >> p & 1u)) continue;
    int written = 0;
    for (int i = 0; i < count; ++i) {
      const float* a = &out[std::size_t(i) * stride];
      const float* b = &out[std::size_t((i + 1) % count) * stride];
      const float da = plane_distance(a, p, user_offset);
      const float db = plane_distance(b, p, user_offset);
      const bool a_in = da >= 0, b_in = db >= 0;
      if (a_in) {
        std::copy(a, a + stride, &scratch[std::size_t(written++) * stride]);
      }
      if (a_in != b_in) {
        // From the inside end toward the outside end, whichever way the edge runs.
        const float* inside = a_in ? a : b;
        const float* outside = a_in ? b : a;
        const float di = a_in ? da : db, dout = a_in ? db : da;
        const float t = di / (di - dout);
        lerp_vertex(inside, outside, t, stride, &scratch[std::size_t(written++) * stride]);
      }
    }
    count = written;
    std::swap(out, scratch);
    out.resize(capacity);
    scratch.resize(capacity);
  }
  return count;
}

int clip_polygon_with_flags(const float* in, int count, int stride, PlaneMask planes,
                            int user_offset, const std::uint8_t* flags, std::vector<float>& out,
                            std::vector<float>& scratch, std::vector<std::uint8_t>& out_flags) {
  const std::size_t capacity = std::size_t(count + kFrustumPlanes + kMaxUserPlanes + 1) * stride;
  const std::size_t flag_capacity = std::size_t(count + kFrustumPlanes + kMaxUserPlanes + 1);
  out.assign(in, in + std::size_t(count) * stride);
  out.resize(capacity);
  scratch.resize(capacity);
  out_flags.assign(flags, flags + count);
  out_flags.resize(flag_capacity);
  std::vector<std::uint8_t> next_flags(flag_capacity);
  for (int p = 0; p < kFrustumPlanes + kMaxUserPlanes && count > 0; ++p) {
    if (!(planes >> p & 1u)) continue;
    int written = 0;
    for (int i = 0; i < count; ++i) {
      const float* a = &out[std::size_t(i) * stride];
      const float* b = &out[std::size_t((i + 1) % count) * stride];
      const float da = plane_distance(a, p, user_offset);
      const float db = plane_distance(b, p, user_offset);
      const bool a_in = da >= 0, b_in = db >= 0;
      const std::uint8_t flag = out_flags[std::size_t(i)];
      if (a_in) {
        next_flags[std::size_t(written)] = flag;
        std::copy(a, a + stride, &scratch[std::size_t(written++) * stride]);
      }
      if (a_in != b_in) {
        const float* inside = a_in ? a : b;
        const float* outside = a_in ? b : a;
        const float di = a_in ? da : db, dout = a_in ? db : da;
        const float t = di / (di - dout);
        // Leaving: the next edge runs along the plane. Entering: it is the rest of a -> b.
        next_flags[std::size_t(written)] = a_in ? 0 : flag;
        lerp_vertex(inside, outside, t, stride, &scratch[std::size_t(written++) * stride]);
      }
    }
    count = written;
    std::swap(out, scratch);
    std::swap(out_flags, next_flags);
    out.resize(capacity);
    scratch.resize(capacity);
  }
  return count;
}

bool clip_segment(const float* a, const float* b, PlaneMask planes, int user_offset, float& t0,
                  float& t1) {
  t0 = 0;
  t1 = 1;
  for (int p = 0; p < kFrustumPlanes + kMaxUserPlanes; ++p) {
    if (!(planes >> p & 1u)) continue;
    const float da = plane_distance(a, p, user_offset);
    const float db = plane_distance(b, p, user_offset);
    if (da < 0 && db < 0) return false;
    if (da >= 0 && db >= 0) continue;
    const float t = da / (da - db);
    if (da < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace rastrum::render3d::detail

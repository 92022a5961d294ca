// The pipeline's front half for selection and feedback (see feedback.hpp). It shares the
// clipper with the renderer, so that what is fed back is what would be rasterized; it does
// its own transformation in double precision, since it runs for few primitives and its
// results are read back by the program.
#include "rastrum/render3d/feedback.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rastrum/render3d/lighting.hpp"
#include "render3d/clip_p.hpp"

namespace rastrum::render3d {

namespace {

// A vertex as the clipper sees it: clip position, front colour, back colour, texture
// coordinates, then one distance per enabled user plane.
constexpr int kFront = 4, kBack = 8, kTex = 12, kUser = 16;

bool finite_matrix(const Mat4& m) {
  for (const auto& row : m.m)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

const float* element(const FloatArray& a, std::size_t v) {
  const std::size_t stride = a.stride != 0 ? a.stride : std::size_t(a.size) * sizeof(float);
  return reinterpret_cast<const float*>(reinterpret_cast<const std::uint8_t*>(a.data) + v * stride);
}

RgbaF clamp01(RgbaF c) {
  auto f = [](float x) { return std::clamp(x, 0.0f, 1.0f); };
  return {f(c.r), f(c.g), f(c.b), f(c.a)};
}

double dot4(const Vec4& p, const Vec4& q) {
  return p.x * q.x + p.y * q.y + p.z * q.z + p.w * q.w;
}

class FrontHalf {
 public:
  FrontHalf(const RenderState& s, const VertexArrays& a, const FeedbackSink& sink)
      : s_(s), a_(a), sink_(sink) {
    user_count_ = 0;
    planes_ = (1u << detail::kFrustumPlanes) - 1;
    for (const std::optional<Vec4>& p : s.clip_planes) {
      if (!p) continue;
      user_[std::size_t(user_count_)] = *p;
      planes_ |= 1u << (detail::kFrustumPlanes + user_count_);
      ++user_count_;
    }
    stride_ = kUser + user_count_;
    const std::optional<Mat4> inv = inverse(s.modelview);
    normal_ = inv ? *inv : Mat4::identity();
    if (s.rescale_normal) {
      const Mat4& m = normal_;
      const double len =
          std::sqrt(m.m[2][0] * m.m[2][0] + m.m[2][1] * m.m[2][1] + m.m[2][2] * m.m[2][2]);
      if (len > 0) rescale_ = 1 / len;
    }
    lit_ = s.lighting;
    two_side_ = lit_ && s.light.model.two_side;
  }

  // Transforms and lights vertex `v` of the arrays into the clipper's layout.
  void fetch(std::size_t v, float* out) const {
    Vec4 object{0, 0, 0, 1};
    const float* p = element(a_.positions, v);
    object.x = p[0];
    object.y = a_.positions.size > 1 ? p[1] : 0;
    object.z = a_.positions.size > 2 ? p[2] : 0;
    object.w = a_.positions.size > 3 ? p[3] : 1;
    const Vec4 eye = apply(s_.modelview, object);
    const Vec4 clip = apply(s_.projection, eye);
    RgbaF color = s_.current_color;
    if (a_.colors.data != nullptr) {
      const float* c = element(a_.colors, v);
      color = {c[0], c[1], c[2], a_.colors.size > 3 ? c[3] : 1.0f};
    } else if (a_.colors8.data != nullptr) {
      const std::size_t step =
          a_.colors8.stride != 0 ? a_.colors8.stride : std::size_t(a_.colors8.size);
      const std::uint8_t* c = a_.colors8.data + v * step;
      color = {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f,
               a_.colors8.size > 3 ? c[3] / 255.0f : 1.0f};
    }
    Vec3d n = s_.current_normal;
    if (a_.normals.data != nullptr) {
      const float* q = element(a_.normals, v);
      n = {q[0], q[1], q[2]};
    }
    // Normals transform by the inverse transpose of the modelview (GL 1.3 section 2.10.3).
    const Mat4& m = normal_;
    Vec3d ne{(m.m[0][0] * n.x + m.m[1][0] * n.y + m.m[2][0] * n.z) * rescale_,
             (m.m[0][1] * n.x + m.m[1][1] * n.y + m.m[2][1] * n.z) * rescale_,
             (m.m[0][2] * n.x + m.m[1][2] * n.y + m.m[2][2] * n.z) * rescale_};
    if (s_.normalize) {
      const double len = std::sqrt(ne.x * ne.x + ne.y * ne.y + ne.z * ne.z);
      if (len > 0) ne = {ne.x / len, ne.y / len, ne.z / len};
    }
    RgbaF front = clamp01(color), back = front;
    if (lit_) {
      front = light_vertex(s_.light, eye, ne, color, false).primary;
      back = two_side_ ? light_vertex(s_.light, eye, ne, color, true).primary : front;
    }
    Vec4 tex = s_.current_texcoord;
    if (a_.texcoords.data != nullptr) {
      const float* t = element(a_.texcoords, v);
      const int k = a_.texcoords.size;
      tex = {t[0], k > 1 ? t[1] : 0, k > 2 ? t[2] : 0, k > 3 ? t[3] : 1};
    }
    tex = apply(s_.texture.matrix, generate(tex, object, eye, ne));
    const double values[kUser] = {clip.x,  clip.y,  clip.z, clip.w, front.r, front.g,
                                  front.b, front.a, back.r, back.g, back.b,  back.a,
                                  tex.x,   tex.y,   tex.z,  tex.w};
    for (int k = 0; k < kUser; ++k)
      out[k] = float(values[k]);
    for (int u = 0; u < user_count_; ++u)
      out[kUser + u] = float(dot4(user_[std::size_t(u)], eye));
  }

  int stride() const { return stride_; }
  detail::PlaneMask planes() const { return planes_; }

  void point(const float* v) {
    if (detail::outcode(v, planes_, kUser) != 0) return;
    out_.resize(1);
    out_[0] = to_window(v, kFront);
    sink_({FeedbackKind::point, out_});
  }

  // `reset`: the line stipple restarts here; it stays pending until a line is kept.
  void line(const float* a, const float* b, bool& reset) {
    float t0 = 0, t1 = 1;
    const detail::PlaneMask codes =
        detail::outcode(a, planes_, kUser) | detail::outcode(b, planes_, kUser);
    if (codes != 0 && !detail::clip_segment(a, b, planes_, kUser, t0, t1)) return;
    std::vector<float> ends(std::size_t(2 * stride_));
    for (int k = 0; k < stride_; ++k) {
      ends[std::size_t(k)] = a[k] + t0 * (b[k] - a[k]);
      ends[std::size_t(stride_ + k)] = a[k] + t1 * (b[k] - a[k]);
    }
    if (t0 == 0) std::copy(a, a + stride_, ends.begin());
    if (t1 == 1) std::copy(b, b + stride_, ends.begin() + stride_);
    out_.resize(2);
    out_[0] = to_window(&ends[0], kFront);
    out_[1] = to_window(&ends[std::size_t(stride_)], kFront);
    sink_({reset ? FeedbackKind::line_reset : FeedbackKind::line, out_});
    reset = false;
  }

  // A polygon of `count` vertices in the clipper's layout, with its edge flags.
  void polygon(const float* in, int count, const std::uint8_t* flags) {
    detail::PlaneMask any = 0, all = ~detail::PlaneMask(0);
    for (int i = 0; i < count; ++i) {
      const detail::PlaneMask c = detail::outcode(in + std::size_t(i) * stride_, planes_, kUser);
      any |= c;
      all &= c;
    }
    if (all != 0) return;
    const float* verts = in;
    const std::uint8_t* edge = flags;
    int n = count;
    if (any != 0) {
      n = detail::clip_polygon_with_flags(in, count, stride_, any, kUser, flags, clipped_, scratch_,
                                          clipped_flags_);
      if (n < 3) return;
      verts = clipped_.data();
      edge = clipped_flags_.data();
    }
    // Facing from the window-space area (GL 1.3 section 2.14.1), after clipping.
    std::vector<FeedbackVertex> w(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      w[std::size_t(i)] = to_window(verts + std::size_t(i) * stride_, kFront);
    double area = 0;
    for (int i = 0; i < n; ++i) {
      const Vec4& p = w[std::size_t(i)].window;
      const Vec4& q = w[std::size_t((i + 1) % n)].window;
      area += p.x * q.y - q.x * p.y;
    }
    const bool front = (area > 0) == (s_.front_face == FrontFace::ccw);
    if (s_.cull &&
        (s_.cull_faces == Faces::front_and_back || (s_.cull_faces == Faces::back && !front) ||
         (s_.cull_faces == Faces::front && front))) {
      return;
    }
    if (!front && two_side_) {
      for (int i = 0; i < n; ++i)
        w[std::size_t(i)] = to_window(verts + std::size_t(i) * stride_, kBack);
    }
    const PolygonMode mode = front ? s_.polygon_mode_front : s_.polygon_mode_back;
    if (mode == PolygonMode::fill) {
      sink_({FeedbackKind::polygon, w});
      return;
    }
    bool reset = true;
    for (int i = 0; i < n; ++i) {
      if (edge[i] == 0) continue;
      if (mode == PolygonMode::point) {
        sink_({FeedbackKind::point, std::span<const FeedbackVertex>(&w[std::size_t(i)], 1)});
      } else {
        const FeedbackVertex pair[2] = {w[std::size_t(i)], w[std::size_t((i + 1) % n)]};
        sink_({reset ? FeedbackKind::line_reset : FeedbackKind::line, pair});
        reset = false;
      }
    }
  }

 private:
  Vec4 generate(Vec4 tex, const Vec4& object, const Vec4& eye, const Vec3d& n) const {
    double* coords[4] = {&tex.x, &tex.y, &tex.z, &tex.w};
    for (int k = 0; k < 4; ++k) {
      const TexGenCoord& g = s_.texture.texgen[std::size_t(k)];
      if (!g.enabled) continue;
      switch (g.mode) {
        case TexGenMode::object_linear:
          *coords[k] = dot4(g.object_plane, object);
          break;
        case TexGenMode::eye_linear:
          *coords[k] = dot4(g.eye_plane, eye);
          break;
        case TexGenMode::sphere_map: {
          if (k > 1) break;  // GL allows the sphere map for s and t only
          // r = u - 2 n (n . u) for the unit eye vector u (GL 1.3 section 2.10.4).
          const double len = std::sqrt(eye.x * eye.x + eye.y * eye.y + eye.z * eye.z);
          const Vec3d u = len > 0 ? Vec3d{eye.x / len, eye.y / len, eye.z / len} : Vec3d{0, 0, 0};
          const double d = n.x * u.x + n.y * u.y + n.z * u.z;
          const Vec3d r{u.x - 2 * n.x * d, u.y - 2 * n.y * d, u.z - 2 * n.z * d};
          const double m = 2 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
          *coords[k] = m > 0 ? (k == 0 ? r.x : r.y) / m + 0.5 : 0.5;
          break;
        }
      }
    }
    return tex;
  }

  FeedbackVertex to_window(const float* v, int color_offset) const {
    const Viewport& vp = s_.viewport;
    const double n = std::clamp(s_.depth_range.near_value, 0.0, 1.0);
    const double f = std::clamp(s_.depth_range.far_value, 0.0, 1.0);
    const double w = v[3];
    FeedbackVertex out;
    out.window = {(v[0] / w + 1) * vp.width / 2 + vp.x0, (v[1] / w + 1) * vp.height / 2 + vp.y0,
                  v[2] / w * (f - n) / 2 + (n + f) / 2, w};
    const float* c = v + color_offset;
    out.color = {c[0], c[1], c[2], c[3]};
    out.texcoord = {v[kTex], v[kTex + 1], v[kTex + 2], v[kTex + 3]};
    return out;
  }

  const RenderState& s_;
  const VertexArrays& a_;
  const FeedbackSink& sink_;
  std::array<Vec4, detail::kMaxUserPlanes> user_{};
  int user_count_ = 0;
  int stride_ = kUser;
  detail::PlaneMask planes_ = 0;
  Mat4 normal_ = Mat4::identity();
  double rescale_ = 1;
  bool lit_ = false, two_side_ = false;
  std::vector<FeedbackVertex> out_;
  std::vector<float> clipped_, scratch_;
  std::vector<std::uint8_t> clipped_flags_;
};

// The vertex that gives a flat-shaded primitive its colour (GL 1.3 table 2.8), as an index
// into the primitive's own vertices.
void flatten(std::vector<float>& verts, int stride, int count, int provoking) {
  const float* src = &verts[std::size_t(provoking) * std::size_t(stride)];
  const std::vector<float> colors(src + kFront, src + kTex);
  for (int i = 0; i < count; ++i)
    std::copy(colors.begin(), colors.end(), verts.begin() + std::ptrdiff_t(i) * stride + kFront);
}

}  // namespace

Status feedback_draw(const RenderState& state, const VertexArrays& arrays, const DrawCall& call,
                     const FeedbackSink& sink) {
  if (arrays.positions.data == nullptr || arrays.positions.size < 2 || arrays.positions.size > 4) {
    return make_error("feedback: missing or malformed position array");
  }
  if (!finite_matrix(state.modelview) || !finite_matrix(state.projection) ||
      !finite_matrix(state.texture.matrix)) {
    return make_error("feedback: a matrix has a non-finite element");
  }
  if (state.lighting) {
    if (Status st = check_lighting(state.light); !st) return st;
  }
  const std::size_t count = call.count;
  std::vector<std::uint32_t> ids(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t v = 0;
    if (call.indices.empty()) {
      v = call.first + i;
    } else {
      if (call.first + i >= call.indices.size()) return make_error("feedback: index range");
      v = call.indices[call.first + i];
    }
    if (v >= arrays.count) return make_error("feedback: vertex outside the arrays");
    ids[i] = std::uint32_t(v);
  }
  FrontHalf fh(state, arrays, sink);
  const int stride = fh.stride();
  const std::size_t n = count;
  std::vector<float> verts(n * std::size_t(stride));
  for (std::size_t i = 0; i < n; ++i)
    fh.fetch(ids[i], &verts[i * std::size_t(stride)]);
  auto at = [&](std::size_t i) { return &verts[i * std::size_t(stride)]; };
  auto edge_flag = [&](std::size_t i) -> std::uint8_t {
    if (arrays.edge_flags == nullptr) return 1;
    const std::size_t step = arrays.edge_flag_stride == 0 ? 1 : arrays.edge_flag_stride;
    return arrays.edge_flags[std::size_t(ids[i]) * step] != 0 ? 1 : 0;
  };
  const bool flat = state.shade_model == ShadeModel::flat;
  std::vector<float> prim;
  std::vector<std::uint8_t> flags;
  // Gathers the listed vertices of one primitive, flat shading them from `provoking`.
  auto gather = [&](std::initializer_list<std::size_t> list, std::size_t provoking) {
    prim.clear();
    for (std::size_t i : list)
      prim.insert(prim.end(), at(i), at(i) + stride);
    if (flat) {
      std::vector<float> colors(at(provoking) + kFront, at(provoking) + kTex);
      for (std::size_t k = 0; k < list.size(); ++k)
        std::copy(colors.begin(), colors.end(),
                  prim.begin() + std::ptrdiff_t(k * std::size_t(stride) + kFront));
    }
  };
  auto line = [&](std::size_t a, std::size_t b, std::size_t provoking, bool& reset) {
    gather({a, b}, provoking);
    fh.line(&prim[0], &prim[std::size_t(stride)], reset);
  };
  switch (call.mode) {
    case Primitive::points:
      for (std::size_t i = 0; i < n; ++i)
        fh.point(at(i));
      break;
    case Primitive::lines:
      for (std::size_t i = 0; i + 1 < n; i += 2) {
        bool reset = true;
        line(i, i + 1, i + 1, reset);
      }
      break;
    case Primitive::line_strip:
    case Primitive::line_loop: {
      bool reset = true;
      for (std::size_t i = 0; i + 1 < n; ++i)
        line(i, i + 1, i + 1, reset);
      if (call.mode == Primitive::line_loop && n >= 2) line(n - 1, 0, 0, reset);
      break;
    }
    case Primitive::triangles:
      for (std::size_t i = 0; i + 2 < n; i += 3) {
        gather({i, i + 1, i + 2}, i + 2);
        flags = {edge_flag(i), edge_flag(i + 1), edge_flag(i + 2)};
        fh.polygon(prim.data(), 3, flags.data());
      }
      break;
    case Primitive::triangle_strip:
      for (std::size_t i = 0; i + 2 < n; ++i) {
        // Odd triangles are turned back so that the whole strip has one orientation.
        if (i % 2 == 0) {
          gather({i, i + 1, i + 2}, i + 2);
        } else {
          gather({i + 1, i, i + 2}, i + 2);
        }
        flags = {1, 1, 1};
        fh.polygon(prim.data(), 3, flags.data());
      }
      break;
    case Primitive::triangle_fan:
      for (std::size_t i = 1; i + 1 < n; ++i) {
        gather({0, i, i + 1}, i + 1);
        flags = {1, 1, 1};
        fh.polygon(prim.data(), 3, flags.data());
      }
      break;
    case Primitive::quads:
      for (std::size_t i = 0; i + 3 < n; i += 4) {
        gather({i, i + 1, i + 2, i + 3}, i + 3);
        flags = {edge_flag(i), edge_flag(i + 1), edge_flag(i + 2), edge_flag(i + 3)};
        fh.polygon(prim.data(), 4, flags.data());
      }
      break;
    case Primitive::quad_strip:
      for (std::size_t i = 0; i + 3 < n; i += 2) {
        gather({i, i + 1, i + 3, i + 2}, i + 3);
        flags = {1, 1, 1, 1};
        fh.polygon(prim.data(), 4, flags.data());
      }
      break;
    case Primitive::polygon:
      if (n >= 3) {
        prim.assign(verts.begin(), verts.end());
        if (flat) flatten(prim, stride, int(n), 0);
        flags.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          flags[i] = edge_flag(i);
        fh.polygon(prim.data(), int(n), flags.data());
      }
      break;
  }
  return {};
}

}  // namespace rastrum::render3d

// Texture sampling for the rasterizer, private to render3d: everything a draw's sampling
// needs resolved once (levels, border colours, the lambda switch), and the filters inline.
// sample_texture (texture.hpp) runs the same code, so tests of it test the rasterizer's.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "rastrum/render3d/texture.hpp"

namespace rastrum::render3d::detail {

// A texel byte k as a value in [0, 1]: k times the float nearest 1 / 255 (within an ulp
// of k / 255, and what eight lanes compute with one multiply, where a division would cost
// a third of a textured span's time).
inline constexpr float kByteScale = 1.0f / 255.0f;
inline constexpr std::array<float, 256> kUnitOfByte = [] {
  std::array<float, 256> t{};
  for (int k = 0; k < 256; ++k)
    t[std::size_t(k)] = float(k) * kByteScale;
  return t;
}();

struct Texel4 {
  float r, g, b, a;
};

inline Texel4 widen(TextureBase base, Rgba8 t) {
  const float r = kUnitOfByte[t.r], a = kUnitOfByte[t.a];
  switch (base) {
    case TextureBase::alpha:
      return {0, 0, 0, a};
    case TextureBase::luminance:
      return {r, r, r, 1};
    case TextureBase::luminance_alpha:
      return {r, r, r, a};
    case TextureBase::intensity:
      return {r, r, r, r};
    case TextureBase::rgb:
      return {r, kUnitOfByte[t.g], kUnitOfByte[t.b], 1};
    case TextureBase::rgba:
      return {r, kUnitOfByte[t.g], kUnitOfByte[t.b], a};
  }
  return {r, kUnitOfByte[t.g], kUnitOfByte[t.b], a};
}

// floor(v) as an int for |v| < 2^30 (std::floor is a library call without SSE4.1);
// coordinates are clamped to that range first.
inline int floor_int(float v) {
  v = std::clamp(v, -1073741824.0f, 1073741824.0f);
  const int i = int(v);
  return i - (float(i) > v ? 1 : 0);
}

// i modulo n in [0, n), with the division only for indices outside.
inline int wrap_index(int i, int n) {
  if (unsigned(i) < unsigned(n)) return i;
  const int m = i % n;
  return m < 0 ? m + n : m;
}

class TextureSampler {
 public:
  TextureSampler() = default;
  explicit TextureSampler(const Texture& t) : t_(&t) {
    one_d_ = t.dimensions == 1;
    const bool mag_linear = t.mag_filter == TextureFilter::linear;
    c_ = mag_linear && (t.min_filter == TextureFilter::nearest_mipmap_nearest ||
                        t.min_filter == TextureFilter::linear_mipmap_nearest)
             ? 0.5f
             : 0.0f;
    base_level_ = t.base_level;
    last_level_ = texture_complete(t) ? texture_last_level(t) : t.base_level;
    const RgbaF b = widen_border(texture_base(t), t.border_color);
    border_ = {b.r, b.g, b.b, b.a};
    // The common case, sampled without the general path's checks: one 2D level of RGB or
    // RGBA texels without a border, filtered the same way both ways, wrapping by repeating
    // or clamping to the edge (no texel outside the level can be reached).
    const auto inside = [](TextureWrap w) {
      return w == TextureWrap::repeat || w == TextureWrap::clamp_to_edge;
    };
    const TextureLevel* l =
        std::size_t(base_level_) < t.levels.size() ? &t.levels[std::size_t(base_level_)] : nullptr;
    direct_ = l != nullptr && !one_d_ && l->border == 0 && l->width > 0 && l->height > 0 &&
              (l->base == TextureBase::rgba || l->base == TextureBase::rgb) && inside(t.wrap_s) &&
              inside(t.wrap_t) && t.min_filter == t.mag_filter &&
              (t.min_filter == TextureFilter::linear || t.min_filter == TextureFilter::nearest);
  }

  // The common case of the constructor's comment, and its texture.
  bool is_direct() const { return direct_; }
  const Texture& texture() const { return *t_; }

  Texel4 sample(float s, float tc, float lambda) const {
    if (direct_) return direct(s, tc);
    lambda = std::isnan(lambda) ? t_->min_lod : std::clamp(lambda, t_->min_lod, t_->max_lod);
    const int base = base_level_;
    if (lambda <= c_) return level(base, t_->mag_filter == TextureFilter::linear, s, tc);
    switch (t_->min_filter) {
      case TextureFilter::nearest:
        return level(base, false, s, tc);
      case TextureFilter::linear:
        return level(base, true, s, tc);
      case TextureFilter::nearest_mipmap_nearest:
      case TextureFilter::linear_mipmap_nearest: {
        const int d =
            lambda <= 0.5f ? base : std::min(last_level_, base + int(std::ceil(lambda + 0.5f)) - 1);
        return level(d, t_->min_filter == TextureFilter::linear_mipmap_nearest, s, tc);
      }
      case TextureFilter::nearest_mipmap_linear:
      case TextureFilter::linear_mipmap_linear: {
        const bool lin = t_->min_filter == TextureFilter::linear_mipmap_linear;
        if (lambda >= float(last_level_ - base)) return level(last_level_, lin, s, tc);
        const float fl = std::floor(lambda);
        const int d1 = base + int(fl);
        const float f = lambda - fl;
        const Texel4 a = level(d1, lin, s, tc), b = level(d1 + 1, lin, s, tc);
        return {(1 - f) * a.r + f * b.r, (1 - f) * a.g + f * b.g, (1 - f) * a.b + f * b.b,
                (1 - f) * a.a + f * b.a};
      }
    }
    return level(base, false, s, tc);
  }

 private:
  // Nearest: the texel index along one axis (-1 and n stand for the border).
  static int wrap_nearest(TextureWrap wrap, float s, int n) {
    switch (wrap) {
      case TextureWrap::repeat:
        return wrap_index(floor_int(s * float(n)), n);
      case TextureWrap::mirrored_repeat: {
        const float f = std::floor(s);
        float m = s - f;
        if (static_cast<long long>(f) & 1) m = 1 - m;
        return std::clamp(int(std::floor(m * float(n))), 0, n - 1);
      }
      case TextureWrap::clamp:
      case TextureWrap::clamp_to_edge:
        return std::clamp(int(std::floor(std::clamp(s, 0.0f, 1.0f) * float(n))), 0, n - 1);
      case TextureWrap::clamp_to_border: {
        const float half = 0.5f / float(n);
        return std::clamp(int(std::floor(std::clamp(s, -half, 1 + half) * float(n))), -1, n);
      }
    }
    return 0;
  }

  struct Taps {
    int i0, i1;
    float a;
  };
  static Taps wrap_linear(TextureWrap wrap, float s, int n) {
    float u = 0;
    switch (wrap) {
      case TextureWrap::repeat:
        u = s * float(n) - 0.5f;
        break;
      case TextureWrap::mirrored_repeat: {
        const float f = std::floor(s);
        float m = s - f;
        if (static_cast<long long>(f) & 1) m = 1 - m;
        u = m * float(n) - 0.5f;
        break;
      }
      case TextureWrap::clamp:
      case TextureWrap::clamp_to_edge:
        u = std::clamp(s, 0.0f, 1.0f) * float(n) - 0.5f;
        break;
      case TextureWrap::clamp_to_border: {
        const float half = 0.5f / float(n);
        u = std::clamp(s, -half, 1 + half) * float(n) - 0.5f;
        break;
      }
    }
    const int fl = floor_int(u);
    Taps t{fl, fl + 1, u - float(fl)};
    switch (wrap) {
      case TextureWrap::repeat:
        t.i0 = wrap_index(t.i0, n);
        t.i1 = t.i0 + 1 == n ? 0 : t.i0 + 1;
        break;
      case TextureWrap::mirrored_repeat:
      case TextureWrap::clamp_to_edge:
        t.i0 = std::clamp(t.i0, 0, n - 1);
        t.i1 = std::clamp(t.i1, 0, n - 1);
        break;
      case TextureWrap::clamp:
      case TextureWrap::clamp_to_border:
        t.i0 = std::clamp(t.i0, -1, n);
        t.i1 = std::clamp(t.i1, -1, n);
        break;
    }
    return t;
  }

  Texel4 fetch(const TextureLevel& l, int i, int j) const {
    const int b = l.border;
    if (i < -b || i >= l.width + b || (!one_d_ && (j < -b || j >= l.height + b))) {
      return border_;
    }
    const int w = l.width + 2 * b;
    const int row = one_d_ ? 0 : j + b;
    return widen(l.base, l.texels[std::size_t(row) * std::size_t(w) + std::size_t(i + b)]);
  }

  static Texel4 mix(const Texel4& a, const Texel4& b, float w) {
    return {a.r + (b.r - a.r) * w, a.g + (b.g - a.g) * w, a.b + (b.b - a.b) * w,
            a.a + (b.a - a.a) * w};
  }

  Texel4 level(int k, bool linear, float s, float tc) const {
    const TextureLevel& l = t_->levels[std::size_t(k)];
    if (!linear) {
      const int i = wrap_nearest(t_->wrap_s, s, l.width);
      const int j = one_d_ ? 0 : wrap_nearest(t_->wrap_t, tc, l.height);
      return fetch(l, i, j);
    }
    const Taps x = wrap_linear(t_->wrap_s, s, l.width);
    if (one_d_) return mix(fetch(l, x.i0, 0), fetch(l, x.i1, 0), x.a);
    const Taps y = wrap_linear(t_->wrap_t, tc, l.height);
    const Texel4 bottom = mix(fetch(l, x.i0, y.i0), fetch(l, x.i1, y.i0), x.a);
    const Texel4 top = mix(fetch(l, x.i0, y.i1), fetch(l, x.i1, y.i1), x.a);
    return mix(bottom, top, y.a);
  }

  // The direct case: the texel fetch without the border test, widened by its base.
  Texel4 texel(const TextureLevel& l, int i, int j) const {
    const Rgba8 t = l.texels[std::size_t(j) * std::size_t(l.width) + std::size_t(i)];
    return {kUnitOfByte[t.r], kUnitOfByte[t.g], kUnitOfByte[t.b],
            l.base == TextureBase::rgba ? kUnitOfByte[t.a] : 1.0f};
  }

  // The same arithmetic as level() in the same order, so the results are the same bits.
  Texel4 direct(float s, float tc) const {
    const TextureLevel& l = t_->levels[std::size_t(base_level_)];
    if (t_->mag_filter == TextureFilter::nearest) {
      return texel(l, wrap_nearest(t_->wrap_s, s, l.width), wrap_nearest(t_->wrap_t, tc, l.height));
    }
    const Taps x = wrap_linear(t_->wrap_s, s, l.width);
    const Taps y = wrap_linear(t_->wrap_t, tc, l.height);
    const Texel4 bottom = mix(texel(l, x.i0, y.i0), texel(l, x.i1, y.i0), x.a);
    const Texel4 top = mix(texel(l, x.i0, y.i1), texel(l, x.i1, y.i1), x.a);
    return mix(bottom, top, y.a);
  }

  const Texture* t_ = nullptr;
  bool direct_ = false;
  bool one_d_ = false;
  float c_ = 0;
  int base_level_ = 0, last_level_ = 0;
  Texel4 border_{0, 0, 0, 0};
};

// The texture environment (GL 1.3 tables 3.22 and 3.23) on floats in [0, 1]; the result
// is clamped to [0, 1].
inline Texel4 combine_env(TextureEnvMode mode, TextureBase base, const Texel4& f, const Texel4& c,
                          const Texel4& env) {
  const bool has_color = base != TextureBase::alpha;
  const bool has_alpha = base == TextureBase::alpha || base == TextureBase::luminance_alpha ||
                         base == TextureBase::intensity || base == TextureBase::rgba;
  Texel4 out = f;
  switch (mode) {
    case TextureEnvMode::replace:
      if (has_color) out = {c.r, c.g, c.b, out.a};
      if (has_alpha) out.a = c.a;
      break;
    case TextureEnvMode::modulate:
      if (has_color) out = {f.r * c.r, f.g * c.g, f.b * c.b, out.a};
      if (has_alpha) out.a = f.a * c.a;
      break;
    case TextureEnvMode::add:
      if (has_color) out = {f.r + c.r, f.g + c.g, f.b + c.b, out.a};
      if (base == TextureBase::intensity) {
        out.a = f.a + c.a;
      } else if (has_alpha) {
        out.a = f.a * c.a;
      }
      break;
    case TextureEnvMode::blend:
      if (has_color) {
        out = {f.r * (1 - c.r) + env.r * c.r, f.g * (1 - c.g) + env.g * c.g,
               f.b * (1 - c.b) + env.b * c.b, out.a};
      }
      if (base == TextureBase::intensity) {
        out.a = f.a * (1 - c.a) + env.a * c.a;
      } else if (has_alpha) {
        out.a = f.a * c.a;
      }
      break;
    case TextureEnvMode::decal:
      if (base == TextureBase::rgb) {
        out = {c.r, c.g, c.b, f.a};
      } else if (base == TextureBase::rgba) {
        out = {f.r * (1 - c.a) + c.r * c.a, f.g * (1 - c.a) + c.g * c.a,
               f.b * (1 - c.a) + c.b * c.a, f.a};
      }
      break;
  }
  return {std::clamp(out.r, 0.0f, 1.0f), std::clamp(out.g, 0.0f, 1.0f),
          std::clamp(out.b, 0.0f, 1.0f), std::clamp(out.a, 0.0f, 1.0f)};
}

}  // namespace rastrum::render3d::detail

#include "rastrum/render3d/texture.hpp"

#include <algorithm>
#include <cmath>

namespace rastrum::render3d {

namespace {

bool uses_mipmaps(TextureFilter f) {
  return f != TextureFilter::nearest && f != TextureFilter::linear;
}

const TextureLevel* level_at(const Texture& t, int k) {
  if (k < 0 || std::size_t(k) >= t.levels.size()) return nullptr;
  const TextureLevel& l = t.levels[std::size_t(k)];
  return l.width > 0 && l.height > 0 ? &l : nullptr;
}

int floor_log2(int v) {
  int k = 0;
  while (v > 1) {
    v >>= 1;
    ++k;
  }
  return k;
}

// The texel index for coordinate u (texel space) of a size-n level along one axis, for
// nearest sampling; -1 and n stand for the border.
int wrap_nearest(TextureWrap wrap, float s, int n) {
  switch (wrap) {
    case TextureWrap::repeat: {
      const float u = s * float(n);
      const long long i = static_cast<long long>(std::floor(u));
      long long m = i % n;
      if (m < 0) m += n;
      return int(m);
    }
    case TextureWrap::mirrored_repeat: {
      // GL 1.4: s' = frac(s) mirrored on odd integer parts.
      const float f = std::floor(s);
      float m = s - f;
      if (static_cast<long long>(f) & 1) m = 1 - m;
      const int i = int(std::floor(m * float(n)));
      return std::clamp(i, 0, n - 1);
    }
    case TextureWrap::clamp:
    case TextureWrap::clamp_to_edge: {
      const float c = std::clamp(s, 0.0f, 1.0f);
      return std::clamp(int(std::floor(c * float(n))), 0, n - 1);
    }
    case TextureWrap::clamp_to_border: {
      const float half = 0.5f / float(n);
      const float c = std::clamp(s, -half, 1 + half);
      return std::clamp(int(std::floor(c * float(n))), -1, n);
    }
  }
  return 0;
}

// The two texel indices and the weight of the second for linear sampling along one axis.
struct LinearTaps {
  int i0, i1;
  float a;
};

LinearTaps wrap_linear(TextureWrap wrap, float s, int n) {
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
  const float fl = std::floor(u);
  LinearTaps t{int(fl), int(fl) + 1, u - fl};
  switch (wrap) {
    case TextureWrap::repeat: {
      t.i0 %= n;
      if (t.i0 < 0) t.i0 += n;
      t.i1 = t.i0 + 1 == n ? 0 : t.i0 + 1;
      break;
    }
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

struct Sampler {
  const Texture& tex;
  const TextureLevel& level;
  bool one_d;
  RgbaF border;

  RgbaF fetch(int i, int j) const {
    const int b = level.border;
    const bool outside_i = i < -b || i >= level.width + b;
    const bool outside_j = !one_d && (j < -b || j >= level.height + b);
    if (outside_i || outside_j) return border;
    return widen_texel(level.base, level.at(i, one_d ? 0 : j, one_d));
  }

  RgbaF nearest(float s, float t) const {
    const int i = wrap_nearest(tex.wrap_s, s, level.width);
    const int j = one_d ? 0 : wrap_nearest(tex.wrap_t, t, level.height);
    return fetch(i, j);
  }

  RgbaF linear(float s, float t) const {
    const LinearTaps x = wrap_linear(tex.wrap_s, s, level.width);
    if (one_d) {
      const RgbaF a = fetch(x.i0, 0), b = fetch(x.i1, 0);
      return mix(a, b, x.a);
    }
    const LinearTaps y = wrap_linear(tex.wrap_t, t, level.height);
    const RgbaF bottom = mix(fetch(x.i0, y.i0), fetch(x.i1, y.i0), x.a);
    const RgbaF top = mix(fetch(x.i0, y.i1), fetch(x.i1, y.i1), x.a);
    return mix(bottom, top, y.a);
  }

  static RgbaF mix(RgbaF a, RgbaF b, float w) {
    return {a.r + (b.r - a.r) * w, a.g + (b.g - a.g) * w, a.b + (b.b - a.b) * w,
            a.a + (b.a - a.a) * w};
  }
};

RgbaF sample_level(const Texture& t, int k, bool linear, float s, float tc) {
  const TextureLevel& level = t.levels[std::size_t(k)];
  const Sampler sampler{t, level, t.dimensions == 1, widen_border(level.base, t.border_color)};
  return linear ? sampler.linear(s, tc) : sampler.nearest(s, tc);
}

}  // namespace

TextureBase texture_base(const Texture& texture) {
  const TextureLevel* l = level_at(texture, texture.base_level);
  return l != nullptr ? l->base : TextureBase::rgba;
}

int texture_last_level(const Texture& t) {
  const TextureLevel* b = level_at(t, t.base_level);
  if (b == nullptr) return t.base_level;
  const int size = t.dimensions == 1 ? b->width : std::max(b->width, b->height);
  return std::min(floor_log2(size) + t.base_level, t.max_level);
}

bool texture_complete(const Texture& t) {
  if (t.base_level < 0 || t.max_level < t.base_level) return false;
  const TextureLevel* b = level_at(t, t.base_level);
  if (b == nullptr) return false;
  if (!uses_mipmaps(t.min_filter)) return true;
  const int last = texture_last_level(t);
  for (int k = t.base_level + 1; k <= last; ++k) {
    const TextureLevel* l = level_at(t, k);
    const int shift = k - t.base_level;
    if (l == nullptr || l->border != b->border || l->base != b->base) return false;
    if (l->width != std::max(1, b->width >> shift)) return false;
    if (t.dimensions == 2 && l->height != std::max(1, b->height >> shift)) return false;
  }
  return true;
}

RgbaF widen_texel(TextureBase base, Rgba8 texel) {
  const RgbaF c = to_float(texel);
  switch (base) {
    case TextureBase::alpha:
      return {0, 0, 0, c.a};
    case TextureBase::luminance:
      return {c.r, c.r, c.r, 1};
    case TextureBase::luminance_alpha:
      return {c.r, c.r, c.r, c.a};
    case TextureBase::intensity:
      return {c.r, c.r, c.r, c.r};
    case TextureBase::rgb:
      return {c.r, c.g, c.b, 1};
    case TextureBase::rgba:
      return c;
  }
  return c;
}

RgbaF widen_border(TextureBase base, RgbaF b) {
  const RgbaF c{std::clamp(b.r, 0.0f, 1.0f), std::clamp(b.g, 0.0f, 1.0f),
                std::clamp(b.b, 0.0f, 1.0f), std::clamp(b.a, 0.0f, 1.0f)};
  switch (base) {
    case TextureBase::alpha:
      return {0, 0, 0, c.a};
    case TextureBase::luminance:
      return {c.r, c.r, c.r, 1};
    case TextureBase::luminance_alpha:
      return {c.r, c.r, c.r, c.a};
    case TextureBase::intensity:
      return {c.r, c.r, c.r, c.r};
    case TextureBase::rgb:
      return {c.r, c.g, c.b, 1};
    case TextureBase::rgba:
      return c;
  }
  return c;
}

RgbaF sample_texture(const Texture& t, float s, float tc, float lambda) {
  lambda = std::isnan(lambda) ? t.min_lod : std::clamp(lambda, t.min_lod, t.max_lod);
  const bool mag_linear = t.mag_filter == TextureFilter::linear;
  const float c = mag_linear && (t.min_filter == TextureFilter::nearest_mipmap_nearest ||
                                 t.min_filter == TextureFilter::linear_mipmap_nearest)
                      ? 0.5f
                      : 0.0f;
  const int base = t.base_level;
  if (lambda <= c) return sample_level(t, base, mag_linear, s, tc);
  switch (t.min_filter) {
    case TextureFilter::nearest:
      return sample_level(t, base, false, s, tc);
    case TextureFilter::linear:
      return sample_level(t, base, true, s, tc);
    case TextureFilter::nearest_mipmap_nearest:
    case TextureFilter::linear_mipmap_nearest: {
      const int q = texture_last_level(t);
      const int d = lambda <= 0.5f ? base : std::min(q, base + int(std::ceil(lambda + 0.5f)) - 1);
      return sample_level(t, d, t.min_filter == TextureFilter::linear_mipmap_nearest, s, tc);
    }
    case TextureFilter::nearest_mipmap_linear:
    case TextureFilter::linear_mipmap_linear: {
      const int q = texture_last_level(t);
      const bool lin = t.min_filter == TextureFilter::linear_mipmap_linear;
      if (lambda >= float(q - base)) return sample_level(t, q, lin, s, tc);
      const int d1 = base + int(std::floor(lambda));
      const float f = lambda - std::floor(lambda);
      const RgbaF a = sample_level(t, d1, lin, s, tc);
      const RgbaF b = sample_level(t, d1 + 1, lin, s, tc);
      return {(1 - f) * a.r + f * b.r, (1 - f) * a.g + f * b.g, (1 - f) * a.b + f * b.b,
              (1 - f) * a.a + f * b.a};
    }
  }
  return sample_level(t, base, false, s, tc);
}

RgbaF apply_texture_env(TextureEnvMode mode, TextureBase base, RgbaF f, RgbaF c, RgbaF env) {
  const bool has_color = base != TextureBase::alpha;
  const bool has_alpha = base == TextureBase::alpha || base == TextureBase::luminance_alpha ||
                         base == TextureBase::intensity || base == TextureBase::rgba;
  RgbaF out = f;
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

}  // namespace rastrum::render3d

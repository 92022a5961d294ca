#include "rastrum/render3d/texture.hpp"

#include "render3d/texture_sampler_p.hpp"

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
  const detail::Texel4 c = detail::widen(base, texel);
  return {c.r, c.g, c.b, c.a};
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
  const detail::Texel4 c = detail::TextureSampler(t).sample(s, tc, lambda);
  return {c.r, c.g, c.b, c.a};
}

RgbaF apply_texture_env(TextureEnvMode mode, TextureBase base, RgbaF f, RgbaF c, RgbaF env) {
  const detail::Texel4 out = detail::combine_env(
      mode, base, {f.r, f.g, f.b, f.a}, {c.r, c.g, c.b, c.a}, {env.r, env.g, env.b, env.a});
  return {out.r, out.g, out.b, out.a};
}

}  // namespace rastrum::render3d

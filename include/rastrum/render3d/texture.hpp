// Texture images, texture sampling and the texture environment with OpenGL 1.3 semantics
// (GL 1.3 specification sections 2.10.4 and 3.8).
//
// A texture holds its mipmap levels as 8-bit texels in their base internal format's
// components (an alpha texture keeps only alpha, a luminance texture one value), widened
// to RGBA by `texel` the way GL's table 3.21 widens them for the texture environment.
// Coordinates are GL's: texel (i, j) of a level covers [i, i + 1) x [j, j + 1) in texel
// space, u = s * width and v = t * height, row 0 at t = 0.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::render3d {

// GL's base internal formats (table 3.15): which components a texel has.
enum class TextureBase { alpha, luminance, luminance_alpha, intensity, rgb, rgba };
enum class TextureFilter {
  nearest,
  linear,
  nearest_mipmap_nearest,
  linear_mipmap_nearest,
  nearest_mipmap_linear,
  linear_mipmap_linear
};
enum class TextureWrap { repeat, clamp, clamp_to_edge, clamp_to_border, mirrored_repeat };
enum class TextureEnvMode { modulate, decal, blend, replace, add };
enum class TexGenMode { object_linear, eye_linear, sphere_map };

// One mipmap level: (width + 2 border) x (height + 2 border) texels stored bottom row first
// (a 1D level has height 1 and no border rows). Widths and heights exclude the border.
struct TextureLevel {
  int width = 0, height = 0, border = 0;
  TextureBase base = TextureBase::rgba;  // each level has its own (completeness compares them)
  std::vector<Rgba8> texels;
  // Texel (i, j) for i in [-border, width + border), j likewise (j = 0 for 1D levels).
  Rgba8 at(int i, int j, bool one_d) const {
    const int w = width + 2 * border;
    const int row = one_d ? 0 : j + border;
    return texels[std::size_t(row) * std::size_t(w) + std::size_t(i + border)];
  }
};

struct Texture {
  int dimensions = 2;                // 1 or 2
  std::vector<TextureLevel> levels;  // level k at index k; an empty level has width 0
  TextureFilter min_filter = TextureFilter::nearest_mipmap_linear;
  TextureFilter mag_filter = TextureFilter::linear;
  TextureWrap wrap_s = TextureWrap::repeat, wrap_t = TextureWrap::repeat;
  RgbaF border_color{0, 0, 0, 0};
  float min_lod = -1000, max_lod = 1000;
  int base_level = 0, max_level = 1000;
};

// Whether texturing with `texture` is possible (GL 1.3 section 3.8.10): the base level
// exists and, when the minification filter uses mipmaps, every level from the base one
// down to 1 x 1 (or to max_level) exists with halved sizes, the same border and the same
// format. A texture that is not complete turns texturing off for its unit.
bool texture_complete(const Texture& texture);

// The last level a complete mipmapped texture samples (GL's q).
int texture_last_level(const Texture& texture);

// The base format of the texture's base level (the environment's format).
TextureBase texture_base(const Texture& texture);

// The texel components of a level widened to RGBA as the environment sees them:
// luminance L gives (L, L, L, 1), intensity I gives (I, I, I, I), alpha A gives
// (0, 0, 0, A). The border colour of GL_CLAMP and GL_CLAMP_TO_BORDER goes through the
// same widening.
RgbaF widen_texel(TextureBase base, Rgba8 texel);
RgbaF widen_border(TextureBase base, RgbaF border);

// Samples `texture` (complete) at (s, t) with level of detail lambda (GL 1.3 section
// 3.8.8: lambda <= c magnifies, c = 0.5 when the magnification filter is linear and the
// minification filter is nearest_mipmap_nearest or linear_mipmap_nearest, else 0).
RgbaF sample_texture(const Texture& texture, float s, float t, float lambda);

// The texture environment (GL 1.3 tables 3.22 and 3.23): fragment colour f, texture colour
// c (already widened), environment colour env; the result is clamped to [0, 1].
RgbaF apply_texture_env(TextureEnvMode mode, TextureBase base, RgbaF f, RgbaF c, RgbaF env);

struct TexGenCoord {
  bool enabled = false;
  TexGenMode mode = TexGenMode::eye_linear;
  Vec4 object_plane{0, 0, 0, 0};
  // In eye coordinates: glTexGen stores the plane times the inverse of the modelview in
  // force (as glClipPlane does).
  Vec4 eye_plane{0, 0, 0, 0};
};

// GL's initial texture-generation planes: s takes x, t takes y (object and eye planes).
inline std::array<TexGenCoord, 4> default_texgen() {
  std::array<TexGenCoord, 4> g{};
  g[0].object_plane = g[0].eye_plane = {1, 0, 0, 0};
  g[1].object_plane = g[1].eye_plane = {0, 1, 0, 0};
  return g;
}

// Texturing for a draw call (one texture unit). A null `texture` means texturing is off:
// no target enabled, or the bound texture is not complete.
struct TextureUnitState {
  std::shared_ptr<const Texture> texture;
  TextureEnvMode env_mode = TextureEnvMode::modulate;
  RgbaF env_color{0, 0, 0, 0};
  std::array<TexGenCoord, 4> texgen = default_texgen();  // s, t, r, q
  Mat4 matrix = Mat4::identity();                        // the texture matrix stack's top
};

}  // namespace rastrum::render3d

// Textures (GL 1.3 section 3.8): texture objects, images, parameters, the environment and
// texture-coordinate generation. The pipeline samples the bound texture; this file keeps
// GL's objects and turns client images into texels.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/pixels_p.hpp"
#include "gl/state_p.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::gl {

using render3d::Texture;
using render3d::TextureBase;
using render3d::TextureFilter;
using render3d::TextureLevel;
using render3d::TextureWrap;

namespace {

// What an internal format stores: its base format and the bits kept per component (the
// formats of at most 8 bits a component that Mesa also stores with fewer bits keep their
// own; every other one is stored with 8).
struct InternalFormat {
  TextureBase base = TextureBase::rgba;
  int red = 0, green = 0, blue = 0, alpha = 0, luminance = 0, intensity = 0;
};

std::optional<InternalFormat> internal_format(GLint f) {
  using B = TextureBase;
  switch (f) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
      return InternalFormat{B::alpha, 0, 0, 0, 8, 0, 0};
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
      return InternalFormat{B::luminance, 0, 0, 0, 0, 8, 0};
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
      return InternalFormat{B::luminance_alpha, 0, 0, 0, 8, 8, 0};
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
      return InternalFormat{B::intensity, 0, 0, 0, 0, 0, 8};
    case GL_R3_G3_B2:
      return InternalFormat{B::rgb, 3, 3, 2, 0, 0, 0};
    case GL_RGB4:
    case GL_RGB5:
      return InternalFormat{B::rgb, 5, 6, 5, 0, 0, 0};
    case 3:
    case GL_RGB:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
      return InternalFormat{B::rgb, 8, 8, 8, 0, 0, 0};
    case GL_RGBA2:
    case GL_RGBA4:
      return InternalFormat{B::rgba, 4, 4, 4, 4, 0, 0};
    case GL_RGB5_A1:
      return InternalFormat{B::rgba, 5, 5, 5, 1, 0, 0};
    case 4:
    case GL_RGBA:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
      return InternalFormat{B::rgba, 8, 8, 8, 8, 0, 0};
    default:
      return std::nullopt;
  }
}

// v in [0, 1] kept with `bits` bits, widened back to 8 by replicating the bits.
std::uint8_t quantize(float v, int bits) {
  v = std::clamp(v, 0.0f, 1.0f);
  if (bits >= 8) return std::uint8_t(std::lround(v * 255.0f));
  if (bits <= 0) return 0;
  const int max = (1 << bits) - 1;
  const int q = int(std::lround(v * float(max)));
  int out = 0;
  for (int shift = 8 - bits; shift > -bits; shift -= bits)
    out |= shift >= 0 ? q << shift : q >> -shift;
  return std::uint8_t(out & 0xFF);
}

Rgba8 texel_from(const InternalFormat& f, const float* c) {
  switch (f.base) {
    case TextureBase::alpha:
      return {0, 0, 0, quantize(c[3], f.alpha)};
    case TextureBase::luminance:
      return {quantize(c[0], f.luminance), 0, 0, 255};
    case TextureBase::luminance_alpha:
      return {quantize(c[0], f.luminance), 0, 0, quantize(c[3], f.alpha)};
    case TextureBase::intensity:
      return {quantize(c[0], f.intensity), 0, 0, 255};
    case TextureBase::rgb:
      return {quantize(c[0], f.red), quantize(c[1], f.green), quantize(c[2], f.blue), 255};
    case TextureBase::rgba:
      return {quantize(c[0], f.red), quantize(c[1], f.green), quantize(c[2], f.blue),
              quantize(c[3], f.alpha)};
  }
  return {};
}

// The level's texels as RGBA floats the way glGetTexImage returns them (luminance in red).
std::vector<float> level_floats(const TextureLevel& l, bool one_d) {
  const int w = l.width + 2 * l.border, h = one_d ? 1 : l.height + 2 * l.border;
  std::vector<float> out(std::size_t(w) * std::size_t(h) * 4);
  for (std::size_t k = 0; k < std::size_t(w) * std::size_t(h); ++k) {
    const Rgba8 t = l.texels[k];
    const RgbaF c = to_float(t);
    float* o = &out[k * 4];
    switch (l.base) {
      case TextureBase::alpha:
        o[0] = o[1] = o[2] = 0, o[3] = c.a;
        break;
      case TextureBase::luminance:
      case TextureBase::intensity:
        o[0] = c.r, o[1] = o[2] = 0, o[3] = 1;
        break;
      case TextureBase::luminance_alpha:
        o[0] = c.r, o[1] = o[2] = 0, o[3] = c.a;
        break;
      case TextureBase::rgb:
        o[0] = c.r, o[1] = c.g, o[2] = c.b, o[3] = 1;
        break;
      case TextureBase::rgba:
        o[0] = c.r, o[1] = c.g, o[2] = c.b, o[3] = c.a;
        break;
    }
  }
  return out;
}

Texture& writable(TextureObject& o) {
  // A draw still waiting to be rasterized may hold the texture: change a copy.
  if (o.texture.use_count() > 1) o.texture = std::make_shared<Texture>(*o.texture);
  return *o.texture;
}

int dims_of(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D:
    case GL_PROXY_TEXTURE_1D:
      return 1;
    case GL_TEXTURE_2D:
    case GL_PROXY_TEXTURE_2D:
      return 2;
    default:
      return 0;
  }
}

bool is_proxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D;
}

TextureObject* object_for(Context::State& s, GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D:
    case GL_TEXTURE_2D:
      return &bound_texture(s, target);
    case GL_PROXY_TEXTURE_1D:
      return &s.proxy_1d;
    case GL_PROXY_TEXTURE_2D:
      return &s.proxy_2d;
    default:
      return nullptr;
  }
}

// Validates glTexImage's sizes; GL_NO_ERROR when they are acceptable. Sizes need not be
// powers of two (as in GL 2.0 and Mesa).
GLenum check_image_size(int dims, GLint level, GLsizei width, GLsizei height, GLint border) {
  if (level < 0 || level >= kMaxTextureLevels) return GL_INVALID_VALUE;
  if (border != 0 && border != 1) return GL_INVALID_VALUE;
  if (width < 2 * border || width - 2 * border > kMaxTextureSize) return GL_INVALID_VALUE;
  if (dims == 2 && (height < 2 * border || height - 2 * border > kMaxTextureSize)) {
    return GL_INVALID_VALUE;
  }
  return GL_NO_ERROR;
}

// Stores a level from RGBA floats (rows bottom to top, border included).
void store_level(Context::State& s, GLenum target, GLint level, GLint internal, GLsizei width,
                 GLsizei height, GLint border, const std::vector<float>& rgba) {
  TextureObject* o = object_for(s, target);
  const int dims = dims_of(target);
  const InternalFormat f = *internal_format(internal);
  Texture& t = writable(*o);
  t.dimensions = dims;
  if (t.levels.size() <= std::size_t(level)) t.levels.resize(std::size_t(level) + 1);
  TextureLevel& l = t.levels[std::size_t(level)];
  l.width = width - 2 * border;
  l.height = dims == 1 ? 1 : height - 2 * border;
  l.border = border;
  l.base = f.base;
  const std::size_t n = std::size_t(width) * std::size_t(dims == 1 ? 1 : height);
  l.texels.assign(n, Rgba8{});
  if (!is_proxy(target)) {
    for (std::size_t k = 0; k < n; ++k)
      l.texels[k] = texel_from(f, &rgba[k * 4]);
  }
  o->internal_format[std::size_t(level)] = internal;
}

void clear_level(TextureObject& o, GLint level) {
  Texture& t = writable(o);
  if (t.levels.size() > std::size_t(level)) t.levels[std::size_t(level)] = TextureLevel{};
  o.internal_format[std::size_t(level)] = 0;
}

std::optional<TextureFilter> filter_from(GLenum e, bool minifying) {
  switch (e) {
    case GL_NEAREST:
      return TextureFilter::nearest;
    case GL_LINEAR:
      return TextureFilter::linear;
    default:
      break;
  }
  if (!minifying) return std::nullopt;
  switch (e) {
    case GL_NEAREST_MIPMAP_NEAREST:
      return TextureFilter::nearest_mipmap_nearest;
    case GL_LINEAR_MIPMAP_NEAREST:
      return TextureFilter::linear_mipmap_nearest;
    case GL_NEAREST_MIPMAP_LINEAR:
      return TextureFilter::nearest_mipmap_linear;
    case GL_LINEAR_MIPMAP_LINEAR:
      return TextureFilter::linear_mipmap_linear;
    default:
      return std::nullopt;
  }
}

std::optional<TextureWrap> wrap_from(GLenum e) {
  switch (e) {
    case GL_REPEAT:
      return TextureWrap::repeat;
    case GL_CLAMP:
      return TextureWrap::clamp;
    case GL_CLAMP_TO_EDGE:
      return TextureWrap::clamp_to_edge;
    case GL_CLAMP_TO_BORDER:
      return TextureWrap::clamp_to_border;
    case GL_MIRRORED_REPEAT:
      return TextureWrap::mirrored_repeat;
    default:
      return std::nullopt;
  }
}

std::optional<render3d::TextureEnvMode> env_mode_from(GLenum e) {
  using M = render3d::TextureEnvMode;
  switch (e) {
    case GL_MODULATE:
      return M::modulate;
    case GL_DECAL:
      return M::decal;
    case GL_BLEND:
      return M::blend;
    case GL_REPLACE:
      return M::replace;
    case GL_ADD:
      return M::add;
    default:
      return std::nullopt;
  }
}

int coord_index(GLenum coord) {
  switch (coord) {
    case GL_S:
      return 0;
    case GL_T:
      return 1;
    case GL_R:
      return 2;
    case GL_Q:
      return 3;
    default:
      return -1;
  }
}

// The framebuffer's colours in a rectangle as RGBA floats (outside the buffer: 0).
std::vector<float> read_color_rect(Context::State& s, GLint x, GLint y, GLsizei w, GLsizei h) {
  s.renderer.flush();
  std::vector<float> out(std::size_t(w) * std::size_t(h) * 4, 0.0f);
  const Image& img = s.framebuffer.color();
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const long long px = (long long)x + i, py = (long long)y + j;
      if (px < 0 || py < 0 || px >= img.width() || py >= img.height()) continue;
      const RgbaF c = to_float(img.at(int(px), int(py)));
      float* o = &out[(std::size_t(j) * std::size_t(w) + std::size_t(i)) * 4];
      o[0] = c.r, o[1] = c.g, o[2] = c.b, o[3] = c.a;
    }
  }
  return out;
}

}  // namespace

TextureObject& bound_texture(Context::State& s, GLenum target) {
  const bool one_d = target == GL_TEXTURE_1D;
  const GLuint name = one_d ? s.server.textures.bound_1d : s.server.textures.bound_2d;
  if (name == 0) return one_d ? s.default_1d : s.default_2d;
  return s.textures[name];
}

TextureParameters texture_parameters(const TextureObject& o) {
  const Texture& t = *o.texture;
  return {o.min_filter, o.mag_filter, o.wrap_s,  o.wrap_t,     t.border_color,
          o.priority,   t.min_lod,    t.max_lod, t.base_level, t.max_level};
}

void set_texture_parameters(TextureObject& o, const TextureParameters& p) {
  o.min_filter = p.min_filter;
  o.mag_filter = p.mag_filter;
  o.wrap_s = p.wrap_s;
  o.wrap_t = p.wrap_t;
  o.priority = p.priority;
  Texture& t = writable(o);
  t.min_filter = *filter_from(p.min_filter, true);
  t.mag_filter = *filter_from(p.mag_filter, false);
  t.wrap_s = *wrap_from(p.wrap_s);
  t.wrap_t = *wrap_from(p.wrap_t);
  t.border_color = p.border_color;
  t.min_lod = p.min_lod;
  t.max_lod = p.max_lod;
  t.base_level = p.base_level;
  t.max_level = p.max_level;
}

void prepare_texturing(Context::State& s) {
  render3d::TextureUnitState& tu = s.server.rs.texture;
  tu.texture.reset();
  const Server& v = s.server;
  GLenum target = 0;
  if (v.texture_2d) {
    target = GL_TEXTURE_2D;
  } else if (v.texture_1d) {
    target = GL_TEXTURE_1D;
  }
  for (int k = 0; k < 4; ++k)
    tu.texgen[std::size_t(k)].enabled = v.texture_gen[std::size_t(k)];
  tu.matrix = s.texture.top();
  if (target == 0) return;
  TextureObject& o = bound_texture(s, target);
  if (render3d::texture_complete(*o.texture)) tu.texture = o.texture;
}

void release_texturing(Context::State& s) {
  s.server.rs.texture.texture.reset();
}

// ---- Texture images ----------------------------------------------------------------------

void Context::TexImage(GLenum target, GLint level, GLint internalformat, GLsizei width,
                       GLsizei height, GLint border, GLenum format, GLenum type,
                       const void* pixels) {
  State& s = *state_;
  const int dims = dims_of(target);
  if (s.recording() && !is_proxy(target) && dims != 0) {
    // Compiled: the image is unpacked now, with the pixel-store state of now.
    if (check_color_format_type(format, type) != GL_NO_ERROR || !internal_format(internalformat) ||
        check_image_size(dims, level, width, height, border) != GL_NO_ERROR) {
      if (record(s, [=](Context& c) {
            c.TexImage(target, level, internalformat, width, height, border, format, type, nullptr);
          }))
        return;
    } else {
      auto image = std::make_shared<std::vector<float>>(
          unpack_color_image(s.client.unpack, width, dims == 1 ? 1 : height, format, type, pixels));
      if (record(s, [=](Context& c) {
            if (c.state_->refuse_inside_begin_end()) return;
            // The pixel transfer applies when the list runs.
            std::vector<float> rgba = *image;
            transfer_rgba(c.state_->server.pixel, rgba.data(), rgba.size() / 4);
            store_level(*c.state_, target, level, internalformat, width, dims == 1 ? 1 : height,
                        border, rgba);
          }))
        return;
    }
  }
  if (s.refuse_inside_begin_end()) return;
  if (dims == 0) return s.set_error(GL_INVALID_ENUM);
  if (dims == 1) height = 1;
  if (const GLenum e = check_color_format_type(format, type); e != GL_NO_ERROR) {
    return s.set_error(e);
  }
  if (!internal_format(internalformat)) return s.set_error(GL_INVALID_VALUE);
  const GLenum size_error = check_image_size(dims, level, width, dims == 1 ? 2 : height, border);
  if (is_proxy(target)) {
    TextureObject& o = *object_for(s, target);
    if (size_error != GL_NO_ERROR) {
      if (level >= 0 && level < kMaxTextureLevels) clear_level(o, level);
      return;
    }
    store_level(s, target, level, internalformat, width, height, border, {});
    return;
  }
  if (size_error != GL_NO_ERROR) return s.set_error(size_error);
  std::vector<float> rgba =
      unpack_color_image(s.client.unpack, width, height, format, type, pixels);
  transfer_rgba(s.server.pixel, rgba.data(), rgba.size() / 4);
  store_level(s, target, level, internalformat, width, height, border, rgba);
}

void Context::TexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                          GLsizei height, GLenum format, GLenum type, const void* pixels) {
  State& s = *state_;
  const int dims = target == GL_TEXTURE_1D ? 1 : (target == GL_TEXTURE_2D ? 2 : 0);
  if (s.recording() && dims != 0 && check_color_format_type(format, type) == GL_NO_ERROR &&
      width >= 0 && height >= 0) {
    auto image = std::make_shared<std::vector<float>>(
        unpack_color_image(s.client.unpack, width, dims == 1 ? 1 : height, format, type, pixels));
    // Replayed from floats: RGBA floats in GL's default unpacking.
    if (record(s, [=](Context& c) {
          const PixelStoreModes saved = c.state_->client.unpack;
          c.state_->client.unpack = PixelStoreModes{};
          c.TexSubImage(target, level, xoffset, yoffset, width, height, GL_RGBA, GL_FLOAT,
                        image->data());
          c.state_->client.unpack = saved;
        }))
      return;
  }
  if (s.refuse_inside_begin_end()) return;
  if (dims == 0) return s.set_error(GL_INVALID_ENUM);
  if (dims == 1) {
    yoffset = 0;
    height = 1;
  }
  if (const GLenum e = check_color_format_type(format, type); e != GL_NO_ERROR) {
    return s.set_error(e);
  }
  if (level < 0 || level >= kMaxTextureLevels) return s.set_error(GL_INVALID_VALUE);
  TextureObject& o = bound_texture(s, target);
  if (o.texture->levels.size() <= std::size_t(level) ||
      o.internal_format[std::size_t(level)] == 0) {
    return s.set_error(GL_INVALID_OPERATION);
  }
  const TextureLevel& l = o.texture->levels[std::size_t(level)];
  const int b = l.border;
  if (width < 0 || height < 0 || xoffset < -b || yoffset < -b ||
      (long long)xoffset + width > l.width + b ||
      (dims == 2 && (long long)yoffset + height > l.height + b)) {
    return s.set_error(GL_INVALID_VALUE);
  }
  if (width == 0 || height == 0) return;
  std::vector<float> rgba =
      unpack_color_image(s.client.unpack, width, height, format, type, pixels);
  transfer_rgba(s.server.pixel, rgba.data(), rgba.size() / 4);
  const InternalFormat f = *internal_format(o.internal_format[std::size_t(level)]);
  TextureLevel& w = writable(o).levels[std::size_t(level)];
  const int stride = w.width + 2 * b;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const std::size_t at = std::size_t(dims == 1 ? 0 : yoffset + j + b) * std::size_t(stride) +
                             std::size_t(xoffset + i + b);
      w.texels[at] =
          texel_from(f, &rgba[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * 4]);
    }
  }
}

void Context::CopyTexImage(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                           GLsizei width, GLsizei height, GLint border) {
  State& s = *state_;
  if (record(s, [=](Context& c) {
        c.CopyTexImage(target, level, internalformat, x, y, width, height, border);
      }))
    return;
  if (s.refuse_inside_begin_end()) return;
  const int dims = target == GL_TEXTURE_1D ? 1 : (target == GL_TEXTURE_2D ? 2 : 0);
  if (dims == 0) return s.set_error(GL_INVALID_ENUM);
  if (dims == 1) height = 1;
  if (!internal_format(GLint(internalformat))) return s.set_error(GL_INVALID_VALUE);
  if (const GLenum e = check_image_size(dims, level, width, dims == 1 ? 2 : height, border);
      e != GL_NO_ERROR) {
    return s.set_error(e);
  }
  std::vector<float> rgba = read_color_rect(s, x, y, width, height);
  transfer_rgba(s.server.pixel, rgba.data(), rgba.size() / 4);
  store_level(s, target, level, GLint(internalformat), width, height, border, rgba);
}

void Context::CopyTexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                              GLint y, GLsizei width, GLsizei height) {
  State& s = *state_;
  if (record(s, [=](Context& c) {
        c.CopyTexSubImage(target, level, xoffset, yoffset, x, y, width, height);
      }))
    return;
  if (s.refuse_inside_begin_end()) return;
  const int dims = target == GL_TEXTURE_1D ? 1 : (target == GL_TEXTURE_2D ? 2 : 0);
  if (dims == 0) return s.set_error(GL_INVALID_ENUM);
  if (dims == 1) height = 1;
  if (width < 0 || height < 0) return s.set_error(GL_INVALID_VALUE);
  const std::vector<float> rgba = read_color_rect(s, x, y, width, height);
  const PixelStoreModes saved = s.client.unpack;
  s.client.unpack = PixelStoreModes{};
  TexSubImage(target, level, xoffset, yoffset, width, height, GL_RGBA, GL_FLOAT, rgba.data());
  state_->client.unpack = saved;
}

void Context::GetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  const int dims = target == GL_TEXTURE_1D ? 1 : (target == GL_TEXTURE_2D ? 2 : 0);
  if (dims == 0) return s.set_error(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return s.set_error(GL_INVALID_VALUE);
  if (const GLenum e = check_color_format_type(format, type); e != GL_NO_ERROR) {
    return s.set_error(e);
  }
  const TextureObject& o = bound_texture(s, target);
  if (o.texture->levels.size() <= std::size_t(level) || pixels == nullptr) return;
  const TextureLevel& l = o.texture->levels[std::size_t(level)];
  if (l.texels.empty()) return;
  const int w = l.width + 2 * l.border, h = dims == 1 ? 1 : l.height + 2 * l.border;
  const std::vector<float> rgba = level_floats(l, dims == 1);
  // Luminance is returned as red alone (GL 1.3 section 6.1.4), not summed.
  PixelStoreModes modes = s.client.pack;
  if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) {
    std::vector<float> only_red = rgba;
    for (std::size_t k = 0; k < only_red.size(); k += 4)
      only_red[k + 1] = only_red[k + 2] = 0;
    pack_color_image(modes, w, h, format, type, only_red.data(), pixels);
    return;
  }
  pack_color_image(modes, w, h, format, type, rgba.data(), pixels);
}

// ---- Parameters ---------------------------------------------------------------------------

void Context::TexParameter(GLenum target, GLenum pname, const GLfloat* params) {
  State& s = *state_;
  const int count = pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
  std::array<GLfloat, 4> values{};
  std::copy(params, params + count, values.begin());
  if (record(s, [=](Context& c) { c.TexParameter(target, pname, values.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return s.set_error(GL_INVALID_ENUM);
  TextureObject& o = bound_texture(s, target);
  const GLfloat p = values[0];
  const GLenum e = GLenum(p);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
    case GL_TEXTURE_MAG_FILTER: {
      const bool min = pname == GL_TEXTURE_MIN_FILTER;
      const auto f = filter_from(e, min);
      if (!f || GLfloat(e) != p) return s.set_error(GL_INVALID_ENUM);
      (min ? o.min_filter : o.mag_filter) = e;
      (min ? writable(o).min_filter : writable(o).mag_filter) = *f;
      return;
    }
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T: {
      const auto w = wrap_from(e);
      if (!w || GLfloat(e) != p) return s.set_error(GL_INVALID_ENUM);
      const bool is_s = pname == GL_TEXTURE_WRAP_S;
      (is_s ? o.wrap_s : o.wrap_t) = e;
      (is_s ? writable(o).wrap_s : writable(o).wrap_t) = *w;
      return;
    }
    case GL_TEXTURE_BORDER_COLOR:
      writable(o).border_color = {
          std::clamp(values[0], 0.0f, 1.0f), std::clamp(values[1], 0.0f, 1.0f),
          std::clamp(values[2], 0.0f, 1.0f), std::clamp(values[3], 0.0f, 1.0f)};
      return;
    case GL_TEXTURE_PRIORITY:
      o.priority = std::clamp(p, 0.0f, 1.0f);
      return;
    case GL_TEXTURE_MIN_LOD:
      writable(o).min_lod = p;
      return;
    case GL_TEXTURE_MAX_LOD:
      writable(o).max_lod = p;
      return;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL:
      if (p < 0) return s.set_error(GL_INVALID_VALUE);
      (pname == GL_TEXTURE_BASE_LEVEL ? writable(o).base_level : writable(o).max_level) = int(p);
      return;
    default:
      return s.set_error(GL_INVALID_ENUM);
  }
}

void Context::TexParameter(GLenum target, GLenum pname, GLfloat param) {
  if (pname == GL_TEXTURE_BORDER_COLOR) return state_->set_error(GL_INVALID_ENUM);
  TexParameter(target, pname, &param);
}

void Context::GetTexParameter(GLenum target, GLenum pname, GLfloat* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return s.set_error(GL_INVALID_ENUM);
  const TextureObject& o = bound_texture(s, target);
  const Texture& t = *o.texture;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      params[0] = GLfloat(o.min_filter);
      return;
    case GL_TEXTURE_MAG_FILTER:
      params[0] = GLfloat(o.mag_filter);
      return;
    case GL_TEXTURE_WRAP_S:
      params[0] = GLfloat(o.wrap_s);
      return;
    case GL_TEXTURE_WRAP_T:
      params[0] = GLfloat(o.wrap_t);
      return;
    case GL_TEXTURE_BORDER_COLOR:
      params[0] = t.border_color.r;
      params[1] = t.border_color.g;
      params[2] = t.border_color.b;
      params[3] = t.border_color.a;
      return;
    case GL_TEXTURE_PRIORITY:
      params[0] = o.priority;
      return;
    case GL_TEXTURE_RESIDENT:
      params[0] = 1;  // every texture lives in the same memory
      return;
    case GL_TEXTURE_MIN_LOD:
      params[0] = t.min_lod;
      return;
    case GL_TEXTURE_MAX_LOD:
      params[0] = t.max_lod;
      return;
    case GL_TEXTURE_BASE_LEVEL:
      params[0] = GLfloat(t.base_level);
      return;
    case GL_TEXTURE_MAX_LEVEL:
      params[0] = GLfloat(t.max_level);
      return;
    default:
      return s.set_error(GL_INVALID_ENUM);
  }
}

void Context::GetTexLevelParameter(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  TextureObject* o = object_for(s, target);
  if (o == nullptr) return s.set_error(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return s.set_error(GL_INVALID_VALUE);
  const Texture& t = *o->texture;
  const bool has =
      t.levels.size() > std::size_t(level) && o->internal_format[std::size_t(level)] != 0;
  const TextureLevel empty;
  const TextureLevel& l = has ? t.levels[std::size_t(level)] : empty;
  const GLint internal = has ? o->internal_format[std::size_t(level)] : 1;
  const InternalFormat f = has ? *internal_format(internal) : InternalFormat{};
  switch (pname) {
    case GL_TEXTURE_WIDTH:
      params[0] = has ? GLfloat(l.width + 2 * l.border) : 0;
      return;
    case GL_TEXTURE_HEIGHT:
      params[0] = has ? GLfloat(dims_of(target) == 1 ? 1 : l.height + 2 * l.border) : 0;
      return;
    case GL_TEXTURE_BORDER:
      params[0] = GLfloat(l.border);
      return;
    case GL_TEXTURE_INTERNAL_FORMAT:
      params[0] = GLfloat(internal);
      return;
    case GL_TEXTURE_RED_SIZE:
      params[0] = GLfloat(f.red);
      return;
    case GL_TEXTURE_GREEN_SIZE:
      params[0] = GLfloat(f.green);
      return;
    case GL_TEXTURE_BLUE_SIZE:
      params[0] = GLfloat(f.blue);
      return;
    case GL_TEXTURE_ALPHA_SIZE:
      params[0] = GLfloat(f.alpha);
      return;
    case GL_TEXTURE_LUMINANCE_SIZE:
      params[0] = GLfloat(f.luminance);
      return;
    case GL_TEXTURE_INTENSITY_SIZE:
      params[0] = GLfloat(f.intensity);
      return;
    default:
      return s.set_error(GL_INVALID_ENUM);
  }
}

// ---- Environment and coordinate generation ------------------------------------------------

void Context::TexEnv(GLenum target, GLenum pname, const GLfloat* params) {
  State& s = *state_;
  const int count = pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
  std::array<GLfloat, 4> values{};
  std::copy(params, params + count, values.begin());
  if (record(s, [=](Context& c) { c.TexEnv(target, pname, values.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (target != GL_TEXTURE_ENV) return s.set_error(GL_INVALID_ENUM);
  render3d::TextureUnitState& tu = s.server.rs.texture;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
      const GLenum e = GLenum(values[0]);
      const auto m = env_mode_from(e);
      if (!m || GLfloat(e) != values[0]) return s.set_error(GL_INVALID_ENUM);
      tu.env_mode = *m;
      s.server.textures.env_mode = e;
      return;
    }
    case GL_TEXTURE_ENV_COLOR:
      tu.env_color = {values[0], values[1], values[2], values[3]};
      return;
    default:
      return s.set_error(GL_INVALID_ENUM);
  }
}

void Context::TexEnv(GLenum target, GLenum pname, GLfloat param) {
  if (pname == GL_TEXTURE_ENV_COLOR) return state_->set_error(GL_INVALID_ENUM);
  TexEnv(target, pname, &param);
}

void Context::GetTexEnv(GLenum target, GLenum pname, GLfloat* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (target != GL_TEXTURE_ENV) return s.set_error(GL_INVALID_ENUM);
  const render3d::TextureUnitState& tu = s.server.rs.texture;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      params[0] = GLfloat(s.server.textures.env_mode);
      return;
    case GL_TEXTURE_ENV_COLOR:
      params[0] = std::clamp(tu.env_color.r, 0.0f, 1.0f);
      params[1] = std::clamp(tu.env_color.g, 0.0f, 1.0f);
      params[2] = std::clamp(tu.env_color.b, 0.0f, 1.0f);
      params[3] = std::clamp(tu.env_color.a, 0.0f, 1.0f);
      return;
    default:
      return s.set_error(GL_INVALID_ENUM);
  }
}

void Context::TexGen(GLenum coord, GLenum pname, const GLdouble* params) {
  State& s = *state_;
  const int count = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
  std::array<GLdouble, 4> values{};
  std::copy(params, params + count, values.begin());
  if (record(s, [=](Context& c) { c.TexGen(coord, pname, values.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  const int k = coord_index(coord);
  if (k < 0) return s.set_error(GL_INVALID_ENUM);
  render3d::TexGenCoord& g = s.server.rs.texture.texgen[std::size_t(k)];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum e = GLenum(values[0]);
      if (GLdouble(e) != values[0]) return s.set_error(GL_INVALID_ENUM);
      if (e == GL_OBJECT_LINEAR) {
        g.mode = render3d::TexGenMode::object_linear;
      } else if (e == GL_EYE_LINEAR) {
        g.mode = render3d::TexGenMode::eye_linear;
      } else if (e == GL_SPHERE_MAP && k < 2) {
        g.mode = render3d::TexGenMode::sphere_map;
      } else {
        return s.set_error(GL_INVALID_ENUM);
      }
      s.server.textures.gen_mode[std::size_t(k)] = e;
      return;
    }
    case GL_OBJECT_PLANE:
      g.object_plane = {values[0], values[1], values[2], values[3]};
      return;
    case GL_EYE_PLANE: {
      // Stored in eye coordinates: the plane times the inverse of the modelview now.
      const std::optional<Mat4> inv = render3d::inverse(s.modelview.top());
      const Mat4 m = inv ? *inv : Mat4::identity();
      double out[4];
      for (int c = 0; c < 4; ++c) {
        out[c] = values[0] * m.m[0][c] + values[1] * m.m[1][c] + values[2] * m.m[2][c] +
                 values[3] * m.m[3][c];
      }
      g.eye_plane = {out[0], out[1], out[2], out[3]};
      return;
    }
    default:
      return s.set_error(GL_INVALID_ENUM);
  }
}

void Context::TexGen(GLenum coord, GLenum pname, GLdouble param) {
  if (pname != GL_TEXTURE_GEN_MODE) return state_->set_error(GL_INVALID_ENUM);
  TexGen(coord, pname, &param);
}

void Context::GetTexGen(GLenum coord, GLenum pname, GLdouble* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  const int k = coord_index(coord);
  if (k < 0) return s.set_error(GL_INVALID_ENUM);
  const render3d::TexGenCoord& g = s.server.rs.texture.texgen[std::size_t(k)];
  const auto put = [&](const render3d::Vec4& p) {
    params[0] = p.x, params[1] = p.y, params[2] = p.z, params[3] = p.w;
  };
  switch (pname) {
    case GL_TEXTURE_GEN_MODE:
      params[0] = GLdouble(s.server.textures.gen_mode[std::size_t(k)]);
      return;
    case GL_OBJECT_PLANE:
      return put(g.object_plane);
    case GL_EYE_PLANE:
      return put(g.eye_plane);
    default:
      return s.set_error(GL_INVALID_ENUM);
  }
}

// ---- Texture objects ---------------------------------------------------------------------

void Context::GenTextures(GLsizei n, GLuint* textures) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (n < 0) return s.set_error(GL_INVALID_VALUE);
  for (GLsizei k = 0; k < n; ++k) {
    while (s.next_texture_name == 0 || s.textures.count(s.next_texture_name) != 0)
      ++s.next_texture_name;
    const GLuint name = s.next_texture_name++;
    s.textures[name];  // the name is in use, with no target yet
    textures[k] = name;
  }
}

void Context::DeleteTextures(GLsizei n, const GLuint* textures) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (n < 0) return s.set_error(GL_INVALID_VALUE);
  for (GLsizei k = 0; k < n; ++k) {
    const GLuint name = textures[k];
    if (name == 0) continue;
    if (s.server.textures.bound_1d == name) s.server.textures.bound_1d = 0;
    if (s.server.textures.bound_2d == name) s.server.textures.bound_2d = 0;
    for (AttribEntry& e : s.attrib_stack) {
      // A saved binding of a deleted texture restores the default one.
      if (e.saved->textures.bound_1d == name) e.saved->textures.bound_1d = 0;
      if (e.saved->textures.bound_2d == name) e.saved->textures.bound_2d = 0;
    }
    s.textures.erase(name);
  }
}

void Context::BindTexture(GLenum target, GLuint texture) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.BindTexture(target, texture); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return s.set_error(GL_INVALID_ENUM);
  if (texture != 0) {
    TextureObject& o = s.textures[texture];
    if (o.target != 0 && o.target != target) return s.set_error(GL_INVALID_OPERATION);
    if (o.target == 0) {
      o.target = target;
      writable(o).dimensions = target == GL_TEXTURE_1D ? 1 : 2;
    }
  }
  (target == GL_TEXTURE_1D ? s.server.textures.bound_1d : s.server.textures.bound_2d) = texture;
}

GLboolean Context::IsTexture(GLuint texture) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return GL_FALSE;
  const auto it = s.textures.find(texture);
  return it != s.textures.end() && it->second.target != 0 ? GL_TRUE : GL_FALSE;
}

void Context::PrioritizeTextures(GLsizei n, const GLuint* textures, const GLfloat* priorities) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (n < 0) return s.set_error(GL_INVALID_VALUE);
  for (GLsizei k = 0; k < n; ++k) {
    const auto it = s.textures.find(textures[k]);
    if (textures[k] != 0 && it != s.textures.end()) {
      it->second.priority = std::clamp(priorities[k], 0.0f, 1.0f);
    }
  }
}

GLboolean Context::AreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return GL_FALSE;
  if (n < 0) {
    s.set_error(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  for (GLsizei k = 0; k < n; ++k) {
    const auto it = s.textures.find(textures[k]);
    if (textures[k] == 0 || it == s.textures.end() || it->second.target == 0) {
      s.set_error(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  }
  // Every texture is resident: residences is left alone when all are (GL 1.3 3.8.12).
  (void)residences;
  return GL_TRUE;
}

}  // namespace rastrum::gl

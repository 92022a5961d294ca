// GLU's image scaling and mipmap building (GLU 1.3 sections 3.1 and 3.2), over GL calls:
// the caller's image is read with GL's unpack modes, resampled in its own type, and each
// level is handed to glTexImage with tight packing.
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gl/pixels_p.hpp"
#include "glu/glu_p.hpp"

namespace {

using rastrum::gl::PixelStoreModes;
namespace px = rastrum::gl;

PixelStoreModes store_modes(bool pack) {
  PixelStoreModes m;
  GLint v = 0;
  glGetIntegerv(pack ? GL_PACK_SWAP_BYTES : GL_UNPACK_SWAP_BYTES, &v);
  m.swap_bytes = v != 0;
  glGetIntegerv(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, &m.row_length);
  glGetIntegerv(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, &m.skip_rows);
  glGetIntegerv(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, &m.skip_pixels);
  glGetIntegerv(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, &m.alignment);
  return m;
}

// GLU's error for a format and type pair, or 0.
GLint check_format_type(GLenum format, GLenum type) {
  const GLenum e = px::check_color_format_type(format, type);
  if (e == GL_INVALID_ENUM) return GLU_INVALID_ENUM;
  if (e == GL_INVALID_OPERATION) return GLU_INVALID_OPERATION;
  return 0;
}

// An image in the caller's type: raw component values, n per pixel.
struct Raw {
  int width = 0, height = 0, n = 0;
  std::vector<double> v;
};

// Area-weighted resampling: each output pixel is the mean of the input over its footprint
// (the input scaled to the output's size), so shrinking averages and growing replicates,
// blending where a footprint straddles two input pixels. Values in [0, 1] units.
std::vector<double> resample(const std::vector<double>& in, int wi, int hi, int n, int wo, int ho) {
  std::vector<double> out(std::size_t(wo) * std::size_t(ho) * std::size_t(n), 0.0);
  const double sx = double(wi) / wo, sy = double(hi) / ho;
  std::vector<double> acc(static_cast<std::size_t>(n));
  for (int j = 0; j < ho; ++j) {
    const double y0 = j * sy, y1 = (j + 1) * sy;
    for (int i = 0; i < wo; ++i) {
      const double x0 = i * sx, x1 = (i + 1) * sx;
      std::fill(acc.begin(), acc.end(), 0.0);
      double area = 0;
      for (int y = int(std::floor(y0)); y < std::min(hi, int(std::ceil(y1))); ++y) {
        const double wy = std::min(y1, y + 1.0) - std::max(y0, double(y));
        if (wy <= 0) continue;
        for (int x = int(std::floor(x0)); x < std::min(wi, int(std::ceil(x1))); ++x) {
          const double wx = std::min(x1, x + 1.0) - std::max(x0, double(x));
          if (wx <= 0) continue;
          const double w = wx * wy;
          area += w;
          const double* p =
              &in[(std::size_t(y) * std::size_t(wi) + std::size_t(x)) * std::size_t(n)];
          for (int c = 0; c < n; ++c)
            acc[std::size_t(c)] += w * p[c];
        }
      }
      double* o = &out[(std::size_t(j) * std::size_t(wo) + std::size_t(i)) * std::size_t(n)];
      for (int c = 0; c < n; ++c)
        o[c] = area > 0 ? acc[std::size_t(c)] / area : 0.0;
    }
  }
  return out;
}

std::vector<double> to_unit(const std::vector<double>& raw, int n, GLenum type) {
  std::vector<double> u(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k)
    u[k] = px::raw_to_unit(type, int(k % std::size_t(n)), raw[k]);
  return u;
}

std::vector<double> to_raw(const std::vector<double>& unit, int n, GLenum type) {
  std::vector<double> r(unit.size());
  for (std::size_t k = 0; k < unit.size(); ++k)
    r[k] = px::unit_to_raw(type, int(k % std::size_t(n)), unit[k]);
  return r;
}

// The next mipmap level: each texel the mean of the 2 x 2 (or 2 x 1) texels it covers, in
// the type's own units, integers rounded half up.
Raw halve(const Raw& in, bool is_float) {
  Raw out;
  out.n = in.n;
  out.width = std::max(1, in.width / 2);
  out.height = std::max(1, in.height / 2);
  out.v.assign(std::size_t(out.width) * std::size_t(out.height) * std::size_t(in.n), 0.0);
  const int fx = in.width > 1 ? 2 : 1, fy = in.height > 1 ? 2 : 1;
  for (int j = 0; j < out.height; ++j) {
    for (int i = 0; i < out.width; ++i) {
      for (int c = 0; c < in.n; ++c) {
        double sum = 0;
        for (int y = 0; y < fy; ++y)
          for (int x = 0; x < fx; ++x)
            sum +=
                in.v[((std::size_t(j * fy + y) * std::size_t(in.width)) + std::size_t(i * fx + x)) *
                         std::size_t(in.n) +
                     std::size_t(c)];
        const double mean = sum / (fx * fy);
        out.v[(std::size_t(j) * std::size_t(out.width) + std::size_t(i)) * std::size_t(in.n) +
              std::size_t(c)] = is_float ? mean : std::floor(mean + 0.5);
      }
    }
  }
  return out;
}

// The power of two GLU rounds a size to: the leading bit, doubled when the next bit is set
// as well (so 3 goes to 4, 5 to 4, 6 to 8).
int nearest_power(int v) {
  int p = 1;
  while (v > 3) {
    v >>= 1;
    p <<= 1;
  }
  return v == 3 ? p * 4 : p * v;
}

// Sends one level with tight packing, the caller's unpack modes restored afterwards.
void upload(GLenum target, int dims, GLint level, GLint internal, const Raw& img, GLenum format,
            GLenum type, const PixelStoreModes& saved) {
  std::vector<unsigned char> bytes(px::image_span(PixelStoreModes{false, false, 0, 0, 0, 1},
                                                  img.width, img.height, format, type) +
                                   8);
  px::write_raw_components(PixelStoreModes{false, false, 0, 0, 0, 1}, img.width, img.height, format,
                           type, img.v.data(), bytes.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  if (dims == 1) {
    glTexImage1D(target, level, internal, img.width, 0, format, type, bytes.data());
  } else {
    glTexImage2D(target, level, internal, img.width, img.height, 0, format, type, bytes.data());
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, saved.alignment);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, saved.row_length);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, saved.skip_rows);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, saved.skip_pixels);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, saved.swap_bytes ? GL_TRUE : GL_FALSE);
}

// Levels base..max_level of the chain whose level `user_level` is the image, from the
// image at `width` x `height` (already the level's size).
GLint build_levels(GLenum target, int dims, GLint internal, int width, int height, GLenum format,
                   GLenum type, GLint user_level, GLint base, GLint max_level, const Raw& image,
                   const PixelStoreModes& saved) {
  Raw level = image;
  level.width = width;
  level.height = height;
  const bool is_float = px::is_float_type(type);
  for (GLint k = user_level;; ++k) {
    if (k >= base && k <= max_level) upload(target, dims, k, internal, level, format, type, saved);
    if (k >= max_level || (level.width == 1 && level.height == 1)) break;
    level = halve(level, is_float);
  }
  return 0;
}

GLint build_mipmaps(GLenum target, int dims, GLint internal, GLsizei width, GLsizei height,
                    GLenum format, GLenum type, const void* data, bool levels, GLint user_level,
                    GLint base, GLint max_level) {
  if (width < 1 || height < 1) return GLU_INVALID_VALUE;
  if (levels && (user_level < 0 || base < user_level || max_level < base)) {
    return GLU_INVALID_VALUE;
  }
  if (const GLint e = check_format_type(format, type); e != 0) return e;
  if ((dims == 1 && target != GL_TEXTURE_1D) || (dims == 2 && target != GL_TEXTURE_2D)) {
    return GLU_INVALID_ENUM;
  }
  const PixelStoreModes unpack = store_modes(false);
  const int n = px::color_format_components(format);
  Raw image;
  image.n = n;
  image.width = width;
  image.height = height;
  image.v = px::read_raw_components(unpack, width, height, format, type, data);
  int w = width, h = height;
  if (!levels) {
    // A power-of-two size the GL accepts (asked through the proxy target).
    w = nearest_power(width);
    h = dims == 1 ? 1 : nearest_power(height);
    const GLenum proxy = dims == 1 ? GL_PROXY_TEXTURE_1D : GL_PROXY_TEXTURE_2D;
    for (;;) {
      if (dims == 1) {
        glTexImage1D(proxy, 0, internal, w, 0, format, type, nullptr);
      } else {
        glTexImage2D(proxy, 0, internal, w, h, 0, format, type, nullptr);
      }
      GLint got = 0;
      glGetTexLevelParameteriv(proxy, 0, GL_TEXTURE_WIDTH, &got);
      if (got != 0 || (w == 1 && h == 1)) break;
      w = std::max(1, w / 2);
      h = std::max(1, h / 2);
    }
    if (w != width || h != height) {
      image.v = to_raw(resample(to_unit(image.v, n, type), width, height, n, w, h), n, type);
      image.width = w;
      image.height = h;
    }
    max_level = 1000;
  }
  return build_levels(target, dims, internal, w, h, format, type, levels ? user_level : 0,
                      levels ? base : 0, max_level, image, unpack);
}

}  // namespace

extern "C" {

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn,
                                                  GLenum typeIn, const void* dataIn, GLsizei wOut,
                                                  GLsizei hOut, GLenum typeOut, GLvoid* dataOut) {
  if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
  if (const GLint e = check_format_type(format, typeIn); e != 0) return e;
  if (const GLint e = check_format_type(format, typeOut); e != 0) return e;
  if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
  const int n = px::color_format_components(format);
  const std::vector<double> in = to_unit(
      px::read_raw_components(store_modes(false), wIn, hIn, format, typeIn, dataIn), n, typeIn);
  const std::vector<double> out = to_raw(resample(in, wIn, hIn, n, wOut, hOut), n, typeOut);
  px::write_raw_components(store_modes(true), wOut, hOut, format, typeOut, out.data(), dataOut);
  return 0;
}

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat,
                                                      GLsizei width, GLenum format, GLenum type,
                                                      const void* data) {
  return build_mipmaps(target, 1, internalFormat, width, 1, format, type, data, false, 0, 0, 0);
}

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat,
                                                      GLsizei width, GLsizei height, GLenum format,
                                                      GLenum type, const void* data) {
  return build_mipmaps(target, 2, internalFormat, width, height, format, type, data, false, 0, 0,
                       0);
}

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat,
                                                           GLsizei width, GLenum format,
                                                           GLenum type, GLint level, GLint base,
                                                           GLint max, const void* data) {
  return build_mipmaps(target, 1, internalFormat, width, 1, format, type, data, true, level, base,
                       max);
}

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat,
                                                           GLsizei width, GLsizei height,
                                                           GLenum format, GLenum type, GLint level,
                                                           GLint base, GLint max,
                                                           const void* data) {
  return build_mipmaps(target, 2, internalFormat, width, height, format, type, data, true, level,
                       base, max);
}

}  // extern "C"

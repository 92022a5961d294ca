// Pixel rectangles (GL 1.3 section 3.6 and 4.3): glDrawPixels, glReadPixels, glCopyPixels,
// glPixelZoom, glPixelTransfer, glPixelMap and glWindowPos.
//
// Drawn pixels become one-pixel points in window coordinates, one at each window pixel
// whose centre lies in a zoomed image pixel's rectangle, each with its own colour (or
// depth), so that every per-fragment operation of the pipeline applies to them unchanged.
// Stencil indices are written to the stencil buffer directly, as GL writes them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>

#include "gl/state_p.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::gl {

namespace {

// At most this many points are set up at once, so that any rectangle is drawn in bounded
// memory.
constexpr std::size_t kPointsPerBatch = std::size_t(1) << 18;
// An image compiled into a display list is copied; beyond this many pixels it is refused.
constexpr std::size_t kMaxListPixels = std::size_t(1) << 24;

enum class Kind { color, depth, stencil };

Kind kind_of(GLenum format) {
  if (format == GL_DEPTH_COMPONENT) return Kind::depth;
  if (format == GL_STENCIL_INDEX) return Kind::stencil;
  return Kind::color;
}

// Which image column (or row) each window column (row) shows, GL 1.3 section 3.6.5: image
// pixel n covers the window pixels whose centres c satisfy n <= (c - origin) / zoom - n0 <
// n + 1, n0 the image's offset (CopyPixels' clipped source). The range covers only the
// framebuffer's `limit` pixels.
struct ZoomSpan {
  int first = 0;            // the first window pixel
  std::vector<int> source;  // per window pixel from `first`: the image index, or -1
  int lo = 0, hi = -1;      // the image indices shown
};

ZoomSpan zoom_span(double origin, double zoom, int n0, int count, int limit) {
  ZoomSpan z;
  if (zoom == 0 || count <= 0 || !std::isfinite(origin)) return z;
  const double a = origin + zoom * n0, b = origin + zoom * (double(n0) + count);
  const double first = std::max(0.0, std::floor(std::min(a, b)) - 1);
  const double last = std::min(double(limit) - 1, std::ceil(std::max(a, b)) + 1);
  if (last < first) return z;
  z.first = int(first);
  z.source.assign(std::size_t(last - first + 1), -1);
  z.lo = count;
  for (std::size_t k = 0; k < z.source.size(); ++k) {
    const double c = double(z.first) + double(k) + 0.5;
    const double t = (c - origin) / zoom - n0;
    const double n = std::floor(t);
    if (n < 0 || n >= count) continue;
    z.source[k] = int(n);
    z.lo = std::min(z.lo, int(n));
    z.hi = std::max(z.hi, int(n));
  }
  return z;
}

// The state of a draw in window coordinates: the viewport is the whole framebuffer and
// window z passes through unchanged.
render3d::RenderState window_state(Context::State& s) {
  prepare_texturing(s);
  render3d::RenderState rs = s.server.rs;
  release_texturing(s);
  const double w = s.framebuffer.width(), h = s.framebuffer.height();
  rs.projection = Mat4::identity();
  rs.projection.m[0][0] = 2 / w;
  rs.projection.m[0][3] = -1;
  rs.projection.m[1][1] = 2 / h;
  rs.projection.m[1][3] = -1;
  rs.projection.m[2][2] = 2;
  rs.projection.m[2][3] = -1;
  rs.modelview = Mat4::identity();
  rs.viewport = {0, 0, w, h};
  rs.depth_range = {0, 1};
  rs.lighting = false;
  rs.fog.enabled = false;  // applied to the colours here, from the raster distance
  rs.point_size = 1;
  rs.point_smooth = false;
  rs.polygon_offset.point = false;
  rs.clip_planes = {};
  // Every fragment takes the raster position's texture coordinates.
  for (auto& g : rs.texture.texgen)
    g.enabled = false;
  rs.current_texcoord = s.server.raster.texcoord;
  return rs;
}

// GL's fog factor at the raster position's distance.
double raster_fog_factor(const Context::State& s) {
  const render3d::FogState& fog = s.server.rs.fog;
  const double d = s.server.raster.distance;
  double f = 1;
  switch (fog.mode) {
    case render3d::FogMode::linear:
      f = fog.end == fog.start ? 1 : (fog.end - d) / (fog.end - fog.start);
      break;
    case render3d::FogMode::exp:
      f = std::exp(-fog.density * d);
      break;
    case render3d::FogMode::exp2:
      f = std::exp(-(fog.density * d) * (fog.density * d));
      break;
  }
  return std::clamp(f, 0.0, 1.0);
}

// One row of groups, image columns lo..hi of image row m: RGBA floats (colour), depths or
// stencil values, after the pixel transfer.
using RowFetch = std::function<void(int m, int lo, int hi, std::vector<float>& out)>;

// Draws a width x height image at the raster position (its pixel (n, m) at parameter
// (n + n0, m + m0), see zoom_span) through the pipeline.
void draw_rect(Context::State& s, Kind kind, int width, int height, int n0, int m0,
               const RowFetch& fetch) {
  const RasterPosition& raster = s.server.raster;
  if (!raster.valid || width <= 0 || height <= 0) return;
  const ZoomSpan xs = zoom_span(raster.window.x, s.server.zoom_x, n0, width, s.framebuffer.width());
  const ZoomSpan ys =
      zoom_span(raster.window.y, s.server.zoom_y, m0, height, s.framebuffer.height());
  if (xs.hi < xs.lo || ys.hi < ys.lo) return;
  const int stride = kind == Kind::color ? 4 : 1;
  std::vector<float> row;
  int row_m = -1;

  if (kind == Kind::stencil) {
    // Written directly, inside the scissor box, through the stencil write mask.
    s.renderer.flush();
    const std::uint8_t write_mask = s.server.rs.stencil.write_mask;
    const render3d::ScissorState& sc = s.server.rs.scissor;
    auto stencil = s.framebuffer.stencil();
    const std::size_t fw = std::size_t(s.framebuffer.width());
    for (std::size_t k = 0; k < ys.source.size(); ++k) {
      const int m = ys.source[k];
      if (m < 0) continue;
      const int y = ys.first + int(k);
      if (sc.enabled && (y < sc.y || y >= sc.y + sc.height)) continue;
      if (m != row_m) fetch(m, xs.lo, xs.hi, row), row_m = m;
      for (std::size_t q = 0; q < xs.source.size(); ++q) {
        const int n = xs.source[q];
        if (n < 0) continue;
        const int x = xs.first + int(q);
        if (sc.enabled && (x < sc.x || x >= sc.x + sc.width)) continue;
        std::uint8_t& stored = stencil[std::size_t(y) * fw + std::size_t(x)];
        const std::uint8_t value = std::uint8_t(std::int64_t(row[std::size_t(n - xs.lo)]) & 0xFF);
        stored = std::uint8_t((stored & ~write_mask) | (value & write_mask));
      }
    }
    return;
  }

  const render3d::RenderState rs = window_state(s);
  const bool fog = s.server.rs.fog.enabled;
  const double f = fog ? raster_fog_factor(s) : 1;
  const RgbaF fc = s.server.rs.fog.color;
  auto fogged = [&](float c, float cf) { return fog ? float(f * c + (1 - f) * cf) : c; };
  std::vector<float> positions, colors;
  auto flush = [&] {
    if (positions.empty()) return;
    render3d::VertexArrays arrays;
    arrays.count = positions.size() / 4;
    arrays.positions = {positions.data(), 4, 0};
    arrays.colors = {colors.data(), 4, 0};
    render3d::DrawCall call;
    call.mode = render3d::Primitive::points;
    call.count = arrays.count;
    (void)s.renderer.draw(s.framebuffer, rs, arrays, call);
    positions.clear();
    colors.clear();
  };
  const float z = float(raster.window.z);
  const RgbaF rc = raster.color;
  for (std::size_t k = 0; k < ys.source.size(); ++k) {
    const int m = ys.source[k];
    if (m < 0) continue;
    if (m != row_m) fetch(m, xs.lo, xs.hi, row), row_m = m;
    const float y = float(ys.first + int(k)) + 0.5f;
    for (std::size_t q = 0; q < xs.source.size(); ++q) {
      const int n = xs.source[q];
      if (n < 0) continue;
      const float* g = &row[std::size_t(n - xs.lo) * std::size_t(stride)];
      positions.insert(positions.end(),
                       {float(xs.first + int(q)) + 0.5f, y, kind == Kind::depth ? g[0] : z, 1.0f});
      if (kind == Kind::depth) {
        colors.insert(colors.end(),
                      {fogged(rc.r, fc.r), fogged(rc.g, fc.g), fogged(rc.b, fc.b), rc.a});
      } else {
        colors.insert(colors.end(),
                      {fogged(g[0], fc.r), fogged(g[1], fc.g), fogged(g[2], fc.b), g[3]});
      }
      if (positions.size() / 4 >= kPointsPerBatch) flush();
    }
  }
  flush();
}

// Moves the pixel-store modes on by `pixels` and `rows`; false when that leaves GLint's
// range (no client rectangle is that large).
bool skip_by(PixelStoreModes& modes, long long pixels, long long rows) {
  const long long p = (long long)modes.skip_pixels + pixels, r = (long long)modes.skip_rows + rows;
  if (p > std::numeric_limits<GLint>::max() || r > std::numeric_limits<GLint>::max()) return false;
  modes.skip_pixels = GLint(p);
  modes.skip_rows = GLint(r);
  return true;
}

// Client memory read one row at a time: the pixel-store modes skip to the part wanted.
RowFetch client_fetch(const Context::State& s, int width, GLenum format, GLenum type,
                      const void* pixels) {
  PixelStoreModes base = s.client.unpack;
  if (base.row_length == 0) base.row_length = width;
  const gl::PixelTransfer& t = s.server.pixel;
  return [base, format, type, pixels, &t](int m, int lo, int hi, std::vector<float>& out) {
    PixelStoreModes modes = base;
    const int w = hi - lo + 1;
    if (!skip_by(modes, lo, m)) {
      out.assign(
          std::size_t(w) * (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX ? 1 : 4),
          0.0f);
      return;
    }
    if (format == GL_DEPTH_COMPONENT) {
      out = unpack_depth_image(modes, w, 1, type, pixels);
      for (float& d : out)
        d = transfer_depth(t, d);
    } else if (format == GL_STENCIL_INDEX) {
      const std::vector<double> v = unpack_index_image(modes, w, 1, type, pixels);
      out.resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k)
        out[k] = float(transfer_stencil_index(t, v[k]) & 0xFF);
    } else if (format == GL_COLOR_INDEX) {
      const std::vector<double> v = unpack_index_image(modes, w, 1, type, pixels);
      out = transfer_color_index(t, v.data(), v.size());
    } else {
      out = unpack_color_image(modes, w, 1, format, type, pixels);
      transfer_rgba(t, out.data(), std::size_t(w));
    }
  };
}

// The canonical copy a display list keeps: RGBA or one value a pixel, as floats.
GLenum stored_format(GLenum format) {
  return kind_of(format) != Kind::color || format == GL_COLOR_INDEX ? format : GL_RGBA;
}

}  // namespace

void Context::DrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                         const void* pixels) {
  State& s = *state_;
  const GLenum valid = check_pixel_format_type(format, type);
  if (s.recording()) {
    if (valid != GL_NO_ERROR || width < 0 || height < 0 ||
        std::size_t(width) * std::size_t(height) > kMaxListPixels) {
      const GLenum e = valid != GL_NO_ERROR        ? valid
                       : (width < 0 || height < 0) ? GLenum(GL_INVALID_VALUE)
                                                   : GLenum(GL_OUT_OF_MEMORY);
      if (record(s, [e](Context& c) {
            if (!c.state_->refuse_inside_begin_end()) c.state_->set_error(e);
          }))
        return;
    } else {
      // Compiled: unpacked now with the pixel-store modes of now, transferred when run.
      const GLenum sf = stored_format(format);
      auto copy = std::make_shared<std::vector<float>>();
      if (sf == GL_RGBA) {
        *copy = unpack_color_image(s.client.unpack, width, height, format, type, pixels);
      } else if (sf == GL_DEPTH_COMPONENT) {
        *copy = unpack_depth_image(s.client.unpack, width, height, type, pixels);
      } else {
        const std::vector<double> v =
            unpack_index_image(s.client.unpack, width, height, type, pixels);
        copy->assign(v.begin(), v.end());
      }
      if (record(s, [=](Context& c) {
            const PixelStoreModes saved = c.state_->client.unpack;
            c.state_->client.unpack = PixelStoreModes{};
            c.state_->client.unpack.alignment = 1;
            c.DrawPixels(width, height, sf, GL_FLOAT, copy->data());
            c.state_->client.unpack = saved;
          }))
        return;
    }
  }
  if (s.refuse_inside_begin_end()) return;
  if (valid != GL_NO_ERROR) return s.set_error(valid);
  if (width < 0 || height < 0) return s.set_error(GL_INVALID_VALUE);
  if (pixels == nullptr) return;
  draw_rect(s, kind_of(format), width, height, 0, 0, client_fetch(s, width, format, type, pixels));
}

void Context::ReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                         GLenum type, void* pixels) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (const GLenum e = check_pixel_format_type(format, type); e != GL_NO_ERROR) {
    return s.set_error(e);
  }
  if (width < 0 || height < 0) return s.set_error(GL_INVALID_VALUE);
  // An RGBA context has no colour indices to read.
  if (format == GL_COLOR_INDEX) return s.set_error(GL_INVALID_OPERATION);
  if (pixels == nullptr) return;
  s.renderer.flush();
  const render3d::Framebuffer& fb = s.framebuffer;
  // Only the part inside the framebuffer is written (outside it GL leaves the values
  // undefined), row by row: the pack modes skip to it.
  const long long x0 = std::max<long long>(x, 0), y0 = std::max<long long>(y, 0);
  const long long x1 = std::min<long long>((long long)x + width, fb.width());
  const long long y1 = std::min<long long>((long long)y + height, fb.height());
  if (x1 <= x0 || y1 <= y0) return;
  const int w = int(x1 - x0);
  const gl::PixelTransfer& t = s.server.pixel;
  std::vector<float> values;
  std::vector<std::int64_t> indices;
  for (long long py = y0; py < y1; ++py) {
    PixelStoreModes modes = s.client.pack;
    if (modes.row_length == 0) modes.row_length = width;
    if (!skip_by(modes, x0 - x, py - y)) return;
    const int j = int(py);
    if (format == GL_DEPTH_COMPONENT) {
      values.resize(std::size_t(w));
      for (int i = 0; i < w; ++i)
        values[std::size_t(i)] = transfer_depth(
            t, float(double(fb.depth_at(int(x0) + i, j)) / render3d::Framebuffer::kDepthMax));
      pack_depth_image(modes, w, 1, type, values.data(), pixels);
    } else if (format == GL_STENCIL_INDEX) {
      indices.resize(std::size_t(w));
      for (int i = 0; i < w; ++i)
        indices[std::size_t(i)] = transfer_stencil_index(t, fb.stencil_at(int(x0) + i, j));
      pack_index_image(modes, w, 1, type, indices.data(), pixels);
    } else {
      values.resize(std::size_t(w) * 4);
      for (int i = 0; i < w; ++i) {
        const RgbaF c = to_float(fb.color().at(int(x0) + i, j));
        float* o = &values[std::size_t(i) * 4];
        o[0] = c.r, o[1] = c.g, o[2] = c.b, o[3] = c.a;
      }
      transfer_rgba(t, values.data(), std::size_t(w));
      pack_color_image(modes, w, 1, format, type, values.data(), pixels);
    }
  }
}

void Context::CopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.CopyPixels(x, y, width, height, type); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL) {
    return s.set_error(GL_INVALID_ENUM);
  }
  if (width < 0 || height < 0) return s.set_error(GL_INVALID_VALUE);
  if (!s.server.raster.valid) return;
  s.renderer.flush();
  const render3d::Framebuffer& fb = s.framebuffer;
  // The source outside the framebuffer makes no fragments; the part inside is copied
  // first (as stored), so that an overlapping destination reads the old pixels.
  const long long x0 = std::max<long long>(x, 0), y0 = std::max<long long>(y, 0);
  const long long x1 = std::min<long long>((long long)x + width, fb.width());
  const long long y1 = std::min<long long>((long long)y + height, fb.height());
  if (x1 <= x0 || y1 <= y0) return;
  const int w = int(x1 - x0), h = int(y1 - y0);
  std::vector<std::uint32_t> copy(std::size_t(w) * std::size_t(h));
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const int px = int(x0) + i, py = int(y0) + j;
      std::uint32_t v;
      if (type == GL_DEPTH) {
        v = fb.depth_at(px, py);
      } else if (type == GL_STENCIL) {
        v = fb.stencil_at(px, py);
      } else {
        const Rgba8 c = fb.color().at(px, py);
        v = std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16 |
            std::uint32_t(c.a) << 24;
      }
      copy[std::size_t(j) * std::size_t(w) + std::size_t(i)] = v;
    }
  }
  const gl::PixelTransfer& t = s.server.pixel;
  const Kind kind = type == GL_DEPTH     ? Kind::depth
                    : type == GL_STENCIL ? Kind::stencil
                                         : Kind::color;
  const RowFetch fetch = [&](int m, int lo, int hi, std::vector<float>& out) {
    const std::uint32_t* src = &copy[std::size_t(m) * std::size_t(w)];
    const std::size_t n = std::size_t(hi - lo + 1);
    if (kind == Kind::depth) {
      out.resize(n);
      for (std::size_t k = 0; k < n; ++k)
        out[k] = transfer_depth(
            t, float(double(src[std::size_t(lo) + k]) / render3d::Framebuffer::kDepthMax));
    } else if (kind == Kind::stencil) {
      out.resize(n);
      for (std::size_t k = 0; k < n; ++k)
        out[k] = float(transfer_stencil_index(t, src[std::size_t(lo) + k]) & 0xFF);
    } else {
      out.resize(n * 4);
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t v = src[std::size_t(lo) + k];
        for (int c = 0; c < 4; ++c)
          out[k * 4 + std::size_t(c)] = float((v >> (8 * c)) & 0xFF) / 255.0f;
      }
      transfer_rgba(t, out.data(), n);
    }
  };
  draw_rect(s, kind, w, h, int(x0 - x), int(y0 - y), fetch);
}

void Context::PixelZoom(GLfloat xfactor, GLfloat yfactor) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PixelZoom(xfactor, yfactor); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.zoom_x = xfactor;
  s.server.zoom_y = yfactor;
}

void Context::PixelTransfer(GLenum pname, GLfloat param) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PixelTransfer(pname, param); })) return;
  if (s.refuse_inside_begin_end()) return;
  gl::PixelTransfer& t = s.server.pixel;
  switch (pname) {
    case GL_MAP_COLOR:
      t.map_color = param != 0;
      return;
    case GL_MAP_STENCIL:
      t.map_stencil = param != 0;
      return;
    case GL_INDEX_SHIFT:
    case GL_INDEX_OFFSET: {
      const double r = std::nearbyint(std::clamp(double(param), -2147483648.0, 2147483647.0));
      (pname == GL_INDEX_SHIFT ? t.index_shift : t.index_offset) = GLint(r);
      return;
    }
    case GL_RED_SCALE:
      t.scale[0] = param;
      return;
    case GL_GREEN_SCALE:
      t.scale[1] = param;
      return;
    case GL_BLUE_SCALE:
      t.scale[2] = param;
      return;
    case GL_ALPHA_SCALE:
      t.scale[3] = param;
      return;
    case GL_RED_BIAS:
      t.bias[0] = param;
      return;
    case GL_GREEN_BIAS:
      t.bias[1] = param;
      return;
    case GL_BLUE_BIAS:
      t.bias[2] = param;
      return;
    case GL_ALPHA_BIAS:
      t.bias[3] = param;
      return;
    case GL_DEPTH_SCALE:
      t.depth_scale = param;
      return;
    case GL_DEPTH_BIAS:
      t.depth_bias = param;
      return;
    default:
      s.set_error(GL_INVALID_ENUM);
  }
}

void Context::PixelMap(GLenum map, GLsizei size, const GLfloat* values) {
  State& s = *state_;
  if (s.recording()) {
    std::vector<GLfloat> copy;
    if (values != nullptr && size > 0 && size <= kMaxPixelMapTable)
      copy.assign(values, values + size);
    if (record(s, [=](Context& c) { c.PixelMap(map, size, copy.empty() ? nullptr : copy.data()); }))
      return;
  }
  if (s.refuse_inside_begin_end()) return;
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return s.set_error(GL_INVALID_ENUM);
  if (size < 1 || size > kMaxPixelMapTable) return s.set_error(GL_INVALID_VALUE);
  // Index maps are looked up with the index masked, so their sizes are powers of two.
  const bool index_map = map <= GL_PIXEL_MAP_I_TO_A;
  if (index_map && (size & (size - 1)) != 0) return s.set_error(GL_INVALID_VALUE);
  if (values == nullptr) return;
  std::vector<float>& table = s.server.pixel.maps[map - GL_PIXEL_MAP_I_TO_I];
  table.assign(values, values + size);
  // Colour values are clamped to [0, 1] when specified (GL 1.3 section 3.6.3).
  if (map >= GL_PIXEL_MAP_I_TO_R) {
    for (float& v : table)
      v = std::clamp(v, 0.0f, 1.0f);
  }
}

void Context::GetPixelMap(GLenum map, GLfloat* values) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return s.set_error(GL_INVALID_ENUM);
  if (values == nullptr) return;
  const std::vector<float>& table = s.server.pixel.maps[map - GL_PIXEL_MAP_I_TO_I];
  std::copy(table.begin(), table.end(), values);
}

void Context::WindowPos(GLfloat x, GLfloat y, GLfloat z) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.WindowPos(x, y, z); })) return;
  if (s.refuse_inside_begin_end()) return;
  RasterPosition& raster = s.server.raster;
  const render3d::DepthRange& dr = s.server.rs.depth_range;
  const double zc = std::clamp(double(z), 0.0, 1.0);
  raster.window = {x, y, dr.near_value + zc * (dr.far_value - dr.near_value), 1};
  raster.valid = true;
  raster.distance = 0;
  raster.texcoord = s.server.rs.current_texcoord;
  auto c01 = [](float c) { return std::clamp(c, 0.0f, 1.0f); };
  const RgbaF c = s.server.rs.current_color;
  raster.color = {c01(c.r), c01(c.g), c01(c.b), c01(c.a)};
}

}  // namespace rastrum::gl

// Pixel rectangles in client memory (GL 1.3 sections 3.6.4 and 4.3.2): the formats and
// types GL 1.x programs use, laid out by the pixel-store modes, converted to and from RGBA
// floats. Shared, privately, by the gl module and GLU (which compiles this file itself and
// so needs nothing of the gl module but GL's enums).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rastrum::gl {

// glPixelStore's modes for one direction (pack or unpack).
struct PixelStoreModes {
  bool swap_bytes = false, lsb_first = false;
  GLint row_length = 0, skip_rows = 0, skip_pixels = 0, alignment = 4;
};

// Components per group of a colour format (GL_RED .. GL_LUMINANCE_ALPHA, GL_BGR(A)), or 0
// for a format that is not a colour format.
int color_format_components(GLenum format);
// Whether `type` is one of GL's pixel types (packed ones included), and whether it may be
// used with `format` (a packed type needs its number of components). Errors as GL gives
// them: GL_INVALID_ENUM for an unknown format or type, GL_INVALID_OPERATION for a packed
// type with the wrong format; GL_NO_ERROR when the pair is valid.
GLenum check_color_format_type(GLenum format, GLenum type);

// The bytes a width x height rectangle spans from its first byte, laid out by `modes`.
std::size_t image_span(const PixelStoreModes& modes, int width, int height, GLenum format,
                       GLenum type);

// Reads a width x height rectangle (rows bottom to top) into RGBA floats, 4 per pixel:
// luminance goes to red, green and blue; components the format lacks are 0 (alpha 1).
std::vector<float> unpack_color_image(const PixelStoreModes& modes, int width, int height,
                                      GLenum format, GLenum type, const void* data);

// Writes RGBA floats (4 per pixel, clamped to [0, 1]) into client memory in `format` and
// `type`; luminance is red + green + blue clamped to 1, as GL 1.3 section 4.3.2 says.
void pack_color_image(const PixelStoreModes& modes, int width, int height, GLenum format,
                      GLenum type, const float* rgba, void* data);

// The components of each pixel as stored, `color_format_components(format)` per pixel,
// in the type's own units: integers as they are (packed fields as their own integers),
// floats as floats. For GLU's resampling, which works in the caller's type.
std::vector<double> read_raw_components(const PixelStoreModes& modes, int width, int height,
                                        GLenum format, GLenum type, const void* data);
void write_raw_components(const PixelStoreModes& modes, int width, int height, GLenum format,
                          GLenum type, const double* raw, void* data);
// A raw component (component c of the group, for packed types) as a value in [0, 1] (or
// [-1, 1] for signed types), and the nearest raw value for such a value.
double raw_to_unit(GLenum type, int c, double raw);
double unit_to_raw(GLenum type, int c, double unit);
bool is_float_type(GLenum type);

// ---- Index, stencil and depth groups, and the pixel transfer (GL 1.3 section 3.6.3) ----

// Whether `type` may carry one-component groups of `format` (GL_COLOR_INDEX,
// GL_STENCIL_INDEX or GL_DEPTH_COMPONENT; GL_BITMAP only for the two index formats).
// GL_INVALID_ENUM for an unknown type, GL_INVALID_OPERATION for a packed type or
// GL_BITMAP with a format that does not take it; GL_NO_ERROR when valid.
GLenum check_single_format_type(GLenum format, GLenum type);
// Any format glDrawPixels and glReadPixels take (colour or single-component).
GLenum check_pixel_format_type(GLenum format, GLenum type);
// The bytes a width x height rectangle of one-component groups spans (GL_BITMAP: bits).
std::size_t single_image_span(const PixelStoreModes& modes, int width, int height, GLenum type);
// One-component groups as values: integer types as their integers (indices), floats as
// they are; GL_BITMAP as 0 or 1. Depth is converted to [0, 1] by `unpack_depth_image`.
std::vector<double> unpack_index_image(const PixelStoreModes& modes, int width, int height,
                                       GLenum type, const void* data);
std::vector<float> unpack_depth_image(const PixelStoreModes& modes, int width, int height,
                                      GLenum type, const void* data);
// Indices written as GL 1.3 section 4.3.2 says: masked to the type's bits (GL_BITMAP: bit
// 0), floats as they are. Depths clamped to [0, 1] and converted like colour components.
void pack_index_image(const PixelStoreModes& modes, int width, int height, GLenum type,
                      const std::int64_t* indices, void* data);
void pack_depth_image(const PixelStoreModes& modes, int width, int height, GLenum type,
                      const float* depth, void* data);

inline constexpr int kMaxPixelMapTable = 256;
inline constexpr int kPixelMapCount = 10;  // GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A

// glPixelTransfer's state and glPixelMap's tables.
struct PixelTransfer {
  std::array<float, 4> scale{1, 1, 1, 1}, bias{0, 0, 0, 0};
  float depth_scale = 1, depth_bias = 0;
  bool map_color = false, map_stencil = false;
  GLint index_shift = 0, index_offset = 0;
  // Tables by GL_PIXEL_MAP_x - GL_PIXEL_MAP_I_TO_I; each starts with one entry, 0.
  std::array<std::vector<float>, kPixelMapCount> maps = [] {
    std::array<std::vector<float>, kPixelMapCount> m;
    for (auto& t : m)
      t.assign(1, 0.0f);
    return m;
  }();
  bool identity() const {
    return scale == std::array<float, 4>{1, 1, 1, 1} && bias == std::array<float, 4>{0, 0, 0, 0} &&
           !map_color;
  }
};

// Scale and bias, then (GL_MAP_COLOR) the component maps, then the clamp to [0, 1], on
// RGBA floats, 4 a pixel.
void transfer_rgba(const PixelTransfer& t, float* rgba, std::size_t pixels);
// Colour indices: shift and offset, then the I_TO_R/G/B/A maps (an RGBA context always
// maps), then the clamp; 4 floats a pixel out.
std::vector<float> transfer_color_index(const PixelTransfer& t, const double* indices,
                                        std::size_t count);
// Stencil indices: shift and offset, then GL_MAP_STENCIL's S_TO_S map.
std::int64_t transfer_stencil_index(const PixelTransfer& t, double index);
// Depth: scale and bias, clamped to [0, 1].
float transfer_depth(const PixelTransfer& t, float depth);

}  // namespace rastrum::gl

// Pixel rectangles in client memory (GL 1.3 sections 3.6.4 and 4.3.2): the formats and
// types GL 1.x programs use, laid out by the pixel-store modes, converted to and from RGBA
// floats. Shared, privately, by the gl module and GLU (which compiles this file itself and
// so needs nothing of the gl module but GL's enums).
#pragma once

#include <GL/gl.h>

#include <cstddef>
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

}  // namespace rastrum::gl

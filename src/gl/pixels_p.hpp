// Pixel rectangles in client memory (GL 1.3 sections 3.6.4 and 4.3.2): the formats and
// types GL 1.x programs use, laid out by the pixel-store modes, converted to and from RGBA
// floats. Private to the gl module.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <optional>
#include <vector>

#include "gl/state_p.hpp"

namespace rastrum::gl {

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

}  // namespace rastrum::gl

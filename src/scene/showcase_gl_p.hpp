// The showcase's OpenGL 1.x panel (showcase_gl.cpp).
#pragma once

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::scene::detail {

// Draws the panel's three GL programs into their cells inside `area` of the poster.
Status draw_gl_panel(Image& poster, const PixelRect& area);

}  // namespace rastrum::scene::detail

// Exact pixel coverage for antialiased (smooth) polygons and points, private to render3d.
//
// GL 1.5 sections 3.3.1 and 3.5.6 define a smooth primitive's fragment for every pixel
// square the primitive meets, with coverage equal to the area of the square inside it.
// These functions compute that area exactly (up to double rounding), not by sampling.
#pragma once

#include <array>
#include <cstdint>

namespace rastrum::render3d::detail {

// Area of the pixel square [i, i + 1] x [j, j + 1] inside the counter-clockwise triangle
// with fixed-point vertices (x[k], y[k]) (`subpixel_one` units to the pixel), in [0, 1].
double triangle_pixel_coverage(const std::array<std::int32_t, 3>& x,
                               const std::array<std::int32_t, 3>& y, std::int64_t i, std::int64_t j,
                               std::int32_t subpixel_one);

// Area of the pixel square [i, i + 1] x [j, j + 1] inside the disc of radius r centred at
// (cx, cy), all in pixels, in [0, 1].
double disc_pixel_coverage(double cx, double cy, double r, std::int64_t i, std::int64_t j);

}  // namespace rastrum::render3d::detail
